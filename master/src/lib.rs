//! FMI 2.0 Co-Simulation master library: loads any FMI 2.0 CS FMU, runs single FMUs and
//! SSP 1.0 systems with fixed-step Jacobi or Gauss–Seidel, records results, and saves and
//! restores the state of a whole system.
//!
//! - [`import`]: loading an FMU ([`Fmu::load`], [`preload_library`]), its modelDescription.xml
//!   ([`import::model_description`]) and the instance API ([`Instance`]).
//! - [`ssp`]: SSD/SSP parser and loader ([`ssp::load`]).
//! - [`system`]: [`SystemBuilder`], [`System`], [`Snapshot`].
//! - [`results`]: [`Recorder`], [`Results`] (in memory), [`CsvWriter`].
//! - [`simulation`]: [`Simulation`], what `master simulate` does, for any host.
//! - [`isolate`]: instances in child processes ([`IsolateOptions`]).
//! - [`StopToken`]: how the caller stops a run (the library installs no signal handler).
//!
//! The library prints nothing: its warnings go to the [`log`](https://docs.rs/log) facade
//! with target `"master"`, the messages FMUs log with target `"fmu"`; a host installs the
//! logger it wants (the `master` program prints them to stderr).
//! - [`validate`]: every problem of an FMU or a system (`master validate`).

pub mod error;
pub mod import;
pub mod input;
pub mod isolate;
pub mod results;
pub mod simulation;
pub mod ssp;
mod stop;
pub mod system;
pub mod validate;
mod xmltree;

pub use error::{Error, Result};
pub use fmi2_abi::fmi3::Fmi3Type;
pub use fmi2_abi::{Causality, Value, VarType, Variability};
pub use import::{
    preload_library, Fmu, FmuState, Instance, InterfaceType, LoadOptions, LogLevel, MeOptions,
    ModelDescription, ScalarVariable, Solver,
};
pub use isolate::{IsolateOptions, Isolation};
pub use results::{CsvWriter, NoRecorder, Recorder, Results, Tee};
pub use simulation::{RunEnd, SimulateOptions, Simulation};
pub use stop::StopToken;
pub use system::{
    Algorithm, Inputs, RecordSelection, Snapshot, System, SystemBuilder, Transform, VarRef,
};

/// Loads what `path` names as a system builder: a `.ssp`/`.ssd` system or a single `.fmu`.
pub fn load_any(path: &std::path::Path) -> Result<SystemBuilder> {
    load_named(path).map(|(b, _)| b)
}

/// Like [`load_any`], with the name of what was loaded: the system's name (the SSD's `name`,
/// else its `<System>`'s), or the FMU's `modelName`.
pub fn load_named(path: &std::path::Path) -> Result<(SystemBuilder, String)> {
    load_named_with(path, &[], &LoadOptions::default())
}

/// True if `path` names a system (`.ssp` archive or `.ssd` file, any case), which
/// [`load_named_with`] loads as SSP; anything else is loaded as an FMU.
pub fn is_system_path(path: &std::path::Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp") || e.eq_ignore_ascii_case("ssd"))
}

/// [`load_named`] with components replaced by other FMUs (only for systems) and the given
/// [`LoadOptions`] (the unpack limit).
pub fn load_named_with(
    path: &std::path::Path,
    replacements: &[ssp::Replacement],
    opts: &LoadOptions,
) -> Result<(SystemBuilder, String)> {
    match is_system_path(path) {
        true => {
            let loaded = ssp::load_with(path, replacements, opts)?;
            let name = [&loaded.ssd.name, &loaded.ssd.system_name]
                .into_iter()
                .find(|n| !n.is_empty())
                .cloned()
                .unwrap_or_default();
            Ok((loaded.builder, name))
        }
        false if !replacements.is_empty() => Err(Error::system(format!(
            "replacing a component applies to a system (.ssp, .ssd), not to {}",
            path.display()
        ))),
        false => {
            let fmu = Fmu::load_with(path, opts)?;
            let name = fmu.md.model_name.clone();
            Ok((SystemBuilder::single_fmu(fmu), name))
        }
    }
}

/// The result file `master simulate` writes when no `--output` is given: `<name>_out.csv`, as
/// fmpy and the FMU Compliance Checker name theirs, with `name` made file-safe; the file's stem
/// where the model or system has no name.
pub fn default_output(path: &std::path::Path, name: &str) -> std::path::PathBuf {
    let stem = if name.trim().is_empty() {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "model".into())
    } else {
        name.to_string()
    };
    let safe: String = stem
        .chars()
        .map(|c| {
            if c.is_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    std::path::PathBuf::from(format!("{safe}_out.csv"))
}

#[cfg(test)]
mod tests {
    use super::default_output;
    use std::path::{Path, PathBuf};

    #[test]
    fn default_output_is_name_out_csv_and_file_safe() {
        let p = Path::new("dir/x.fmu");
        assert_eq!(
            default_output(p, "Controller4"),
            PathBuf::from("Controller4_out.csv")
        );
        assert_eq!(default_output(p, "a/b c"), PathBuf::from("a_b_c_out.csv"));
        assert_eq!(default_output(p, " "), PathBuf::from("x_out.csv"));
    }
}
