//! The options of a run, as `gos_fmi._run` hands them to `simulate` and `System` alike: one
//! dict, read into [`RunArgs`] and turned into the engine's [`SimulateOptions`] in one place.

use crate::master_err;
use master::simulation::SimulateOptions;
use master::{IsolateOptions, LoadOptions, LogLevel, RecordSelection};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::PathBuf;

/// fmpy's structured input array as (names, times, one column per name).
pub type InputTable = (Vec<String>, Vec<f64>, Vec<Vec<f64>>);

/// The run's arguments after the Python layer checked their types (`gos_fmi._run._options`).
#[derive(FromPyObject, Default)]
#[pyo3(from_item_all)]
pub struct RunArgs {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    pub output_interval: Option<f64>,
    /// `NAME=VALUE` texts, parsed by the master by the variable's type.
    pub start_values: Vec<String>,
    pub input_csv: Option<PathBuf>,
    pub input_table: Option<InputTable>,
    pub output: Option<Vec<String>>,
    pub algorithm: Option<String>,
    pub order: Option<Vec<String>>,
    pub relative_tolerance: Option<f64>,
    /// `"CoSimulation"`, `"ModelExchange"` or none (fmpy's `fmi_type`).
    pub fmi_type: Option<String>,
    /// The Model Exchange solver: `"CVode"` (the BDF of diffsol) or `"Euler"` (fmpy's names).
    pub solver: Option<String>,
    /// fmpy's `record_events` (Model Exchange, a single FMU); absent: false (`System`).
    pub record_events: Option<bool>,
    pub replace: Vec<(String, PathBuf)>,
    /// `"quiet"`, `"normal"` or `"verbose"` (the FMUs' debug logging on).
    pub log_level: String,
    pub isolate: Option<String>,
    pub isolate_memory: Option<u64>,
    pub isolate_exe: Option<PathBuf>,
    pub isolate_spin_us: Option<u64>,
    pub unpack_limit: Option<u64>,
}

impl RunArgs {
    /// The engine's options (no stop token: the caller adds its own).
    pub fn into_options(self) -> PyResult<SimulateOptions> {
        for (name, value) in [
            ("step_size", self.step_size),
            ("output_interval", self.output_interval),
            ("relative_tolerance", self.relative_tolerance),
        ] {
            crate::convert::positive(name, value)?;
        }
        let input = match (self.input_csv, self.input_table) {
            (Some(p), _) => Some(master::input::InputFile::read(&p).map_err(master_err)?),
            (None, Some((names, times, columns))) => Some(
                master::input::InputFile::from_columns(names, times, columns)
                    .map_err(master_err)?,
            ),
            (None, None) => None,
        };
        let log_level = match self.log_level.as_str() {
            "quiet" => LogLevel::Quiet,
            "" | "normal" => LogLevel::Normal,
            "verbose" => LogLevel::Verbose,
            other => {
                return Err(PyValueError::new_err(format!(
                    "log level must be quiet, normal or verbose, not {other:?}"
                )))
            }
        };
        let interface_type = match self.fmi_type.as_deref() {
            None => None,
            Some(t) => Some(master::InterfaceType::from_name(t).ok_or_else(|| {
                PyValueError::new_err(format!(
                    "fmi_type must be 'CoSimulation' or 'ModelExchange', not {t:?}"
                ))
            })?),
        };
        let solver = match self.solver.as_deref() {
            None => master::Solver::default(),
            Some(s) => master::Solver::from_name(s).ok_or_else(|| {
                PyValueError::new_err(format!("solver must be 'CVode' or 'Euler', not {s:?}"))
            })?,
        };
        Ok(SimulateOptions {
            interface_type,
            model_exchange: master::MeOptions {
                solver,
                record_events: self.record_events.unwrap_or(false),
                ..Default::default()
            },
            start_time: self.start_time,
            stop_time: self.stop_time,
            step_size: self.step_size,
            start_values: self.start_values,
            algorithm: crate::convert::algorithm(self.algorithm)?,
            order: self.order,
            record: self.output.map(RecordSelection::Names),
            tolerance: self.relative_tolerance,
            replace: crate::convert::replacements(self.replace),
            input,
            output_interval: self.output_interval,
            log_level,
            load: LoadOptions {
                unpack_limit: self
                    .unpack_limit
                    .unwrap_or(LoadOptions::default().unpack_limit),
            },
            stop: None,
            isolate: IsolateOptions {
                isolation: self
                    .isolate
                    .as_deref()
                    .unwrap_or("none")
                    .parse()
                    .map_err(master_err)?,
                memory_limit: self.isolate_memory,
                executable: self.isolate_exe,
                spin: self.isolate_spin_us.map(std::time::Duration::from_micros),
            },
        })
    }
}
