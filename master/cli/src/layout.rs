//! Where an experiment's files lie in its output folder. The experiments write them, merges
//! and the result pages read them, all by these names.

use std::path::{Path, PathBuf};

/// The wheeled experiment's three tasks, in the order they are run from the saved state; each
/// names a trace ([`wheeled_trace`]).
pub const TASKS: [&str; 3] = ["normal", "obstacle", "defective"];

/// The experiment's numbers over its trials.
pub const SUMMARY_JSON: &str = "summary.json";
/// How the folder was produced (threads, parts, wall time); not part of the result.
pub const RUN_JSON: &str = "run.json";
/// The wheeled experiment's goals per trial, setup and task.
pub const GOALS_CSV: &str = "goals.csv";
/// The hand experiment's objects placed per trial and setup.
pub const PLACEMENTS_CSV: &str = "placements.csv";
/// A sweep's statistics per point, setup and task.
pub const SWEEP_CSV: &str = "sweep.csv";

/// The folder of the trials' records and traces.
pub fn trials_dir(out: &Path) -> PathBuf {
    out.join("trials")
}

/// `<setup>_trial<NN>`: a wheeled trial's name.
pub fn wheeled_trial(setup: &str, trial: usize) -> String {
    format!("{setup}_trial{trial:02}")
}

/// A wheeled trial's record, `trials/<setup>_trial<NN>.json`.
pub fn wheeled_record(out: &Path, setup: &str, trial: usize) -> PathBuf {
    trials_dir(out).join(format!("{}.json", wheeled_trial(setup, trial)))
}

/// A wheeled trial's trace of one task, `trials/<setup>_trial<NN>_<task>.csv`.
pub fn wheeled_trace(out: &Path, setup: &str, trial: usize, task: &str) -> PathBuf {
    trials_dir(out).join(format!("{}_{task}.csv", wheeled_trial(setup, trial)))
}

/// `placement_<setup>_trial<NN>`: a hand trial's name.
pub fn placement(setup: &str, trial: usize) -> String {
    format!("placement_{setup}_trial{trial:02}")
}

/// A hand trial's record, `trials/placement_<setup>_trial<NN>.json`.
pub fn placement_record(out: &Path, setup: &str, trial: usize) -> PathBuf {
    trials_dir(out).join(format!("{}.json", placement(setup, trial)))
}

/// A hand trial's trace, `trials/placement_<setup>_trial<NN>.csv`.
pub fn placement_trace(out: &Path, setup: &str, trial: usize) -> PathBuf {
    trials_dir(out).join(format!("{}.csv", placement(setup, trial)))
}

/// A hand trial's segment poses beside its trace, `trials/placement_<setup>_trial<NN>_poses.csv`.
pub fn placement_poses(out: &Path, setup: &str, trial: usize) -> PathBuf {
    trials_dir(out).join(format!("{}_poses.csv", placement(setup, trial)))
}

/// A transparency run's record, `trials/transparency_trial<NN>.json`.
pub fn transparency_record(out: &Path, trial: usize) -> PathBuf {
    trials_dir(out).join(format!("transparency_trial{trial:02}.json"))
}

/// A transparency run's series, `transparency_trial<NN>.csv` (beside the summary).
pub fn transparency_csv(out: &Path, trial: usize) -> PathBuf {
    out.join(format!("transparency_trial{trial:02}.csv"))
}

/// The file name of a path inside the output folder (for lists of files to merge).
pub fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}
