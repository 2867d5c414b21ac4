//! The one skeleton every experiment runs on: load each setup's packaged system once, check
//! the user's `--set` and `--replace` against them, then per trial clone the setup's system,
//! apply `--set`, then the protocol's own settings (which win), build it, run the protocol and
//! collect its result; finally write the summary of what finished, the part file and
//! `run.json`. Trials run in parallel (rayon), one system per thread.

use super::{check_settings, load_system, parts, CommonOptions, Outcome, Report};
use master::{Error, Result, System, SystemBuilder};
use rayon::prelude::*;
use serde_json::json;

/// What an experiment tells the skeleton: its setups, its trials and its protocol.
pub trait Protocol: Sync {
    /// One unit of work (a setup's trial, a transparency run, ...).
    type Job: Sync;
    /// What one job produced.
    type Trial: Send;

    /// The experiment's name (`wheeled`, `hand`), shown on the progress bar.
    fn name(&self) -> &'static str;
    /// The options every experiment has.
    fn common(&self) -> &CommonOptions;
    /// The packaged system of every setup (`<systems>/<name>.ssp`), in the order
    /// [`Protocol::system_of`] indexes them.
    fn systems(&self) -> Vec<&str>;
    /// The variables the protocol reads from the value buffers after each step.
    fn recorded(&self) -> &[&str];
    /// Every job of this run, in the order their results are collected.
    fn jobs(&self) -> Vec<Self::Job>;
    /// The index into [`Protocol::systems`] of the system `job` runs.
    fn system_of(&self, job: &Self::Job) -> usize;
    /// How an error of `job` is introduced (`setup direct, trial 3`).
    fn label(&self, job: &Self::Job) -> String;
    /// The protocol's own settings of `job` (seeds, schedule times, start and stop time).
    fn configure(&self, job: &Self::Job, b: &mut SystemBuilder);
    /// Runs the protocol on the built system and writes the job's trial files.
    fn run(&self, job: &Self::Job, sys: System) -> Result<Self::Trial>;
    /// Everything that decides the numbers: parts merge only when it is equal.
    fn identity(&self) -> serde_json::Value;
    /// Writes the summary, tables and figures of `done` and returns the report.
    fn summarize(&self, done: &[Self::Trial]) -> Result<Report>;
}

/// Runs every job of `p` and writes its results into `p.common().out`. Jobs that finished
/// before an error or an interrupt are summarized; the first error comes back in the outcome.
/// An error before the first trial (a missing system, a bad `--set`) is returned as such.
pub fn run<P: Protocol>(p: &P) -> Result<Outcome<P::Trial>> {
    let o = p.common();
    let started = std::time::Instant::now();
    super::out_dir(&crate::layout::trials_dir(&o.out))?;
    let mut builders = Vec::new();
    for s in p.systems() {
        builders.push(load_system(&o.systems, s, p.recorded(), &o.replace)?);
    }
    check_settings(&o.replace, &o.overrides, &builders)?;
    // A part is only what finished: part.json is written after the last trial.
    parts::remove_part(&o.out)?;
    let jobs = p.jobs();
    let pb = super::progress(jobs.len() as u64, p.name());
    let outcomes: Vec<Result<P::Trial>> = super::pool(o.jobs)?.install(|| {
        jobs.par_iter()
            .map(|job| {
                let r = build(&builders[p.system_of(job)], &o.overrides, |b| {
                    p.configure(job, b)
                })
                .and_then(|sys| p.run(job, sys))
                .map_err(|e| Error::system(format!("{}: {e}", p.label(job))));
                pb.inc(1);
                r
            })
            .collect()
    });
    pb.finish_and_clear();
    let mut done = Vec::new();
    let mut error = None;
    for r in outcomes {
        match r {
            Ok(t) => done.push(t),
            Err(e) => {
                error.get_or_insert(e);
            }
        }
    }
    let report = p.summarize(&done)?;
    // The pages come from the folder's files only, as after a merge.
    crate::pages::experiment_pages(&report.out)?;
    if error.is_none() {
        parts::write_part(&o.out, &p.identity(), o.first_trial, o.trials)?;
    }
    parts::write_run(
        &o.out,
        json!({"wall_time_s": started.elapsed().as_secs_f64(), "jobs": o.jobs,
               "trial_range": [o.first_trial, o.first_trial + o.trials]}),
    )?;
    Ok(Outcome {
        trials: done,
        report,
        error,
    })
}

/// One trial's system: `base` (a setup's loaded system) with the user's `--set` texts, then
/// the protocol's own settings.
pub fn build(
    base: &SystemBuilder,
    user: &[String],
    protocol: impl FnOnce(&mut SystemBuilder),
) -> Result<System> {
    let mut b = base.clone();
    super::apply_user(&mut b, user)?;
    protocol(&mut b);
    b.build()
}

/// One macro step, unless SIGINT or SIGTERM asked the run to stop (through the system's stop
/// token, [`crate::signals::token`], which [`load_system`] gives every setup): the trial then
/// ends with [`Error::Interrupted`] and the experiment writes what the finished trials produced.
pub fn step(sys: &mut System) -> Result<()> {
    if sys.stop_requested() {
        return Err(Error::Interrupted { time: sys.time() });
    }
    sys.step()
}

/// `n` macro steps (see [`step`]).
pub fn steps(sys: &mut System, n: u64) -> Result<()> {
    for _ in 0..n {
        step(sys)?;
    }
    Ok(())
}

/// The seed of trial `trial`: `seed + trial`, wrapped into the FMUs' Integer range.
pub fn seed_of(seed: u64, trial: usize) -> i32 {
    ((seed + trial as u64) % i32::MAX as u64) as i32
}
