//! "Simulate like `master simulate`" for any host (the `master` program, a Python module, a
//! GUI): [`Simulation::prepare`] loads an FMU or a system and configures it from
//! [`SimulateOptions`], [`Simulation::run`] runs it from start to stop into a [`Recorder`].
//! Where the results go, what a progress display looks like and what a signal does stay with
//! the caller.

use crate::error::{Error, Result};
use crate::import::{LoadOptions, LogLevel};
use crate::input::{InputFile, InputTable};
use crate::results::{EveryNth, Recorder};
use crate::ssp::Replacement;
use crate::system::{Algorithm, Inputs, RecordSelection, System, SystemBuilder};
use crate::StopToken;
use std::path::Path;

/// What a simulation is configured with; `None` and empty fields keep what the FMU or the
/// system says (DefaultExperiment, the SSD's annotations). These are the options of
/// `master simulate`.
#[derive(Clone, Debug, Default)]
pub struct SimulateOptions {
    /// Start time (default: DefaultExperiment, else 0).
    pub start_time: Option<f64>,
    /// Stop time (default: DefaultExperiment).
    pub stop_time: Option<f64>,
    /// Macro step size (default: DefaultExperiment / the SSD's execution annotation).
    pub step_size: Option<f64>,
    /// `NAME=VALUE` texts set before initialization ends (`variable` of one FMU,
    /// `component.variable` in a system); they come after the input's start values and win.
    pub start_values: Vec<String>,
    /// Master algorithm (default: the SSD's annotation, else Jacobi).
    pub algorithm: Option<Algorithm>,
    /// Gauss–Seidel order: component names.
    pub order: Option<Vec<String>>,
    /// Recorded variables (default: every output).
    pub record: Option<RecordSelection>,
    /// Relative tolerance for every FMU's `fmi2SetupExperiment` (default: each FMU's own).
    pub tolerance: Option<f64>,
    /// Components run with another FMU (only for systems). A start value of a replaced
    /// component's variable that the replacement lacks is dropped with a warning.
    pub replace: Vec<Replacement>,
    /// Input signals, set before every step (and at the start time as start values).
    pub input: Option<InputFile>,
    /// Record only the communication points on multiples of this interval (a multiple of the
    /// step size) and the last one.
    pub output_interval: Option<f64>,
    /// What the FMUs' log messages are forwarded to the `log` facade.
    pub log_level: LogLevel,
    /// How the FMU or system is loaded (the unpack limit).
    pub load: LoadOptions,
    /// The token that stops the run (see [`StopToken`]); none: it runs to the stop time.
    pub stop: Option<StopToken>,
    /// Which instances run in child processes (see [`crate::isolate`]).
    pub isolate: crate::IsolateOptions,
    /// The interface of every FMU (fmpy's `fmi_type`; default: Co-Simulation if the FMU has
    /// it, else Model Exchange).
    pub interface_type: Option<crate::InterfaceType>,
    /// How Model Exchange instances are integrated (their relative tolerance is `tolerance`).
    pub model_exchange: crate::MeOptions,
}

/// How a run that returned no error ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RunEnd {
    /// It reached the stop time.
    Completed,
    /// An FMU ended it (`fmi2Terminated`, FMI 2.0 section 4.2.3): a normal end. The text is
    /// that of [`Error::Terminated`]; the row at the FMU's last successful time is recorded.
    Terminated(String),
}

/// A loaded, configured and built system, ready to [`Simulation::run`].
#[derive(Debug)]
pub struct Simulation {
    /// The built system (in Initialization Mode done, at the start time).
    pub system: System,
    /// The name of what was loaded: the system's name, or the FMU's `modelName` (e.g. for
    /// [`crate::default_output`]).
    pub name: String,
    /// The input signals bound to the system's inputs.
    inputs: Option<InputTable>,
    /// Record every n-th row (the output interval in steps), if set.
    every: Option<u64>,
}

impl Simulation {
    /// Loads `path` (`.fmu`, `.ssp` or `.ssd`) and configures and builds it as `master
    /// simulate` does: settings, the input's start values, then the start values, then the
    /// system is built, the inputs are bound and the output interval checked against the
    /// step size.
    pub fn prepare(path: &Path, opts: &SimulateOptions) -> Result<Simulation> {
        let (b, name) = Simulation::configure(path, opts)?;
        Simulation::finish(b, name, opts)
    }

    /// The first half of [`Simulation::prepare`]: loaded and configured, the start values set,
    /// not yet built (a host may set more values on the builder before [`Simulation::finish`]).
    /// Gives the builder and the name of what was loaded.
    pub fn configure(path: &Path, opts: &SimulateOptions) -> Result<(SystemBuilder, String)> {
        let (mut b, name) = crate::load_named_with(path, &opts.replace, &opts.load)?;
        b.log_level(opts.log_level)
            .define_stop_time(true)
            .isolate(opts.isolate.clone());
        if let Some(t) = opts.start_time {
            b.start_time(t);
        }
        if let Some(t) = opts.stop_time {
            b.stop_time(t);
        }
        if let Some(h) = opts.step_size {
            b.step_size(h);
        }
        if let Some(t) = opts.tolerance {
            b.tolerance(t);
        }
        if let Some(t) = opts.interface_type {
            b.interface_type(t);
        }
        b.model_exchange(opts.model_exchange);
        if let Some(alg) = &opts.algorithm {
            b.algorithm(alg.clone());
        }
        if let Some(o) = &opts.order {
            b.order(o.clone());
        }
        if let Some(r) = &opts.record {
            b.record(r.clone());
        }
        if let Some(s) = &opts.stop {
            b.stop_token(s.clone());
        }
        // The input's values at the start time are start values; the start values given
        // after them win.
        if let Some(f) = &opts.input {
            let t0 = opts.start_time.or(b.get_start_time()).unwrap_or(0.0);
            f.set_start_values(&mut b, t0)?;
        }
        for sv in &opts.start_values {
            // A start value of a replaced component's variable that its new FMU lacks is
            // dropped.
            let name = sv.split_once('=').map_or(sv.as_str(), |(n, _)| n.trim());
            if let Some(r) = opts
                .replace
                .iter()
                .find(|r| name.starts_with(&format!("{}.", r.component)))
            {
                if b.variable(name).is_err() {
                    log::warn!(
                        target: "master",
                        "replacing {} by {}: start value {sv} dropped: the replacement has no variable {}",
                        r.component,
                        r.fmu.display(),
                        &name[r.component.len() + 1..]
                    );
                    continue;
                }
            }
            b.set_text(sv)?;
        }
        Ok((b, name))
    }

    /// The second half of [`Simulation::prepare`]: builds the system (initialization), binds
    /// the inputs and checks the output interval against the step size.
    pub fn finish(b: SystemBuilder, name: String, opts: &SimulateOptions) -> Result<Simulation> {
        // A component to isolate that the system lacks is a typo (experiments, whose setups
        // differ, do not check this).
        let names = b.component_names();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        if let Some(u) = opts.isolate.unknown(&names).first() {
            return Err(Error::system(format!(
                "isolation: no component \"{u}\" (components: {})",
                names.join(", ")
            )));
        }
        let system = b.build()?;
        let inputs = opts.input.clone().map(|f| f.bind(&system)).transpose()?;
        let every = match opts.output_interval {
            Some(dt) => {
                let h = system.step_size();
                let m = (dt / h).round();
                if dt.is_nan() || dt <= 0.0 || m < 1.0 || (m * h - dt).abs() > 1e-9 * dt {
                    return Err(Error::system(format!(
                        "output interval {dt} is not a multiple of the step size {h}"
                    )));
                }
                Some(m as u64)
            }
            None => None,
        };
        Ok(Simulation {
            system,
            name,
            inputs,
            every,
        })
    }

    /// One macro step, the inputs set first (as [`Simulation::run`] does before every step).
    pub fn step(&mut self) -> Result<()> {
        if let Some(i) = self.inputs.as_mut() {
            let t = self.system.time();
            i.apply(&mut self.system, t)?;
        }
        self.system.step()
    }

    /// Steps until `t_end` as [`System::advance_to`] does, the inputs set before every step.
    pub fn advance_to(&mut self, t_end: f64, rec: &mut dyn Recorder) -> Result<()> {
        let inputs = self.inputs.as_mut().map(|i| i as &mut dyn Inputs);
        self.system.advance_to_with(t_end, rec, None, inputs)
    }

    /// Runs from the start to the stop time into `rec` (through [`EveryNth`] when an output
    /// interval is set), handing the inputs their values before every step; `progress` is
    /// called every 256 steps with the time. On a normal end (the stop time, or an FMU that
    /// terminated the run) calls `fmi2Terminate` on every instance. A stop requested on the
    /// token is [`Error::Interrupted`], every row recorded until then in `rec`.
    pub fn run(
        &mut self,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<RunEnd> {
        let mut thinned;
        let rec: &mut dyn Recorder = match self.every {
            Some(n) => {
                thinned = EveryNth::new(rec, n);
                &mut thinned
            }
            None => rec,
        };
        let inputs = self.inputs.as_mut().map(|i| i as &mut dyn Inputs);
        match self.system.simulate_with(rec, progress, inputs) {
            Ok(()) => {
                self.system.terminate()?;
                Ok(RunEnd::Completed)
            }
            Err(e @ Error::Terminated { .. }) => {
                self.system.terminate()?;
                Ok(RunEnd::Terminated(e.to_string()))
            }
            Err(e) => Err(e),
        }
    }
}
