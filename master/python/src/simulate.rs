//! `simulate`: one run of an FMU or a system, as `master simulate` does it, recorded in memory.

use crate::convert::{dtype_code, push_value};
use crate::options::{run_options, InputTable};
use crate::{master_err, SIGNAL_POLL};
use master::simulation::{RunEnd, SimulateOptions, Simulation};
use master::{Results, StopToken};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use pyo3::IntoPyObjectExt;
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
    /// Row-major, the time (float64) and each column in its dtype's little-endian bytes
    /// (packed, as numpy lays out a structured array).
    data: Vec<u8>,
    /// Why the run ended early: an FMU terminated it (`fmi2Terminated`), or the timeout.
    ended: Option<String>,
    /// An isolated FMU crashed: the error (the rows are those before it).
    crashed: Option<String>,
}

/// `step_finished` of fmpy: after each recorded row the Python hook's `row(time, values)` is
/// called; a false answer stops the run after that
/// row, as a return of False from fmpy's callback does.
struct StepHook<'a> {
    inner: &'a mut Results,
    hook: Py<PyAny>,
    /// Per column (the run's order), its index among the integer columns, if it is one.
    int_at: Vec<Option<usize>>,
    stop: StopToken,
    /// Set when the hook asked to stop (the run then ends normally, as in fmpy).
    stopped: bool,
    /// An exception the hook raised: the run stops and `simulate` raises it.
    error: Option<PyErr>,
}

impl master::Recorder for StepHook<'_> {
    fn start(&mut self, columns: &[String]) -> master::Result<()> {
        self.inner.start(columns)
    }

    fn integer_columns(&mut self, columns: &[usize]) -> master::Result<()> {
        for (k, &j) in columns.iter().enumerate() {
            if let Some(a) = self.int_at.get_mut(j) {
                *a = Some(k);
            }
        }
        self.inner.integer_columns(columns)
    }

    fn row(&mut self, time: f64, values: &[f64]) -> master::Result<()> {
        self.row_exact(time, values, &[])
    }

    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> master::Result<()> {
        self.inner.row_exact(time, values, ints)?;
        if self.stopped || self.error.is_some() {
            return Ok(());
        }
        let answer = Python::attach(|py| {
            // Integers as Python ints, exactly (fmpy's rows hold them in their own dtype).
            let ordered = (0..values.len())
                .map(|i| match self.int_at.get(i).copied().flatten() {
                    Some(k) if k < ints.len() => ints[k].into_py_any(py),
                    _ => values[i].into_py_any(py),
                })
                .collect::<PyResult<Vec<Py<PyAny>>>>()?;
            self.hook
                .call_method1(py, "row", (time, ordered))
                .and_then(|r| r.is_truthy(py))
        });
        match answer {
            Ok(true) => {}
            Ok(false) => self.stopped = true,
            Err(e) => self.error = Some(e),
        }
        if self.stopped || self.error.is_some() {
            self.stop.request();
        }
        Ok(())
    }

    fn finish(&mut self) -> master::Result<()> {
        self.inner.finish()
    }
}

/// What the simulation thread hands back: the table, or the engine's error, or the
/// exception of the step hook.
enum Outcome {
    Table(Table),
    Failed(master::Error),
    HookRaised(PyErr),
}

fn run(path: PathBuf, opts: SimulateOptions, hook: Option<Py<PyAny>>) -> Outcome {
    let mut sim = match Simulation::prepare(&path, &opts) {
        Ok(s) => s,
        Err(e) => return Outcome::Failed(e),
    };
    let mut results = Results::new();
    let (end, hook_stopped) = match hook {
        Some(hook) => {
            let columns = sim.system.columns().to_vec();
            let dtypes: Vec<&str> = columns
                .iter()
                .map(|c| {
                    sim.system
                        .variable(c)
                        .map(|(_, v)| dtype_code(v))
                        .unwrap_or("d")
                })
                .collect();
            if let Err(e) = Python::attach(|py| hook.call_method1(py, "start", (columns, dtypes))) {
                return Outcome::HookRaised(e);
            }
            let stop = opts.stop.clone().unwrap_or_default();
            let mut rec = StepHook {
                inner: &mut results,
                hook,
                int_at: vec![None; sim.system.columns().len()],
                stop,
                stopped: false,
                error: None,
            };
            let end = sim.run(&mut rec, None);
            if let Some(e) = rec.error.take() {
                return Outcome::HookRaised(e);
            }
            (end, rec.stopped)
        }
        None => (sim.run(&mut results, None), false),
    };
    let mut crashed = None;
    let ended = match end {
        Ok(RunEnd::Completed) => None,
        Ok(RunEnd::Terminated(message)) => Some(message),
        // step_finished returned False: a normal end, as in fmpy.
        Err(master::Error::Interrupted { .. }) if hook_stopped => {
            if let Err(e) = sim.system.terminate() {
                return Outcome::Failed(e);
            }
            None
        }
        // A timeout keeps what was computed, as fmpy's `timeout` does.
        Err(master::Error::Interrupted { time }) => Some(format!("stopped at t = {time}")),
        // The rows before the crash go with the error (`MasterError.result`).
        Err(e @ master::Error::Crashed { .. }) => {
            crashed = Some(e.to_string());
            None
        }
        Err(e) => return Outcome::Failed(e),
    };
    let sys = &sim.system;
    // The engine records a single FMU's columns in fmpy's order already.
    let columns = results.columns.clone();
    let dtypes = columns
        .iter()
        .map(|c| sys.variable(c).map(|(_, v)| dtype_code(v)).unwrap_or("d"))
        .collect::<Vec<_>>();
    // The rows go once into the little-endian bytes NumPy reads.
    let width = results.columns.len() + 1;
    let mut int_at = vec![None; results.columns.len()];
    for (k, &j) in results.integer_columns.iter().enumerate() {
        int_at[j] = Some(k);
    }
    let mut data = Vec::with_capacity(results.data.len() * 8);
    for (r, row) in results.data.chunks_exact(width).enumerate() {
        data.extend_from_slice(&row[0].to_le_bytes());
        let ints = results.row_ints(r);
        for (i, code) in dtypes.iter().enumerate() {
            push_value(&mut data, code, row[1 + i], int_at[i].map(|k| ints[k]));
        }
    }
    Outcome::Table(Table {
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
/// isolated FMU that crashed (the rows are those before it). `options` are the run's
/// arguments (`gos_fmi._run._options`); `step_hook` an object with `start(columns, dtypes)`
/// and `row(time, values) -> bool` (fmpy's `step_finished`); `timeout` seconds of wall time.
#[pyfunction]
#[pyo3(signature = (path, options, input_table=None, *, step_hook=None))]
#[allow(clippy::type_complexity)]
pub fn simulate<'py>(
    py: Python<'py>,
    path: PathBuf,
    options: &str,
    input_table: Option<InputTable>,
    step_hook: Option<Py<PyAny>>,
) -> PyResult<(
    Vec<String>,
    Vec<&'static str>,
    Bound<'py, PyBytes>,
    Option<String>,
    Option<String>,
)> {
    crate::log_bridge::install();
    let stop = StopToken::new();
    let (opts, limit) = run_options(options, input_table)?;
    let opts = SimulateOptions {
        stop: Some(stop.clone()),
        ..opts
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
            run(path, opts, step_hook)
        })
        .map_err(|e| {
            crate::MasterError::new_err(format!("cannot start the simulation thread: {e}"))
        })?;
    let started = Instant::now();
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
        Ok(Outcome::Table(t)) => t,
        Ok(Outcome::Failed(e)) => return Err(master_err(e)),
        Ok(Outcome::HookRaised(e)) => return Err(e),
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
