//! `simulate`: one run of an FMU or a system, as `master simulate` does it, recorded in memory.

use crate::convert::{dtype_code, positive, replacements};
use crate::{master_err, SIGNAL_POLL};
use master::simulation::{RunEnd, SimulateOptions, Simulation};
use master::{RecordSelection, Results, StopToken, VarType};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::PathBuf;
use std::sync::{Arc, Condvar, Mutex};
use std::time::{Duration, Instant};

/// Set once by the simulation thread when it ends; the caller waits on it in slices.
#[derive(Default)]
struct Done {
    flag: Mutex<bool>,
    cv: Condvar,
}

impl Done {
    fn set(&self) {
        *self.flag.lock().unwrap_or_else(|p| p.into_inner()) = true;
        self.cv.notify_all();
    }

    /// True once set; waits at most `slice` for it.
    fn wait(&self, slice: Duration) -> bool {
        let guard = self.flag.lock().unwrap_or_else(|p| p.into_inner());
        let (guard, _) = self
            .cv
            .wait_timeout_while(guard, slice, |done| !*done)
            .unwrap_or_else(|p| p.into_inner());
        *guard
    }
}

/// What a run gives back to the Python side.
struct Table {
    columns: Vec<String>,
    dtypes: Vec<&'static str>,
    /// Row-major, `1 + columns` float64 values per row (little-endian bytes), the time first.
    data: Vec<u8>,
    /// Why the run ended early: an FMU terminated it (`fmi2Terminated`), or the timeout.
    ended: Option<String>,
    /// An isolated FMU crashed: the error (the rows are those before it).
    crashed: Option<String>,
}

/// Orders the columns of a single FMU as fmpy's recorder does: Real, then Integer and
/// Enumeration, then Boolean, each in model-description order.
fn fmpy_order(sys: &master::System) -> Vec<usize> {
    let group = |t: VarType| match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    };
    let mut keys: Vec<(usize, usize, usize)> = sys
        .columns()
        .iter()
        .enumerate()
        .map(|(i, c)| match sys.variable(c) {
            Ok((r, v)) => (group(r.ty()), v.line, i),
            Err(_) => (4, 0, i),
        })
        .collect();
    keys.sort_unstable();
    keys.into_iter().map(|k| k.2).collect()
}

fn run(path: PathBuf, opts: SimulateOptions) -> master::Result<Table> {
    let mut sim = Simulation::prepare(&path, &opts)?;
    let mut results = Results::new();
    let end = sim.run(&mut results, None);
    let mut crashed = None;
    let ended = match end {
        Ok(RunEnd::Completed) => None,
        Ok(RunEnd::Terminated(message)) => Some(message),
        // A timeout keeps what was computed, as fmpy's `timeout` does.
        Err(master::Error::Interrupted { time }) => Some(format!("stopped at t = {time}")),
        // The rows before the crash go with the error (`MasterError.result`).
        Err(e @ master::Error::Crashed { .. }) => {
            crashed = Some(e.to_string());
            None
        }
        Err(e) => return Err(e),
    };
    let sys = &sim.system;
    let order: Vec<usize> = if sys.component_names().len() == 1 && !master::is_system_path(&path) {
        fmpy_order(sys)
    } else {
        (0..sys.columns().len()).collect()
    };
    let columns: Vec<String> = order.iter().map(|&i| results.columns[i].clone()).collect();
    let dtypes = columns
        .iter()
        .map(|c| {
            sys.variable(c)
                .map(|(r, _)| dtype_code(r.ty()))
                .unwrap_or("d")
        })
        .collect();
    // The rows go once, reordered, into the little-endian bytes NumPy reads.
    let width = results.columns.len() + 1;
    let mut data = Vec::with_capacity(results.data.len() * 8);
    for row in results.data.chunks_exact(width) {
        data.extend_from_slice(&row[0].to_le_bytes());
        for &i in &order {
            data.extend_from_slice(&row[1 + i].to_le_bytes());
        }
    }
    Ok(Table {
        columns,
        dtypes,
        data,
        ended,
        crashed,
    })
}

/// Runs an FMU or a system and returns `(columns, dtypes, data, ended, crashed)`: the recorded
/// variables (without `time`), their dtype codes, the rows as little-endian float64 bytes (time
/// first), why the run ended before the stop time (None when it did not), and the error of an
/// isolated FMU that crashed (the rows are those before it). The Python function
/// `gos_fmi.simulate` documents the arguments; `isolate_exe` is the program that serves
/// isolated instances (the package's `master`).
#[pyfunction]
#[pyo3(signature = (path, *, start_time=None, stop_time=None, step_size=None,
    output_interval=None, start_values=Vec::new(), input_csv=None, input_table=None,
    output=None, algorithm=None, order=None, tolerance=None, replace=Vec::new(), timeout=None,
    quiet=false, isolate=None, isolate_memory=None, isolate_exe=None))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn simulate<'py>(
    py: Python<'py>,
    path: PathBuf,
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step_size: Option<f64>,
    output_interval: Option<f64>,
    start_values: Vec<String>,
    input_csv: Option<PathBuf>,
    input_table: Option<(Vec<String>, Vec<f64>, Vec<Vec<f64>>)>,
    output: Option<Vec<String>>,
    algorithm: Option<String>,
    order: Option<Vec<String>>,
    tolerance: Option<f64>,
    replace: Vec<(String, PathBuf)>,
    timeout: Option<f64>,
    quiet: bool,
    isolate: Option<String>,
    isolate_memory: Option<u64>,
    isolate_exe: Option<PathBuf>,
) -> PyResult<(
    Vec<String>,
    Vec<&'static str>,
    Bound<'py, PyBytes>,
    Option<String>,
    Option<String>,
)> {
    crate::log_bridge::install();
    for (name, value) in [
        ("step_size", step_size),
        ("output_interval", output_interval),
        ("tolerance", tolerance),
        ("timeout", timeout),
    ] {
        positive(name, value)?;
    }
    let algorithm = crate::convert::algorithm(algorithm)?;
    let input = match (input_csv, input_table) {
        (Some(p), _) => Some(master::input::InputFile::read(&p).map_err(master_err)?),
        (None, Some((names, times, columns))) => Some(
            master::input::InputFile::from_columns(names, times, columns).map_err(master_err)?,
        ),
        (None, None) => None,
    };
    let stop = StopToken::new();
    let opts = SimulateOptions {
        start_time,
        stop_time,
        step_size,
        start_values,
        algorithm,
        order,
        record: output.map(RecordSelection::Names),
        tolerance,
        replace: replacements(replace),
        input,
        output_interval,
        log_level: if quiet {
            master::LogLevel::Quiet
        } else {
            master::LogLevel::Normal
        },
        stop: Some(stop.clone()),
        isolate: master::IsolateOptions {
            isolation: isolate
                .as_deref()
                .unwrap_or("none")
                .parse()
                .map_err(master_err)?,
            memory_limit: isolate_memory,
            executable: isolate_exe,
        },
        ..SimulateOptions::default()
    };
    let done = Arc::new(Done::default());
    let signal_done = done.clone();
    let worker = std::thread::Builder::new()
        .name("gos_fmi simulate".into())
        .spawn(move || {
            // Set also when the run panics, so the caller never waits for ever.
            struct SetOnDrop(Arc<Done>);
            impl Drop for SetOnDrop {
                fn drop(&mut self) {
                    self.0.set();
                }
            }
            let _done = SetOnDrop(signal_done);
            run(path, opts)
        })
        .map_err(|e| {
            crate::MasterError::new_err(format!("cannot start the simulation thread: {e}"))
        })?;
    let started = Instant::now();
    let limit = timeout.map(Duration::from_secs_f64);
    loop {
        if py.detach(|| done.wait(SIGNAL_POLL)) {
            break;
        }
        if let Err(e) = py.check_signals() {
            // Ctrl-C (or another signal whose handler raised): stop after the current step and
            // wait for the worker, which drops the system and removes its unpacked folders.
            stop.request();
            let _ = py.detach(|| worker.join());
            return Err(e);
        }
        if limit.is_some_and(|l| started.elapsed() >= l) {
            stop.request();
        }
    }
    let table = match py.detach(|| worker.join()) {
        Ok(r) => r.map_err(master_err)?,
        Err(_) => {
            return Err(crate::MasterError::new_err(
                "the simulation thread panicked",
            ))
        }
    };
    let ended = match (&table.ended, limit) {
        (Some(m), Some(l)) if stop.is_requested() && started.elapsed() >= l => Some(format!(
            "timeout: {:.3} s of wall time passed, {m}",
            l.as_secs_f64()
        )),
        (m, _) => m.clone(),
    };
    Ok((
        table.columns,
        table.dtypes,
        PyBytes::new(py, &table.data),
        ended,
        table.crashed,
    ))
}
