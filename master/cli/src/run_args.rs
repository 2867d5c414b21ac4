//! The options of one run, one type for every host: `master simulate` parses them from its
//! command line (clap), the Python package hands them over as JSON (serde, the names of the
//! fields), and [`RunArgs::options`] turns them into the engine's [`SimulateOptions`] with
//! every check in this one place.

use crate::isolate_args::IsolateArgs;
use master::{InterfaceType, LoadOptions, LogLevel, RecordSelection, SimulateOptions, Solver};
use serde::Deserialize;
use std::path::PathBuf;

/// What a run is configured with; unset fields keep what the FMU or the system says
/// (DefaultExperiment, the SSD's annotations).
#[derive(clap::Args, Deserialize, Debug, Clone, Default)]
#[serde(default, deny_unknown_fields)]
pub struct RunArgs {
    /// Start time (default: DefaultExperiment, else 0).
    #[arg(long)]
    pub start_time: Option<f64>,
    /// Stop time (default: DefaultExperiment).
    #[arg(long)]
    pub stop_time: Option<f64>,
    /// Macro step size (default: DefaultExperiment / SSD annotation).
    #[arg(long, value_parser = positive_arg)]
    pub step_size: Option<f64>,
    /// Record only the communication points on multiples of DT (a multiple of the step size),
    /// and the last one.
    #[arg(long, value_name = "DT", value_parser = positive_arg)]
    pub output_interval: Option<f64>,
    /// NAME=VALUE set before initialization ends (NAME = variable, or component.variable in a system;
    /// an FMI 3.0 structural parameter is set in Configuration Mode, before the others).
    #[arg(long = "start-value", visible_alias = "set", value_name = "NAME=VALUE")]
    pub start_values: Vec<String>,
    /// Input signals: a CSV with `time` first, then columns named like unconnected inputs
    /// (Real interpolated linearly, Integer and Boolean held).
    #[arg(long, value_name = "FILE.csv")]
    pub input: Option<PathBuf>,
    /// Recorded variables: NAME,... | all | none | outputs (default: every output).
    #[arg(long, value_parser = record_selection)]
    #[serde(deserialize_with = "record_names")]
    pub record: Option<RecordSelection>,
    /// Master algorithm (default: the SSD annotation, else jacobi).
    #[arg(long, value_parser = ["jacobi", "gauss-seidel"])]
    pub algorithm: Option<String>,
    /// Gauss–Seidel order: component names separated by commas.
    #[arg(long, value_delimiter = ',')]
    pub order: Option<Vec<String>>,
    /// Relative tolerance for every FMU's fmi2SetupExperiment and of the Model Exchange
    /// solver (default: each FMU's DefaultExperiment tolerance; none if it has none, and 1e-5
    /// for the solver).
    #[arg(long, alias = "relative-tolerance", value_parser = positive_arg)]
    #[serde(alias = "relative_tolerance")]
    pub tolerance: Option<f64>,
    /// The FMUs' interface (default: CoSimulation if the FMU has it, else ModelExchange).
    #[arg(long, value_parser = ["CoSimulation", "ModelExchange"])]
    #[serde(alias = "fmi_type")]
    pub interface_type: Option<String>,
    /// Model Exchange solver: cvode (variable-step BDF of the diffsol crate) or euler
    /// (fixed-step, one step per communication step as fmpy's Euler); fmpy's names CVode and
    /// Euler too.
    #[arg(long, value_name = "cvode|euler")]
    pub solver: Option<String>,
    /// Model Exchange, a single FMU: also record the rows just before and just after each
    /// event, at its time (fmpy's record_events; default true as fmpy; a system records only
    /// its communication points; absent from JSON: false).
    #[arg(long, value_name = "BOOL", default_value_t = true, num_args = 0..=1,
          default_missing_value = "true", action = clap::ArgAction::Set)]
    pub record_events: bool,
    /// COMPONENT=OTHER.fmu: run the system with that component's FMU replaced (repeatable).
    /// Its connections are kept (each connected variable must exist in the replacement);
    /// bindings and start values of variables it lacks are dropped with a warning.
    #[arg(long, value_name = "COMP=FILE.fmu")]
    #[serde(deserialize_with = "replacements")]
    pub replace: Vec<master::ssp::Replacement>,
    /// Most bytes unpacking one FMU or SSP archive may write (e.g. 500M, 4G; default 1G).
    #[arg(long, value_name = "SIZE", value_parser = master::import::parse_size)]
    pub unpack_limit: Option<u64>,
    /// Stop after this many seconds of wall time, as on SIGINT (rows kept; `master simulate`
    /// exits with status 124).
    #[arg(long, value_name = "SECONDS", value_parser = positive_arg)]
    pub timeout: Option<f64>,
    /// The isolation options (in JSON an object of their own).
    #[command(flatten)]
    pub isolate: IsolateArgs,
    /// Print everything the FMUs log (and switch on their debug logging).
    #[arg(short, long, conflicts_with = "quiet")]
    pub verbose: bool,
    /// Print nothing but errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// An option whose value is wrong: the host reports it as a usage error (the Python package
/// as `ValueError`), unlike a file that cannot be read, which is the master's error.
#[derive(Debug, thiserror::Error)]
pub enum OptionsError {
    /// A value outside what the option takes.
    #[error("{0}")]
    Invalid(String),
    /// What the options name could not be read (the input CSV).
    #[error(transparent)]
    Master(#[from] master::Error),
}

/// The rule of the step size, the output interval, the tolerance and the timeout.
fn positive(x: f64) -> bool {
    x > 0.0 && x.is_finite()
}

/// A positive number on the command line (else clap's usage error).
fn positive_arg(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(x) if positive(x) => Ok(x),
        _ => Err(format!("\"{s}\" is not a positive number")),
    }
}

fn record_selection(s: &str) -> Result<RecordSelection, String> {
    Ok(RecordSelection::parse(s))
}

/// The Python package's `output`: a list of names (serde), never the command line's text.
fn record_names<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Option<RecordSelection>, D::Error> {
    Ok(Option::<Vec<String>>::deserialize(d)?.map(RecordSelection::Names))
}

/// `COMPONENT=FILE.fmu` texts, as on the command line.
fn replacements<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<Vec<master::ssp::Replacement>, D::Error> {
    Vec::<String>::deserialize(d)?
        .iter()
        .map(|s| s.parse().map_err(serde::de::Error::custom))
        .collect()
}

impl RunArgs {
    /// The options of a JSON object with the fields' names (how the Python package passes them).
    pub fn from_json(text: &str) -> Result<RunArgs, OptionsError> {
        serde_json::from_str(text).map_err(|e| OptionsError::Invalid(format!("options: {e}")))
    }

    /// The engine's options (no stop token: the host adds its own).
    pub fn options(&self) -> Result<SimulateOptions, OptionsError> {
        let invalid = |m: String| Err(OptionsError::Invalid(m));
        for (name, value) in [
            ("step_size", self.step_size),
            ("output_interval", self.output_interval),
            ("relative_tolerance", self.tolerance),
            ("timeout", self.timeout),
        ] {
            match value {
                Some(x) if !positive(x) => {
                    return invalid(format!("{name} must be a positive number, got {x}"))
                }
                _ => {}
            }
        }
        let interface_type = match self.interface_type.as_deref() {
            None => None,
            Some(t) => match InterfaceType::from_name(t) {
                Some(t) => Some(t),
                None => {
                    return invalid(format!(
                        "fmi_type must be 'CoSimulation' or 'ModelExchange', not {t:?}"
                    ))
                }
            },
        };
        let solver = match self.solver.as_deref() {
            None => Solver::default(),
            Some(s) => match Solver::from_name(s) {
                Some(s) => s,
                None => return invalid(format!("solver must be 'CVode' or 'Euler', not {s:?}")),
            },
        };
        let algorithm = match self.algorithm.as_deref() {
            None => None,
            Some(a) => match a.parse() {
                Ok(a) => Some(a),
                Err(_) => {
                    return invalid(format!(
                        "algorithm must be 'jacobi' or 'gauss-seidel', got {a:?}"
                    ))
                }
            },
        };
        let isolate = self
            .isolate
            .options()
            .map_err(|e| OptionsError::Invalid(e.to_string()))?;
        Ok(SimulateOptions {
            start_time: self.start_time,
            stop_time: self.stop_time,
            step_size: self.step_size,
            start_values: self.start_values.clone(),
            algorithm,
            order: self.order.clone(),
            record: self.record.clone(),
            tolerance: self.tolerance,
            replace: self.replace.clone(),
            input: self
                .input
                .as_deref()
                .map(master::input::InputFile::read)
                .transpose()?,
            output_interval: self.output_interval,
            log_level: if self.quiet {
                LogLevel::Quiet
            } else if self.verbose {
                LogLevel::Verbose
            } else {
                LogLevel::Normal
            },
            load: LoadOptions {
                unpack_limit: self
                    .unpack_limit
                    .unwrap_or(master::import::DEFAULT_UNPACK_LIMIT),
            },
            stop: None,
            isolate,
            interface_type,
            model_exchange: master::MeOptions {
                solver,
                record_events: self.record_events,
                ..Default::default()
            },
        })
    }
}

impl From<OptionsError> for master::Error {
    fn from(e: OptionsError) -> master::Error {
        match e {
            OptionsError::Invalid(m) => master::Error::system(m),
            OptionsError::Master(e) => e,
        }
    }
}
