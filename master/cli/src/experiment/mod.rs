//! The paper's experiments on top of the master library: `master experiment wheeled|hand`.
//!
//! Both run on one skeleton ([`trial`]): each trial builds its own [`System`](master::System)
//! from the shipped SSP systems (`target/ssp/*.ssp`), runs the protocol, and branches tasks
//! from saved states. Results are the per-trial CSVs (written by the library's recorder),
//! `summary.json`, `summary.md` and the figures; the run returns a [`Report`] that the command
//! line prints. Geometry and protocol constants are read from the FMUs' own variables.

pub mod command;
pub mod hand;
pub mod parts;
pub mod report;
pub mod sweep;
pub mod trial;
pub mod wheeled;

pub use command::{command, CommonArgs, ExperimentCommand, HandArgs, MergeArgs, WheeledArgs};

use indicatif::{ProgressBar, ProgressStyle};
use master::{ssp, Error, RecordSelection, Result, SystemBuilder};
use std::path::{Path, PathBuf};

/// Seed of trial 0 unless `--seed` says otherwise (trial k uses seed + k).
pub const DEFAULT_SEED: u64 = 1;
/// Worker threads unless `--jobs` says otherwise (0 = all cores).
pub const DEFAULT_JOBS: usize = 0;

/// The options every experiment has.
#[derive(Clone, Debug)]
pub struct CommonOptions {
    /// Trials `first_trial..first_trial + trials` run (`--trial-range`); trial k has seed
    /// `seed + k`.
    pub trials: usize,
    pub first_trial: usize,
    pub seed: u64,
    /// Worker threads (0 = all cores).
    pub jobs: usize,
    pub out: PathBuf,
    /// Folder of the packaged systems (`*.ssp`).
    pub systems: PathBuf,
    /// `component.variable=VALUE` settings for every setup with that component (`--set`).
    pub overrides: Vec<String>,
    /// Components run with another FMU (`--replace`), in every setup that has them.
    pub replace: Vec<ssp::Replacement>,
}

impl CommonOptions {
    /// Writes `summary.json` into the output folder, noting the first trial of a part
    /// (`--trial-range` not starting at 0), so that parts are told apart when merged.
    pub fn write_summary_json(&self, mut summary: serde_json::Value) -> Result<()> {
        if self.first_trial != 0 {
            summary["first_trial"] = serde_json::json!(self.first_trial);
        }
        report::write_json(&self.out.join(crate::layout::SUMMARY_JSON), &summary)
    }

    /// The defaults of experiment `name` with `trials` trials: output into
    /// `results/<name>`, the systems next to this program.
    pub fn defaults(name: &str, trials: usize) -> CommonOptions {
        CommonOptions {
            trials,
            first_trial: 0,
            seed: DEFAULT_SEED,
            jobs: DEFAULT_JOBS,
            out: PathBuf::from("results").join(name),
            systems: default_systems_dir(),
            overrides: Vec::new(),
            replace: Vec::new(),
        }
    }

    /// `" (trials A..B)"` for a part that does not start at trial 0, else nothing.
    pub fn range_note(&self) -> String {
        if self.first_trial == 0 {
            String::new()
        } else {
            format!(
                " (trials {}..{})",
                self.first_trial,
                self.first_trial + self.trials
            )
        }
    }
}

/// What a run or a merge leaves: where its files are and its table (the text of `summary.md`).
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    pub out: PathBuf,
    pub table: String,
}

/// A finished run: the results of the trials that completed, the report of them, and the
/// first error of the others (an interrupt, a failing FMU).
#[derive(Debug)]
pub struct Outcome<T> {
    pub trials: Vec<T>,
    pub report: Report,
    pub error: Option<Error>,
}

impl<T> Outcome<T> {
    /// The trials if every one finished, else the first error.
    pub fn into_trials(self) -> Result<Vec<T>> {
        match self.error {
            Some(e) => Err(e),
            None => Ok(self.trials),
        }
    }
}

/// Where the packaged systems are: `--systems DIR`, else `$GOS_SYSTEMS` (the `gos-master`
/// console script of the Python package sets it to the package's systems), else `ssp` beside
/// this executable's folder (`target/release/master` → `target/ssp`, `target/dist/bin/master` →
/// `target/dist/ssp`), else `./target/ssp`.
pub fn default_systems_dir() -> PathBuf {
    if let Some(d) = std::env::var_os("GOS_SYSTEMS").filter(|d| !d.is_empty()) {
        return PathBuf::from(d);
    }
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

/// `--isolate` of this process's experiment, applied to every system it loads.
static ISOLATION: std::sync::OnceLock<master::IsolateOptions> = std::sync::OnceLock::new();

/// Sets the isolation of every system [`load_system`] loads from now on (once per process).
pub fn set_isolation(o: master::IsolateOptions) {
    let _ = ISOLATION.set(o);
}

/// Loads `<dir>/<name>.ssp` once, with the `--replace` replacements whose component it has;
/// trials clone the builder (the FMUs are shared, the instances are not). Every system built
/// from it stops on the process's stop token ([`crate::signals::token`]).
/// and is isolated as `--isolate` says.
pub fn load_system(
    dir: &Path,
    name: &str,
    record: &[&str],
    replace: &[ssp::Replacement],
) -> Result<SystemBuilder> {
    let path = dir.join(format!("{name}.ssp"));
    if !path.is_file() {
        return Err(Error::system(format!(
            "{} not found: build the systems with `cargo xtask fmus` (or pass --systems DIR)",
            path.display()
        )));
    }
    let loaded = ssp::load(&path)?;
    let here: Vec<ssp::Replacement> = replace
        .iter()
        .filter(|r| loaded.ssd.components.iter().any(|c| c.name == r.component))
        .cloned()
        .collect();
    let mut b = if here.is_empty() {
        loaded.builder
    } else {
        ssp::load_with(&path, &here, &master::LoadOptions::default())?.builder
    };
    b.record(RecordSelection::Names(
        record.iter().map(|s| s.to_string()).collect(),
    ))
    .stop_token(crate::signals::token().clone());
    if let Some(o) = ISOLATION.get() {
        b.isolate(o.clone());
    }
    Ok(b)
}

/// Refuses a `--set` whose component none of the experiment's systems has, or whose variable
/// no system with that component has (a misspelt `plnt.seed=3` or `plant.sead=3` would
/// otherwise change nothing or fail in every trial), and a `--replace` of an unknown component.
pub fn check_settings(
    replace: &[ssp::Replacement],
    overrides: &[String],
    builders: &[SystemBuilder],
) -> Result<()> {
    for o in overrides {
        let (name, _) = o.split_once('=').ok_or_else(|| {
            Error::system(format!("--set {o}: expected component.variable=VALUE"))
        })?;
        let (comp, var) = name.trim().split_once('.').unwrap_or(("", name.trim()));
        let with: Vec<&SystemBuilder> = builders
            .iter()
            .filter(|b| b.component_names().iter().any(|n| n == comp))
            .collect();
        if with.is_empty() {
            let mut all: Vec<String> = builders.iter().flat_map(|b| b.component_names()).collect();
            all.sort();
            all.dedup();
            return Err(Error::system(format!(
                "--set {o}: no setup of this experiment has a component {comp} (components: {})",
                all.join(", ")
            )));
        }
        if let Some(e) = with
            .iter()
            .map(|b| b.variable(name.trim()))
            .find_map(|r| r.err())
        {
            return Err(Error::system(format!(
                "--set {o}: no variable {var} in component {comp} ({e})"
            )));
        }
    }
    for r in replace {
        if !builders
            .iter()
            .any(|b| b.component_names().contains(&r.component))
        {
            return Err(Error::system(format!(
                "--replace {}={}: no setup of this experiment has a component {}",
                r.component,
                r.fmu.display(),
                r.component
            )));
        }
    }
    Ok(())
}

/// `--replace` as it enters a part's identity: component and FMU file name.
pub fn replace_identity(replace: &[ssp::Replacement]) -> Vec<String> {
    replace
        .iter()
        .map(|r| {
            let file = r.fmu.file_name().map_or_else(
                || r.fmu.display().to_string(),
                |f| f.to_string_lossy().into_owned(),
            );
            format!("{}={file}", r.component)
        })
        .collect()
}

/// Applies the user's `--set comp.var=VALUE` texts to the components this system has.
pub fn apply_user(b: &mut SystemBuilder, overrides: &[String]) -> Result<()> {
    let names = b.component_names();
    for o in overrides {
        let comp = o.split_once('.').map(|(c, _)| c.trim()).unwrap_or("");
        if names.iter().any(|n| n == comp) {
            b.set_text(o)?;
        } else if !o.contains('.') || !o.contains('=') {
            return Err(Error::system(format!(
                "--set {o}: expected component.variable=VALUE"
            )));
        }
    }
    Ok(())
}

/// A progress bar on stderr (drawn only when stderr is a terminal).
pub fn progress(total: u64, what: &str) -> ProgressBar {
    let pb = ProgressBar::new(total);
    pb.set_style(
        ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} trials, {elapsed} elapsed, ~{eta} left",
        )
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

/// Writes `summary.md` and returns the report of it.
pub fn write_report(out: &Path, table: String) -> Result<Report> {
    let path = out.join("summary.md");
    std::fs::write(&path, &table).map_err(|e| Error::io(&path, e))?;
    Ok(Report {
        out: out.to_path_buf(),
        table,
    })
}
