//! The hand experiment (paper section 4, Fig. 1): objects placed on the palm with and without
//! the framework, and the transparency check of the controller's model.
//!
//! Placement trial: the controller settles for `settle` s (no drops), then `objects` balls are
//! dropped one after the other (the plant drops a ball whenever the hand is empty); the trial
//! ends `place_window` s after the last drop. Transparency: no drops; the framework is passive
//! for `window` s after settling and active (schedule mode, hand empty ⇒ p 0.4, q −0.4) for the
//! next `window` s; the controller's model entry `A[k,k]` is recorded throughout.
//!
//! Files: `options` (the options and their defaults), `protocol` (a placement trial and a
//! transparency run), `trace` (a placement trial's trace and pose CSVs), `records` (the
//! per-trial JSON files), `summary` (summary, table and figure); this file ties them into the
//! trial skeleton (`run`) and `master experiment merge` (`merge`).

mod options;
mod protocol;
mod records;
mod summary;
mod trace;

pub use options::{identity, HandOptions, OBJECTS, SETTLE_S, SETUPS, TRIALS, WINDOW_S};
pub use records::{PlacementResult, TransparencyResult};
pub use summary::PAPER;

use super::trial::{self, Protocol};
use super::{parts, CommonOptions, Outcome, Report};
use crate::layout;
use master::{Error, Result, System, SystemBuilder, Value};
use options::{from_identity, model_entry, transparency_trials};
use protocol::{placement, seed_of, transparency, RECORD};
use records::TransparencyRecord;
use std::path::{Path, PathBuf};
use std::time::Instant;
use summary::write_summary;

/// A job of the hand experiment: a placement trial of a setup (index into [`SETUPS`]), or a
/// transparency run (on the framework's system).
pub enum Job {
    /// (setup index, trial)
    Place(usize, usize),
    /// trial
    Transparency(usize),
}

/// What a job produced.
pub enum HandTrial {
    /// Objects dropped and placed.
    Place(PlacementResult),
    /// The model entry around the switch.
    Transparency(TransparencyResult),
}

/// The hand experiment as the trial skeleton runs it.
struct Hand<'a> {
    o: &'a HandOptions,
}

impl Protocol for Hand<'_> {
    type Job = Job;
    type Trial = HandTrial;

    fn name(&self) -> &'static str {
        "hand"
    }
    fn common(&self) -> &CommonOptions {
        &self.o.common
    }
    fn systems(&self) -> Vec<&str> {
        vec!["hand_framework", "hand_direct"]
    }
    fn recorded(&self) -> &[&str] {
        &RECORD
    }
    fn jobs(&self) -> Vec<Job> {
        let c = &self.o.common;
        let mut jobs: Vec<Job> = (c.first_trial..c.first_trial + c.trials)
            .flat_map(|t| (0..SETUPS.len()).map(move |s| Job::Place(s, t)))
            .collect();
        jobs.extend(transparency_trials(self.o).map(Job::Transparency));
        jobs
    }
    fn system_of(&self, job: &Job) -> usize {
        match job {
            Job::Place(s, _) => *s,
            Job::Transparency(_) => 0,
        }
    }
    fn label(&self, job: &Job) -> String {
        match job {
            Job::Place(s, t) => format!("setup {}, trial {t}", SETUPS[*s]),
            Job::Transparency(t) => format!("transparency, trial {t}"),
        }
    }
    fn configure(&self, job: &Job, b: &mut SystemBuilder) {
        let o = self.o;
        match job {
            Job::Place(_, t) => {
                b.set("plant", "seed", seed_of(o, *t));
                b.set("plant", "drop_start", Value::Real(o.settle));
                b.set(
                    "plant",
                    "objects_per_trial",
                    Value::Integer(o.objects as i128),
                );
                b.set("plant", "drops_enabled", Value::Boolean(true));
            }
            Job::Transparency(t) => {
                b.set("plant", "seed", seed_of(o, *t));
                b.set("plant", "drops_enabled", Value::Boolean(false));
                b.set("post", "active_from", Value::Real(o.settle + o.window));
            }
        }
        b.start_time(0.0);
    }
    fn run(&self, job: &Job, sys: System) -> Result<HandTrial> {
        match job {
            Job::Place(s, t) => placement(sys, SETUPS[*s], *t, self.o).map(HandTrial::Place),
            Job::Transparency(t) => transparency(sys, *t, self.o).map(HandTrial::Transparency),
        }
    }
    fn identity(&self) -> serde_json::Value {
        identity(self.o)
    }
    fn summarize(&self, done: &[HandTrial]) -> Result<Report> {
        let mut places = Vec::new();
        let mut trans = Vec::new();
        for d in done {
            match d {
                HandTrial::Place(p) => places.push(p.clone()),
                HandTrial::Transparency(t) => trans.push(t.clone()),
            }
        }
        write_summary(self.o, &places, &trans)
    }
}

/// `master experiment merge` for hand parts: checks them and writes the files of one run of
/// all their trials into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Report> {
    let started = Instant::now();
    let (id, first, n, ps) = parts::check_parts(dirs, out)?;
    let mut o = from_identity(&id)?;
    o.common.first_trial = first;
    o.common.trials = n;
    o.common.out = out.to_path_buf();
    let mut places = Vec::new();
    let mut files = Vec::new();
    for t in first..first + n {
        let dir = &parts::part_of(&ps, t).dir;
        for setup in SETUPS {
            let path = layout::placement_record(dir, setup, t);
            let p: PlacementResult = parts::read_json(&path)?;
            if p.setup != setup || p.trial != t {
                return Err(Error::system(format!(
                    "{}: the record is of another setup or trial",
                    path.display()
                )));
            }
            places.push(p);
            files.push(path);
            files.push(layout::placement_trace(dir, setup, t));
            files.push(layout::placement_poses(dir, setup, t));
        }
    }
    let mut trans = Vec::new();
    for t in transparency_trials(&o) {
        let dir = &parts::part_of(&ps, t).dir;
        let path = layout::transparency_record(dir, t);
        let r: TransparencyRecord = parts::read_json(&path)?;
        if r.trial != t {
            return Err(Error::system(format!(
                "{}: the record is of another trial",
                path.display()
            )));
        }
        trans.push(TransparencyResult {
            trial: t,
            before: r.before,
            after: r.after,
            series: parts::read_columns(
                &layout::transparency_csv(dir, t),
                ["time", &model_entry(&o)],
            )?,
        });
        files.push(path);
    }
    parts::finish_merge(&ps, &id, &o.common, &files, started, || {
        write_summary(&o, &places, &trans)
    })
}

/// Runs the hand experiment and writes `summary.json`, `summary.md`, `fig1.svg/.png`,
/// `placements.csv` and `transparency_trial<k>.csv` into `o.common.out`. Trials that finished
/// before an error or an interrupt are summarized; the error is in the outcome.
pub fn run(o: &HandOptions) -> Result<Outcome<HandTrial>> {
    trial::run(&Hand { o })
}
