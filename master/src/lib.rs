//! FMI 2.0 Co-Simulation master library: loads any FMI 2.0 CS FMU, runs single FMUs and
//! SSP 1.0 systems with fixed-step Jacobi or Gauss–Seidel, records results, and saves and
//! restores the state of a whole system.
//!
//! - [`md`]: modelDescription.xml parser.
//! - [`fmu`]: loading ([`Fmu::load`], [`preload_library`]) and the instance API ([`Instance`]).
//! - [`ssp`]: SSD/SSP parser and loader ([`ssp::load`]).
//! - [`system`]: [`SystemBuilder`], [`System`], [`Snapshot`].
//! - [`results`]: [`Recorder`], [`Results`] (in memory), [`CsvWriter`].

pub mod error;
pub mod experiment;
pub mod fmu;
pub mod interrupt;
pub mod md;
pub mod results;
pub mod ssp;
pub mod system;
mod xmltree;

pub use error::{Error, Result};
pub use fmi2::model::{Causality, Value, VarType, Variability};
pub use fmu::{preload_library, Fmu, FmuState, Instance, LogLevel};
pub use md::{ModelDescription, ScalarVariable};
pub use results::{CsvWriter, NoRecorder, Recorder, Results, Tee};
pub use system::{Algorithm, RecordSelection, Snapshot, System, SystemBuilder, Transform, VarRef};

/// Loads what `path` names as a system builder: a `.ssp`/`.ssd` system or a single `.fmu`.
pub fn load_any(path: &std::path::Path) -> Result<SystemBuilder> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "ssp" | "ssd" => Ok(ssp::load(path)?.builder),
        _ => Ok(SystemBuilder::single_fmu(Fmu::load(path)?)),
    }
}
