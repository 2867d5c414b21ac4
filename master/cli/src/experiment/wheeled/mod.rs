//! The wheeled-robot experiment (paper section 5, Fig. 2 and Fig. 3).
//!
//! Per trial: adaptation (framework passive) and learning with goals switching every
//! `goal_timeout` s, a snapshot of every instance at the end of learning, then the normal,
//! obstacle and defective tasks, each restored from that snapshot and run for `task` seconds
//! with goals switching only when reached. Goals counted are `goals_reached` increments.
//!
//! Files: `options` (the options and their defaults), `setups` (what each setup runs),
//! `arena` (the arena a trial ran in), `protocol` (one trial: adaptation, learning, snapshot,
//! tasks), `records` (the per-trial JSON files), `summary` (summary, table and figures); this
//! file ties them into the trial skeleton (`run`) and `master experiment merge` (`merge`).

mod arena;
mod options;
mod protocol;
mod records;
mod setups;
mod summary;

pub use arena::Arena;
pub use options::{default_setups, identity, WheeledOptions, ADAPT_S, LEARN_S, TASK_S, TRIALS};
pub use protocol::{TaskResult, TrialResult, TASKS};
pub use setups::{parse_setups, system_of, SETUPS};
pub use summary::PAPER;

use super::trial::{self, Protocol};
use super::{parts, CommonOptions, Outcome, Report};
use crate::layout;
use master::{Result, System, SystemBuilder, Value};
use options::from_identity;
use protocol::{run_trial, RECORD};
use records::{read_trial, write_record};
use setups::{setup, Setup};
use std::path::{Path, PathBuf};
use std::time::Instant;
use summary::write_summary;

/// The wheeled experiment as the trial skeleton runs it.
struct Wheeled<'a> {
    o: &'a WheeledOptions,
    setups: Vec<Setup>,
}

impl Protocol for Wheeled<'_> {
    /// (setup index, trial)
    type Job = (usize, usize);
    type Trial = TrialResult;

    fn name(&self) -> &'static str {
        "wheeled"
    }
    fn common(&self) -> &CommonOptions {
        &self.o.common
    }
    fn systems(&self) -> Vec<&str> {
        self.setups.iter().map(|s| s.system).collect()
    }
    fn recorded(&self) -> &[&str] {
        &RECORD
    }
    fn jobs(&self) -> Vec<(usize, usize)> {
        let c = &self.o.common;
        (c.first_trial..c.first_trial + c.trials)
            .flat_map(|t| (0..self.setups.len()).map(move |s| (s, t)))
            .collect()
    }
    fn system_of(&self, job: &(usize, usize)) -> usize {
        job.0
    }
    fn label(&self, &(s, t): &(usize, usize)) -> String {
        format!("setup {}, trial {t}", self.setups[s].name)
    }
    fn configure(&self, &(s, trial): &(usize, usize), b: &mut SystemBuilder) {
        let (o, setup) = (self.o, &self.setups[s]);
        for (c, var, v) in &setup.settings {
            b.set(c, var, v.clone());
        }
        let seed = Value::Integer(trial::seed_of(o.common.seed, trial).into());
        b.set("plant", "seed", seed.clone());
        b.set("plant", "goal_timeout", Value::Real(o.learn_goal_timeout));
        if setup.framework {
            b.set("post", "seed", seed);
            b.set("post", "t_passive_end", Value::Real(o.adapt));
            b.set(
                "post",
                "t_decay_start",
                Value::Real(o.adapt + o.learn / 2.0),
            );
            b.set("post", "t_learn_end", Value::Real(o.adapt + o.learn));
        }
        b.start_time(0.0);
        b.stop_time(o.adapt + o.learn + o.task);
    }
    fn run(&self, &(s, trial): &(usize, usize), sys: System) -> Result<TrialResult> {
        let t = run_trial(sys, &self.setups[s], trial, self.o)?;
        write_record(self.o, &t)?;
        Ok(t)
    }
    fn identity(&self) -> serde_json::Value {
        identity(self.o)
    }
    fn summarize(&self, done: &[TrialResult]) -> Result<Report> {
        write_summary(self.o, &self.setups, done)
    }
}

/// `master experiment merge` for wheeled parts: checks them, copies their trial files into
/// `out` and writes the summary, table and figures of all their trials.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Report> {
    let started = Instant::now();
    let (id, first, n, ps) = parts::check_parts(dirs, out)?;
    let mut o = from_identity(&id)?;
    o.common.first_trial = first;
    o.common.trials = n;
    o.common.out = out.to_path_buf();
    let setups: Vec<Setup> = o.setups.iter().map(|s| setup(s)).collect::<Result<_>>()?;
    // Read everything before writing anything: a bad part leaves no half-merged folder.
    let mut done = Vec::new();
    let mut files = Vec::new();
    for t in first..first + n {
        let dir = &parts::part_of(&ps, t).dir;
        for s in &setups {
            done.push(read_trial(dir, &s.name, t)?);
            files.push(layout::wheeled_record(dir, &s.name, t));
            files.extend(
                TASKS
                    .iter()
                    .map(|task| layout::wheeled_trace(dir, &s.name, t, task)),
            );
        }
    }
    parts::finish_merge(&ps, &id, &o.common, &files, started, || {
        write_summary(&o, &setups, &done)
    })
}

/// Runs the experiment and writes everything into `o.common.out`. Trials that finished before
/// an error or an interrupt are summarized; the error is in the outcome.
pub fn run(o: &WheeledOptions) -> Result<Outcome<TrialResult>> {
    let setups: Vec<Setup> = o.setups.iter().map(|s| setup(s)).collect::<Result<_>>()?;
    trial::run(&Wheeled { o, setups })
}
