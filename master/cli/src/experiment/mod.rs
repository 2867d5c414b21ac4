//! The paper's experiments on top of the master library: `master experiment wheeled|hand`.
//!
//! Each trial builds its own [`System`](master::System) from the shipped SSP systems
//! (`target/ssp/*.ssp`), runs the protocol, and branches tasks from saved states. Trials run in
//! parallel (rayon), one system per thread; results are the per-trial CSVs, `summary.json`,
//! `summary.md` and the figures.

pub mod hand;
pub mod parts;
pub mod report;
pub mod sweep;
pub mod wheeled;

use master::{Error, Result};
use master::ssp;
use master::{RecordSelection, SystemBuilder};
use master::Value;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};

/// Running trials stop at their next macro step after SIGINT/SIGTERM; the experiment then
/// writes what the finished trials produced.
pub use master::interrupt::interrupted;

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
    load_system_with(dir, name, record, &[])
}

/// [`load_system`] with the `--replace` replacements whose component this system has.
pub fn load_system_with(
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
        ssp::load_with(&path, &here)?.builder
    };
    b.record(RecordSelection::Names(
        record.iter().map(|s| s.to_string()).collect(),
    ));
    Ok(b)
}

/// Refuses a `--set` or a `--replace` whose component none of the experiment's systems has
/// (a misspelt `plnt.seed=3` would otherwise change nothing without a word).
pub fn check_components(
    replace: &[ssp::Replacement],
    overrides: &[String],
    builders: &[&SystemBuilder],
) -> Result<()> {
    for o in overrides {
        let comp = o.split_once('.').map(|(c, _)| c.trim()).unwrap_or("");
        if !builders
            .iter()
            .any(|b| b.component_names().iter().any(|n| n == comp))
        {
            let mut all: Vec<String> = builders.iter().flat_map(|b| b.component_names()).collect();
            all.sort();
            all.dedup();
            return Err(Error::system(format!(
                "--set {o}: no setup of this experiment has a component {comp} (components: {})",
                all.join(", ")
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

/// Applies `component.variable=value` overrides to a builder.
pub fn apply(b: &mut SystemBuilder, settings: &[(String, Value)]) {
    for (name, v) in settings {
        let (c, var) = name.split_once('.').expect("component.variable");
        b.set(c, var, v.clone());
    }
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

/// `master experiment ...`: the paper's experiments.
#[derive(clap::Subcommand, Debug, Clone)]
pub enum ExperimentCommand {
    /// The wheeled robot: goals visited with and without the framework (Fig. 2, Fig. 3).
    Wheeled(WheeledArgs),
    /// The hand: objects placed with and without the framework, and transparency (Fig. 1).
    Hand(HandArgs),
    /// Merge the outputs of `--trial-range` runs into the files of one run of all their trials.
    Merge(MergeArgs),
}

/// `master experiment merge DIR... --out DIR`.
#[derive(clap::Args, Debug, Clone)]
pub struct MergeArgs {
    /// Output folders of `master experiment ... --trial-range A..B` runs (or of earlier merges).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// Where the merged summary, table, figures and trial files go.
    #[arg(long)]
    pub out: PathBuf,
}

/// Options shared by both experiments.
#[derive(clap::Args, Debug, Clone)]
pub struct CommonArgs {
    /// Trials per setup.
    #[arg(long, conflicts_with = "trial_range")]
    pub trials: Option<usize>,
    /// Run only trials A to B-1 (seeds as in the whole run) and write their records for
    /// `master experiment merge`.
    #[arg(long, value_name = "A..B")]
    pub trial_range: Option<String>,
    /// Print the work as JSON (output folder, trials, sweep points) and run nothing: for runners
    /// that split it into trial jobs.
    #[arg(long)]
    pub plan: bool,
    /// Seed of trial 0 (trial k uses seed + k for the plant's noise and the Q-learner).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    /// Output folder (default: results/<experiment>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Folder with the packaged systems (default: target/ssp next to this program).
    #[arg(long)]
    pub systems: Option<PathBuf>,
    /// component.variable=VALUE for every setup that has that component (e.g.
    /// `plant.obstacle_size=1.5`, `ctrl1.eps=0.2`); repeatable. Applied before the protocol's own
    /// settings (seeds, schedule times), which win.
    #[arg(long = "set", value_name = "COMP.VAR=VALUE")]
    pub set: Vec<String>,
    /// COMPONENT=OTHER.fmu: run every setup that has that component with its FMU replaced
    /// (as `simulate --replace`); repeatable.
    #[arg(long, value_name = "COMP=FILE.fmu")]
    pub replace: Vec<ssp::Replacement>,
}

/// `master experiment wheeled`.
#[derive(clap::Args, Debug, Clone)]
pub struct WheeledArgs {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Setups, comma-separated, or `all`: framework, direct, primitives, qlearning_primitives, qlearning_motor.
    #[arg(long, default_value = "framework,direct,primitives")]
    pub setups: String,
    /// Adaptation phase (s): homeokinesis only, framework passive.
    #[arg(long, default_value_t = 60.0)]
    pub adapt: f64,
    /// Learning phase (s): Q-learning, goals switch every `goal_timeout`.
    #[arg(long, default_value_t = 300.0)]
    pub learn: f64,
    /// Each task (s).
    #[arg(long, default_value_t = 600.0)]
    pub task: f64,
}

/// `master experiment hand`.
#[derive(clap::Args, Debug, Clone)]
pub struct HandArgs {
    #[command(flatten)]
    pub common: CommonArgs,
    /// Objects dropped per trial.
    #[arg(long, default_value_t = 10)]
    pub objects: usize,
    /// Settling time before the first drop (s).
    #[arg(long, default_value_t = 300.0)]
    pub settle: f64,
    /// Transparency window before and after switching the framework on (s).
    #[arg(long, default_value_t = 180.0)]
    pub window: f64,
}

impl CommonArgs {
    /// The first trial and the count: `--trial-range A..B`, else `0` and `--trials` or `default`.
    pub fn range(&self, default: usize) -> Result<(usize, usize)> {
        match &self.trial_range {
            Some(r) => parts::parse_range(r).map(|(a, b)| (a, b - a)),
            None => Ok((0, self.trials.unwrap_or(default))),
        }
    }
}

/// Prints the `--plan` JSON of one experiment (one point, no settings of its own).
fn print_plan(experiment: &str, out: &Path, first: usize, trials: usize) {
    let plan = serde_json::json!({"kind": "experiment", "experiment": experiment,
        "out": out, "first_trial": first, "trials": trials,
        "points": [{"index": null, "dir": out, "set": []}]});
    println!("{plan}");
}

/// The wheeled options of the command-line arguments.
pub fn wheeled_options(a: &WheeledArgs) -> Result<wheeled::WheeledOptions> {
    let d = wheeled::WheeledOptions::default();
    let (first_trial, trials) = a.common.range(d.trials)?;
    Ok(wheeled::WheeledOptions {
        trials,
        first_trial,
        seed: a.common.seed,
        jobs: a.common.jobs,
        out: a.common.out.clone().unwrap_or(d.out),
        systems: a.common.systems.clone().unwrap_or(d.systems),
        setups: wheeled::parse_setups(&a.setups)?,
        overrides: a.common.set.clone(),
        replace: a.common.replace.clone(),
        adapt: a.adapt,
        learn: a.learn,
        task: a.task,
        ..d
    })
}

/// The hand options of the command-line arguments.
pub fn hand_options(a: &HandArgs) -> Result<hand::HandOptions> {
    let d = hand::HandOptions::default();
    let (first_trial, trials) = a.common.range(d.trials)?;
    Ok(hand::HandOptions {
        trials,
        first_trial,
        seed: a.common.seed,
        jobs: a.common.jobs,
        out: a.common.out.clone().unwrap_or(d.out),
        systems: a.common.systems.clone().unwrap_or(d.systems),
        objects: a.objects,
        settle: a.settle,
        window: a.window,
        overrides: a.common.set.clone(),
        replace: a.common.replace.clone(),
        ..d
    })
}

/// Prints where the results are and the table, if this run wrote one (a run that failed before
/// its first trial leaves an older `summary.md` of the folder unprinted).
fn report_results(out: &Path, started: std::time::SystemTime) {
    let md = out.join("summary.md");
    let fresh = std::fs::metadata(&md)
        .and_then(|m| m.modified())
        .is_ok_and(|t| t >= started);
    if !fresh {
        return;
    }
    eprintln!("results in {}", out.display());
    if let Ok(text) = std::fs::read_to_string(&md) {
        println!("{text}");
    }
}

/// Runs `master experiment ...`; prints where the results are.
pub fn command(cmd: &ExperimentCommand) -> Result<()> {
    match cmd {
        ExperimentCommand::Merge(m) => {
            let id = parts::read_part(m.parts.first().expect("clap requires a part"))?;
            let r = match id.identity["experiment"].as_str() {
                Some("wheeled") => wheeled::merge(&m.parts, &m.out),
                Some("hand") => hand::merge(&m.parts, &m.out),
                _ => Err(Error::system(format!(
                    "{}: not a part of a known experiment",
                    m.parts[0].join(parts::PART_FILE).display()
                ))),
            };
            r?;
            eprintln!("merged {} parts into {}", m.parts.len(), m.out.display());
            if let Ok(md) = std::fs::read_to_string(m.out.join("summary.md")) {
                println!("{md}");
            }
            Ok(())
        }
        ExperimentCommand::Wheeled(a) => {
            let o = wheeled_options(a)?;
            if a.common.plan {
                print_plan("wheeled", &o.out, o.first_trial, o.trials);
                return Ok(());
            }
            let started = std::time::SystemTime::now();
            let r = wheeled::run(&o);
            report_results(&o.out, started);
            r.map(|_| ())
        }
        ExperimentCommand::Hand(a) => {
            let o = hand_options(a)?;
            if a.common.plan {
                print_plan("hand", &o.out, o.first_trial, o.trials);
                return Ok(());
            }
            let started = std::time::SystemTime::now();
            let r = hand::run(&o);
            report_results(&o.out, started);
            r
        }
    }
}
