//! `System`: an FMU or a system stepped from Python. Values set before the first step (or
//! [`System::initialize`]) are start values and parameters; after it they are set on the
//! running instances. The GIL is released while the master loads and steps.

use crate::convert::{from_value, to_value};
use crate::master_err;
use crate::options::{run_options, InputTable};
use master::simulation::{SimulateOptions, Simulation};
use master::{SystemBuilder, VarType};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use pyo3::IntoPyObjectExt;
use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard};

enum Phase {
    /// Loaded, not yet initialized: sets go to the builder.
    Configuring(Box<Configuring>),
    Running(Box<Simulation>),
    Closed,
}

/// A system being configured: the builder and what [`Simulation::finish`] needs.
struct Configuring {
    builder: SystemBuilder,
    name: String,
    options: SimulateOptions,
}

/// An FMU (`.fmu`) or a system (`.ssp`, `.ssd`) loaded into the master.
#[pyclass(module = "gos_fmi._native")]
pub struct System {
    phase: Mutex<Phase>,
}

/// A saved state of every instance of a `System` (`System.save_state()`).
#[pyclass(module = "gos_fmi._native")]
pub struct State {
    snapshot: master::Snapshot,
}

#[pymethods]
impl State {
    /// The time the state was saved at.
    #[getter]
    fn time(&self) -> f64 {
        self.snapshot.time()
    }
}

fn closed() -> PyErr {
    crate::MasterError::new_err("the System is closed")
}

impl System {
    fn lock(&self) -> MutexGuard<'_, Phase> {
        // A panic inside the master poisons nothing we rely on: the phase is still whole.
        self.phase.lock().unwrap_or_else(|p| p.into_inner())
    }

    /// The running system, initializing it first if it is still being configured.
    fn running<'a>(
        py: Python<'_>,
        phase: &'a mut MutexGuard<'_, Phase>,
    ) -> PyResult<&'a mut Simulation> {
        if matches!(&**phase, Phase::Configuring(_)) {
            let Phase::Configuring(c) = std::mem::replace(&mut **phase, Phase::Closed) else {
                unreachable!()
            };
            let Configuring {
                builder,
                name,
                options,
            } = *c;
            // A failed build leaves the System closed: its instances are gone.
            let sim = py
                .detach(|| Simulation::finish(builder, name, &options))
                .map_err(master_err)?;
            **phase = Phase::Running(Box::new(sim));
        }
        match &mut **phase {
            Phase::Running(s) => Ok(s),
            _ => Err(closed()),
        }
    }
}

impl System {
    /// `f` of the running system (initializing it first, as every read does).
    fn read<T>(&self, py: Python<'_>, f: impl FnOnce(&master::System) -> T) -> PyResult<T> {
        let mut phase = self.lock();
        Ok(f(&System::running(py, &mut phase)?.system))
    }
}

#[pymethods]
impl System {
    /// Loads `path` and configures it with `options`, the arguments `gos_fmi.simulate` takes
    /// (`gos_fmi._run._options`): the same start values, inputs, isolation and limits.
    #[new]
    #[pyo3(signature = (path, options, input_table=None))]
    fn new(
        py: Python<'_>,
        path: PathBuf,
        options: &str,
        input_table: Option<InputTable>,
    ) -> PyResult<System> {
        crate::log_bridge::install();
        let (options, _) = run_options(options, input_table)?;
        let (builder, name) = py
            .detach(|| Simulation::configure(&path, &options))
            .map_err(master_err)?;
        Ok(System {
            phase: Mutex::new(Phase::Configuring(Box::new(Configuring {
                builder,
                name,
                options,
            }))),
        })
    }

    /// Sets a variable by name (`component.variable` in a system): a start value or parameter
    /// before initialization, an input or tunable parameter after it.
    fn set(&self, py: Python<'_>, name: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut phase = self.lock();
        match &mut *phase {
            Phase::Configuring(c) => {
                let v = c.builder.variable(name).map_err(master_err)?;
                let value = to_value(name, v.ty, value)?;
                c.builder.set("", name, value);
                Ok(())
            }
            Phase::Running(s) => {
                let (r, _) = s.system.variable(name).map_err(master_err)?;
                let value = to_value(name, r.ty(), value)?;
                py.detach(|| s.system.set_value(name, value))
                    .map_err(master_err)
            }
            Phase::Closed => Err(closed()),
        }
    }

    /// Ends initialization (`fmi2ExitInitializationMode` of every instance). The first `step`
    /// or read does it by itself.
    fn initialize(&self, py: Python<'_>) -> PyResult<()> {
        let mut phase = self.lock();
        System::running(py, &mut phase).map(|_| ())
    }

    /// Does `n` macro steps (default 1).
    #[pyo3(signature = (n=1))]
    fn step(&self, py: Python<'_>, n: u64) -> PyResult<()> {
        let mut phase = self.lock();
        let sys = System::running(py, &mut phase)?;
        py.detach(|| {
            for _ in 0..n {
                sys.step()?;
            }
            Ok(())
        })
        .map_err(master_err)
    }

    /// Steps until `time` (the last step shortened if the FMUs allow it).
    fn advance_to(&self, py: Python<'_>, time: f64) -> PyResult<()> {
        let mut phase = self.lock();
        let sys = System::running(py, &mut phase)?;
        py.detach(|| sys.advance_to(time, &mut master::NoRecorder))
            .map_err(master_err)
    }

    /// The value of one variable (float, int, bool or str).
    fn get(&self, py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        let mut phase = self.lock();
        let sys = &mut System::running(py, &mut phase)?.system;
        let v = sys.value(name).map_err(master_err)?;
        from_value(py, v)
    }

    /// The values of `names`: when every one is a Real, as float64 little-endian bytes (the
    /// Python side makes the array: the fast path of the common case); else as a list of
    /// the values `get` gives (exact integers, bools, floats).
    fn get_values(&self, py: Python<'_>, names: Vec<String>) -> PyResult<Py<PyAny>> {
        let mut phase = self.lock();
        let sys = &mut System::running(py, &mut phase)?.system;
        let mut refs = Vec::with_capacity(names.len());
        for n in &names {
            let (r, _) = sys.variable(n).map_err(master_err)?;
            if r.ty() == VarType::String {
                return Err(PyTypeError::new_err(format!(
                    "{n} is a String variable: read it with get()"
                )));
            }
            refs.push(r);
        }
        if refs.iter().all(|r| r.ty() == VarType::Real) {
            let mut bytes = Vec::with_capacity(refs.len() * 8);
            for &r in &refs {
                if let master::Value::Real(x) = sys.get(r).map_err(master_err)? {
                    bytes.extend_from_slice(&x.to_le_bytes());
                }
            }
            return PyBytes::new(py, &bytes).into_py_any(py);
        }
        let values = refs
            .iter()
            .map(|&r| from_value(py, sys.get(r).map_err(master_err)?))
            .collect::<PyResult<Vec<_>>>()?;
        values.into_py_any(py)
    }

    /// Saves the state of every instance (`fmi2GetFMUstate`), the time and the exchanged values.
    fn save_state(&self, py: Python<'_>) -> PyResult<State> {
        let mut phase = self.lock();
        let sys = &mut System::running(py, &mut phase)?.system;
        let snapshot = py.detach(|| sys.save_state()).map_err(master_err)?;
        Ok(State { snapshot })
    }

    /// Returns every instance to a state saved by this system.
    fn restore_state(&self, py: Python<'_>, state: &State) -> PyResult<()> {
        let mut phase = self.lock();
        let sys = &mut System::running(py, &mut phase)?.system;
        py.detach(|| sys.restore_state(&state.snapshot))
            .map_err(master_err)
    }

    /// Terminates and frees every instance and removes the unpacked files. Idempotent.
    fn close(&self, py: Python<'_>) -> PyResult<()> {
        let old = std::mem::replace(&mut *self.lock(), Phase::Closed);
        py.detach(move || match old {
            Phase::Running(mut s) => {
                let r = s.system.terminate();
                drop(s);
                r
            }
            _ => Ok(()),
        })
        .map_err(master_err)
    }

    /// The simulation time.
    #[getter]
    fn time(&self, py: Python<'_>) -> PyResult<f64> {
        self.read(py, |s| s.time())
    }

    /// The macro step size.
    #[getter]
    fn step_size(&self, py: Python<'_>) -> PyResult<f64> {
        self.read(py, |s| s.step_size())
    }

    /// The stop time of the experiment.
    #[getter]
    fn stop_time(&self, py: Python<'_>) -> PyResult<f64> {
        self.read(py, |s| s.stop_time())
    }

    /// The macro steps done.
    #[getter]
    fn steps(&self, py: Python<'_>) -> PyResult<u64> {
        self.read(py, |s| s.steps())
    }

    /// The component names (one, the model's, for a single FMU).
    #[getter]
    fn components(&self) -> PyResult<Vec<String>> {
        match &*self.lock() {
            Phase::Configuring(c) => Ok(c.builder.component_names()),
            Phase::Running(s) => Ok(s
                .system
                .component_names()
                .iter()
                .map(|c| c.to_string())
                .collect()),
            Phase::Closed => Err(closed()),
        }
    }

    /// True once `close()` ran.
    #[getter]
    fn closed(&self) -> bool {
        matches!(&*self.lock(), Phase::Closed)
    }
}
