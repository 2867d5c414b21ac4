//! The paper's experiments on top of the master library: `master experiment wheeled|hand`.
//!
//! Each trial builds its own [`System`](crate::System) from the shipped SSP systems
//! (`target/ssp/*.ssp`), runs the protocol, and branches tasks from saved states. Trials run in
//! parallel (rayon), one system per thread; results are the per-trial CSVs, `summary.json`,
//! `summary.md` and the figures.

pub mod hand;
pub mod report;
pub mod wheeled;

use crate::error::{Error, Result};
use crate::ssp;
use crate::system::{RecordSelection, SystemBuilder};
use crate::Value;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Set by a SIGINT/SIGTERM handler: running trials stop at their next macro step and the
/// experiment writes what the finished trials produced.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// True once an interrupt was requested.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Where the packaged systems are: `--systems DIR`, else `target/ssp` next to this executable
/// (`target/release/master` → `target/ssp`), else `./target/ssp`.
pub fn default_systems_dir() -> PathBuf {
    if let Ok(exe) = std::env::current_exe() {
        if let Some(target) = exe.parent().and_then(Path::parent) {
            let d = target.join("ssp");
            if d.is_dir() {
                return d;
            }
        }
    }
    PathBuf::from("target").join("ssp")
}

/// Loads `<dir>/<name>.ssp` once; trials clone the builder (the FMUs are shared, the instances
/// are not).
pub fn load_system(dir: &Path, name: &str, record: &[&str]) -> Result<SystemBuilder> {
    let path = dir.join(format!("{name}.ssp"));
    if !path.is_file() {
        return Err(Error::system(format!(
            "{} not found: build the systems with `cargo xtask fmus` (or pass --systems DIR)",
            path.display()
        )));
    }
    let mut b = ssp::load(&path)?.builder;
    b.record(RecordSelection::Names(record.iter().map(|s| s.to_string()).collect()));
    Ok(b)
}

/// Applies `component.variable=value` overrides to a builder.
pub fn apply(b: &mut SystemBuilder, settings: &[(String, Value)]) {
    for (name, v) in settings {
        let (c, var) = name.split_once('.').expect("component.variable");
        b.set(c, var, v.clone());
    }
}

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress(total: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(total);
    pb.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} trials, {elapsed} elapsed, ~{eta} left")
            .unwrap()
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// A rayon pool with `jobs` threads (0 = all cores).
pub fn pool(jobs: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| Error::system(format!("thread pool: {e}")))
}

/// Creates the output directory.
pub fn out_dir(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))
}
