//! The trial records `trials/<setup>_trial<NN>.json`: written after each trial, read back by
//! `master experiment merge`.

use super::arena::Arena;
use super::options::WheeledOptions;
use super::protocol::{TaskResult, TrialResult, TASKS};
use crate::experiment::parts;
use crate::layout;
use master::{Error, Result};
use std::path::Path;

/// A trial record, `trials/<setup>_trial<NN>.json`: the trial's numbers (its traces are in the
/// task CSVs).
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TrialRecord {
    setup: String,
    trial: usize,
    seed: u64,
    wheels: usize,
    defect_wheel: i32,
    arena: Arena,
    tasks: Vec<TaskRecord>,
}

/// One task of a [`TrialRecord`].
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TaskRecord {
    task: String,
    goals: f64,
    start: [f64; 4],
    mean_speed: f64,
}

/// Writes the trial's record.
pub(super) fn write_record(o: &WheeledOptions, t: &TrialResult) -> Result<()> {
    let record = TrialRecord {
        setup: t.setup.clone(),
        trial: t.trial,
        seed: t.seed,
        wheels: t.wheels,
        defect_wheel: t.defect_wheel,
        arena: t.arena.clone(),
        tasks: TASKS
            .iter()
            .zip(&t.tasks)
            .map(|(name, r)| TaskRecord {
                task: name.to_string(),
                goals: r.goals,
                start: r.start,
                mean_speed: r.mean_speed,
            })
            .collect(),
    };
    parts::write_json(
        &layout::wheeled_record(&o.common.out, &t.setup, t.trial),
        &record,
    )
}

/// Reads a trial's record and its task traces back.
pub(super) fn read_trial(dir: &Path, setup: &str, trial: usize) -> Result<TrialResult> {
    let path = layout::wheeled_record(dir, setup, trial);
    let r: TrialRecord = parts::read_json(&path)?;
    let bad = |what: &str| Error::system(format!("{}: {what}", path.display()));
    if r.setup != setup || r.trial != trial {
        return Err(bad("the record is of another setup or trial"));
    }
    if r.tasks.len() != TASKS.len() {
        return Err(bad(&format!(
            "{} tasks, not {}",
            r.tasks.len(),
            TASKS.len()
        )));
    }
    let mut tasks = Vec::new();
    for (k, (task, t)) in TASKS.iter().zip(&r.tasks).enumerate() {
        if t.task != *task {
            return Err(bad(&format!("task {k} is not \"{task}\"")));
        }
        let csv = layout::wheeled_trace(dir, setup, trial, task);
        tasks.push(TaskResult {
            goals: t.goals,
            start: t.start,
            mean_speed: t.mean_speed,
            trace: parts::read_columns(&csv, ["x", "y"])?,
        });
    }
    Ok(TrialResult {
        setup: r.setup,
        trial,
        seed: r.seed,
        wheels: r.wheels,
        defect_wheel: r.defect_wheel,
        arena: r.arena,
        tasks,
    })
}
