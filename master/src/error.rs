//! The master's error type. Every message names what failed: the file (and line), the
//! component and variable, or the instance, FMI function and simulation time.

use fmi2_abi::Fmi2Status;
use std::path::PathBuf;

/// Result with the master's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong while loading or running FMUs and systems.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A malformed or unsupported XML file (modelDescription.xml, .ssd).
    #[error("{}{}: {message}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Xml {
        path: PathBuf,
        line: Option<usize>,
        message: String,
    },
    /// An FMU or SSP archive that cannot be used (not a zip, missing file, missing binary...).
    #[error("{}: {message}", path.display())]
    Archive { path: PathBuf, message: String },
    /// A file system error.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// An FMI function returned Discard, Error or Fatal (or NULL from fmi2Instantiate).
    #[error("{instance}: {function} returned {} at t = {time}{}", status_name(function, *status), detail(messages))]
    Fmi {
        instance: String,
        function: &'static str,
        time: f64,
        status: Fmi2Status,
        /// Error-level messages the FMU logged during the failing call.
        messages: Vec<String>,
    },
    /// An FMU ended the simulation: `fmi2DoStep` returned `fmi2Discard` and
    /// `fmi2GetBooleanStatus(fmi2Terminated)` is true (FMI 2.0, 4.2.3), `fmi3DoStep` set
    /// terminateSimulation (FMI 3.0, 4.2.1), or a Model Exchange FMU set terminateSimulation
    /// (FMI 2.0, 3.2.2). Not a failure: the run ends normally at `time` (the last successful
    /// time).
    #[error("{instance} ended the simulation at t = {time} ({}){}", by.what(), detail(messages))]
    Terminated {
        instance: String,
        /// The call that ended it.
        by: TerminatedBy,
        time: f64,
        /// What the FMU logged with the Discard.
        messages: Vec<String>,
    },
    /// The child process of an isolated instance ended during a call (a signal, an exit, or
    /// the memory limit's failed allocation): the FMU crashed. The run ends with the rows of
    /// the steps completed before.
    #[error("component {instance}: the FMU crashed ({cause}) in {function} at t = {time}{note}")]
    Crashed {
        instance: String,
        function: &'static str,
        time: f64,
        /// `SIGSEGV`, `exit status 3`, ...
        cause: String,
        /// More about it (the memory limit), or empty.
        note: String,
    },
    /// The run was stopped through its [`crate::StopToken`] (in `master`: SIGINT/SIGTERM or
    /// `--timeout`).
    #[error("interrupted at t = {time}")]
    Interrupted { time: f64 },
    /// A wrong system description or wrong use of the API (unknown variable, type mismatch...).
    #[error("{0}")]
    System(String),
}

fn status_name(function: &str, status: Fmi2Status) -> String {
    versioned_status_name(status, function.starts_with("fmi3"))
}

/// `fmi2Discard` or, for FMI 3.0, `fmi3Discard` (the statuses share their values).
pub(crate) fn versioned_status_name(status: Fmi2Status, fmi3: bool) -> String {
    let name = status.name();
    match name.strip_prefix("fmi2") {
        Some(rest) if fmi3 => format!("fmi3{rest}"),
        _ => name.to_string(),
    }
}

fn detail(messages: &[String]) -> String {
    if messages.is_empty() {
        String::new()
    } else {
        format!(": {}", messages.join("; "))
    }
}

impl Error {
    /// A [`Error::System`] error.
    pub fn system(msg: impl Into<String>) -> Error {
        Error::System(msg.into())
    }

    /// An [`Error::Io`] error for a path.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Error {
        Error::Io {
            path: path.into(),
            source,
        }
    }

    /// An [`Error::Archive`] error for a path.
    pub fn archive(path: impl Into<PathBuf>, message: impl Into<String>) -> Error {
        Error::Archive {
            path: path.into(),
            message: message.into(),
        }
    }
}

/// The call by which an FMU ended the simulation ([`Error::Terminated`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum TerminatedBy {
    Fmi2DoStep = 0,
    Fmi3DoStep = 1,
    Fmi2NewDiscreteStates = 2,
    Fmi2CompletedIntegratorStep = 3,
    Fmi3UpdateDiscreteStates = 4,
    Fmi3CompletedIntegratorStep = 5,
}

impl TerminatedBy {
    fn what(self) -> &'static str {
        match self {
            TerminatedBy::Fmi2DoStep => "fmi2DoStep returned fmi2Discard, fmi2Terminated is true",
            TerminatedBy::Fmi3DoStep => "fmi3DoStep returned terminateSimulation = true",
            TerminatedBy::Fmi2NewDiscreteStates => {
                "fmi2NewDiscreteStates returned terminateSimulation = true"
            }
            TerminatedBy::Fmi2CompletedIntegratorStep => {
                "fmi2CompletedIntegratorStep returned terminateSimulation = true"
            }
            TerminatedBy::Fmi3UpdateDiscreteStates => {
                "fmi3UpdateDiscreteStates returned terminateSimulation = true"
            }
            TerminatedBy::Fmi3CompletedIntegratorStep => {
                "fmi3CompletedIntegratorStep returned terminateSimulation = true"
            }
        }
    }

    /// From its byte (the isolation protocol); unknown bytes are `Fmi2DoStep`.
    pub fn from_u8(b: u8) -> TerminatedBy {
        match b {
            1 => TerminatedBy::Fmi3DoStep,
            2 => TerminatedBy::Fmi2NewDiscreteStates,
            3 => TerminatedBy::Fmi2CompletedIntegratorStep,
            4 => TerminatedBy::Fmi3UpdateDiscreteStates,
            5 => TerminatedBy::Fmi3CompletedIntegratorStep,
            _ => TerminatedBy::Fmi2DoStep,
        }
    }
}
