//! The hand experiment (paper section 4, Fig. 1): objects placed on the palm with and without
//! the framework, and the transparency check of the controller's model.
//!
//! Placement trial: the controller settles for `settle` s (no drops), then `objects` balls are
//! dropped one after the other (the plant drops a ball whenever the hand is empty); the trial
//! ends `place_window` s after the last drop. Transparency: no drops; the framework is passive
//! for `window` s after settling and active (schedule mode, hand empty ⇒ p 0.4, q −0.4) for the
//! next `window` s; the controller's model entry `A[k,k]` is recorded throughout.

use super::report::{self, Bar, Stat};
use super::trial::{self, Protocol};
use super::{parts, CommonOptions, Outcome, Report};
use crate::table::{write_table, Cell};
use master::{CsvWriter, Error, Recorder, Result, System, SystemBuilder, Value};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The paper's means (Fig. 1): objects placed of 10.
pub const PAPER: [(&str, f64); 2] = [("framework", 9.8), ("direct", 5.5)];

/// The two setups, in the order of the packaged systems `hand_<setup>`.
pub const SETUPS: [&str; 2] = ["framework", "direct"];

/// Placement trials per setup unless `--trials` says otherwise.
pub const TRIALS: usize = 10;
/// Objects dropped per trial unless `--objects` says otherwise.
pub const OBJECTS: usize = 10;
/// Settling time before the first drop (s) unless `--settle` says otherwise.
pub const SETTLE_S: f64 = 300.0;
/// Transparency window (s) unless `--window` says otherwise.
pub const WINDOW_S: f64 = 180.0;

/// Options of `master experiment hand`.
#[derive(Clone, Debug)]
pub struct HandOptions {
    /// Placement trials `first_trial..first_trial + trials` (`--trial-range`) and the rest.
    pub common: CommonOptions,
    /// Objects dropped per trial.
    pub objects: usize,
    /// Settling time before the first drop (s).
    pub settle: f64,
    /// Transparency: length of the window before and after switching the framework on (s).
    pub window: f64,
    /// Transparency: measured in trials `0..transparency_trials` (those of them that run).
    pub transparency_trials: usize,
    /// Transparency: the 1-based channel k of `A[k,k]` (6 = the index finger's distal joint).
    pub channel: usize,
}

impl Default for HandOptions {
    fn default() -> Self {
        HandOptions {
            common: CommonOptions::defaults("hand", TRIALS),
            objects: OBJECTS,
            settle: SETTLE_S,
            window: WINDOW_S,
            transparency_trials: 3,
            channel: 6,
        }
    }
}

/// The plant's variables recorded in every step, read back by name.
const DROPPED: &str = "plant.objects_dropped";
const PLACED: &str = "plant.objects_placed";
const PRESENT: &str = "plant.object_present";
const RECORD: [&str; 3] = [DROPPED, PLACED, PRESENT];

/// One placement trial (also its record `placement_<setup>_trial<NN>.json`).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementResult {
    pub setup: String,
    pub trial: usize,
    pub dropped: f64,
    pub placed: f64,
    /// The hand's geometry as the plant gave it (its calculated parameters, `joint_range`,
    /// `ball_radius`, by name with the index: `segment_length[1]`): what the replay draws.
    pub geometry: std::collections::BTreeMap<String, f64>,
}

/// The plant's variables of the hand's geometry (arrays as many as the plant has), carried
/// into the placement record for the replay.
const GEOMETRY: [&str; 13] = [
    "palm_size_x",
    "palm_size_y",
    "palm_size_z",
    "digit_base_x",
    "digit_base_y",
    "digit_base_z",
    "digit_axis_x",
    "digit_axis_y",
    "digit_axis_z",
    "segment_length",
    "segment_radius",
    "joint_range",
    "ball_radius",
];

/// The geometry of [`GEOMETRY`] from the plant of `sys`.
fn geometry(sys: &mut System) -> Result<std::collections::BTreeMap<String, f64>> {
    let mut out = std::collections::BTreeMap::new();
    for g in GEOMETRY {
        let scalar = format!("plant.{g}");
        let names: Vec<String> = if sys.var(&scalar).is_ok() {
            vec![scalar]
        } else {
            (1..)
                .map(|i| format!("plant.{g}[{i}]"))
                .take_while(|n| sys.var(n).is_ok())
                .collect()
        };
        for n in names {
            let v = sys.real(&n)?;
            out.insert(n["plant.".len()..].to_string(), v);
        }
    }
    Ok(out)
}

/// The model entry before and after the framework is switched on.
#[derive(Clone, Debug)]
pub struct TransparencyResult {
    pub trial: usize,
    pub before: (f64, f64),
    pub after: (f64, f64),
    pub series: Vec<(f64, f64)>,
}

/// The record `transparency_trial<NN>.json`: the model entry's (mean, std) before and after
/// (its series is in the trial's CSV).
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct TransparencyRecord {
    trial: usize,
    before: (f64, f64),
    after: (f64, f64),
}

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
                    Value::Integer(o.objects as i32),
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

fn seed_of(o: &HandOptions, trial: usize) -> Value {
    Value::Integer(trial::seed_of(o.common.seed, trial))
}

/// Settles, then drops the objects one after the other until the last one's place window is
/// over; the placement constants are the plant's own.
fn placement(
    mut sys: System,
    setup: &str,
    trial: usize,
    o: &HandOptions,
) -> Result<PlacementResult> {
    let dropped = sys.var(DROPPED)?;
    let placed = sys.var(PLACED)?;
    let h = sys.step_size();
    let window = sys.real("plant.place_window")?;
    let hold = sys.real("plant.hold_time")?;
    let delay = sys.real("plant.drop_delay")?;
    // Upper bound: every ball held for the whole hold time; normally it ends much earlier.
    let t_max = o.settle + o.objects as f64 * (delay + hold + window + 1.0) + 10.0;
    let geometry = geometry(&mut sys)?;
    let mut trace = Trace::start(&sys, &o.common.out, setup, trial)?;
    trace.row(&mut sys, true)?;
    let mut last_drop_time = f64::NAN;
    let mut n_dropped = 0.0;
    let mut k: u64 = 0;
    while sys.time() < t_max {
        trial::step(&mut sys)?;
        k += 1;
        trace.row(&mut sys, k.is_multiple_of(TRACE_EVERY))?;
        let d = sys.buffered(dropped).unwrap_or(0.0);
        if d > n_dropped {
            n_dropped = d;
            last_drop_time = sys.time();
        }
        if n_dropped as usize >= o.objects && sys.time() > last_drop_time + window + h {
            break;
        }
    }
    trace.row(&mut sys, true)?;
    trace.csv.finish()?;
    trace.poses.finish()?;
    let p = PlacementResult {
        setup: setup.to_string(),
        trial,
        dropped: n_dropped,
        placed: sys.buffered(placed).unwrap_or(0.0),
        geometry,
    };
    parts::write_json(
        &record_path(&o.common.out, &format!("placement_{setup}"), trial),
        &p,
    )?;
    Ok(p)
}

/// A placement trial's trace: one row every this many steps, and one at every step where the
/// ball entered or left the hand, was dropped or was placed (so the replay's events are at the
/// steps they happened in).
const TRACE_EVERY: u64 = 5;

/// The plant's pose outputs of the segments (`segment_x[1..15]`, ...), recorded at every
/// [`POSE_EVERY`]-th row of a placement trace into its pose CSV.
const POSE: [&str; 7] = [
    "segment_x",
    "segment_y",
    "segment_z",
    "segment_qw",
    "segment_qx",
    "segment_qy",
    "segment_qz",
];

/// Every how many rows of a placement trace the segments' poses are recorded (1: every row): at
/// every 2nd row (about 1 s) the two CSVs are within twice the trace's size without the poses
/// (at every row 2.7 times).
const POSE_EVERY: u64 = 2;

/// The pose CSV of a placement trial, beside its trace.
pub fn poses_csv_name(setup: &str, trial: usize) -> String {
    format!("placement_{setup}_trial{trial:02}_poses.csv")
}

/// The plant's variables of the ball whose changes are events (a row at each step they change),
/// as many of them as the plant has.
const EVENTS: [&str; 5] = [
    PRESENT,
    DROPPED,
    PLACED,
    "plant.objects_lost",
    "plant.object_in_play",
];

/// The trace CSV of a placement trial (`trials/placement_<setup>_trial<NN>.csv`): the plant's
/// joint angles, `object_present`, `objects_dropped`, `objects_placed`, `objects_lost`,
/// `object_in_play`, the ball's centre `object_x/y/z`, and where the setup has the framework,
/// the schedule's p and q (`post.p[1]`, `post.q[1]`: the schedule gives every channel the same,
/// docs/design.md §4.6); and beside it the segments' poses at every [`POSE_EVERY`]-th row
/// ([`poses_csv_name`]; to 1e-3, a thousandth of the palm's half width, below a pixel). What
/// the hand replay draws.
struct Trace {
    csv: CsvWriter,
    poses: CsvWriter,
    refs: Vec<master::VarRef>,
    /// Indices in `refs` of the variables of [`EVENTS`] the plant has.
    events: Vec<usize>,
    last: Vec<f64>,
    last_time: f64,
    row: Vec<f64>,
    /// Index in `refs` of the first pose column.
    pose_start: usize,
    /// Rows written so far.
    rows: u64,
}

impl Trace {
    fn start(sys: &System, out: &Path, setup: &str, trial: usize) -> Result<Trace> {
        let mut names: Vec<String> = (1..)
            .map(|i| format!("plant.angle[{i}]"))
            .take_while(|n| sys.var(n).is_ok())
            .collect();
        let mut events = Vec::new();
        for e in EVENTS {
            if sys.var(e).is_ok() {
                events.push(names.len());
                names.push(e.to_string());
            }
        }
        for c in ["plant.object_x", "plant.object_y", "plant.object_z"] {
            if sys.var(c).is_ok() {
                names.push(c.to_string());
            }
        }
        if sys.var("post.p[1]").is_ok() {
            names.extend(["post.p[1]".to_string(), "post.q[1]".to_string()]);
        }
        // The segments' poses last, as many as the plant has.
        let pose_start = names.len();
        for c in POSE {
            names.extend(
                (1..)
                    .map(|i| format!("plant.{c}[{i}]"))
                    .take_while(|n| sys.var(n).is_ok()),
            );
        }
        let refs = names
            .iter()
            .map(|n| sys.var(n))
            .collect::<Result<Vec<_>>>()?;
        let columns: Vec<String> = names
            .iter()
            .map(|n| match n.as_str() {
                "post.p[1]" => "p".to_string(),
                "post.q[1]" => "q".to_string(),
                n => n.split_once('.').map_or(n, |(_, v)| v).to_string(),
            })
            .collect();
        let path = out
            .join("trials")
            .join(format!("placement_{setup}_trial{trial:02}.csv"));
        let mut csv = CsvWriter::create(&path)?;
        csv.start(&columns[..pose_start])?;
        let mut poses = CsvWriter::create(&out.join("trials").join(poses_csv_name(setup, trial)))?;
        poses.start(&columns[pose_start..])?;
        Ok(Trace {
            csv,
            poses,
            row: Vec::with_capacity(refs.len()),
            refs,
            last: vec![f64::NAN; events.len()],
            events,
            pose_start,
            rows: 0,
            last_time: f64::NAN,
        })
    }

    /// Writes the row of now if `due` or if an event happened since the last row (never a
    /// time twice).
    fn row(&mut self, sys: &mut System, due: bool) -> Result<()> {
        if sys.time() == self.last_time {
            return Ok(());
        }
        self.row.clear();
        for &r in &self.refs {
            self.row.push(match sys.get(r)? {
                Value::Real(x) => x,
                Value::Integer(x) => x as f64,
                Value::Boolean(b) => b as i32 as f64,
                Value::String(_) => f64::NAN,
            });
        }
        let changed = self
            .events
            .iter()
            .zip(&self.last)
            .any(|(&j, &was)| self.row[j] != was);
        if due || changed {
            for (last, &j) in self.last.iter_mut().zip(&self.events) {
                *last = self.row[j];
            }
            self.last_time = sys.time();
            let (trace, poses) = self.row.split_at_mut(self.pose_start);
            self.csv.row(sys.time(), trace)?;
            if self.rows.is_multiple_of(POSE_EVERY) {
                for x in poses.iter_mut() {
                    *x = (*x * 1e3).round() / 1e3;
                }
                self.poses.row(sys.time(), poses)?;
            }
            self.rows += 1;
        }
        Ok(())
    }
}

fn record_path(out: &Path, what: &str, trial: usize) -> PathBuf {
    out.join("trials")
        .join(format!("{what}_trial{trial:02}.json"))
}

fn transparency_csv(out: &Path, trial: usize) -> PathBuf {
    out.join(format!("transparency_trial{trial:02}.csv"))
}

/// The controller's model entry through the settling time and the two windows around the
/// moment the framework is switched on.
fn transparency(mut sys: System, trial: usize, o: &HandOptions) -> Result<TransparencyResult> {
    let on = o.settle + o.window;
    let a = sys.var(&model_entry(o))?;
    let h = sys.step_size();
    let settle_steps = (o.settle / h).round() as u64;
    let window_steps = (o.window / h).round() as u64;
    trial::steps(&mut sys, settle_steps)?;
    let mut series = Vec::with_capacity(2 * window_steps as usize);
    for _ in 0..2 * window_steps {
        trial::step(&mut sys)?;
        let v = match sys.get(a)? {
            Value::Real(x) => x,
            _ => f64::NAN,
        };
        series.push((sys.time(), v));
    }
    let (before, after): (Vec<f64>, Vec<f64>) = {
        let b: Vec<f64> = series
            .iter()
            .filter(|p| p.0 <= on + 1e-9)
            .map(|p| p.1)
            .collect();
        let a: Vec<f64> = series
            .iter()
            .filter(|p| p.0 > on + 1e-9)
            .map(|p| p.1)
            .collect();
        (b, a)
    };
    let sb = Stat::of(&before);
    let sa = Stat::of(&after);
    let t = TransparencyResult {
        trial,
        before: (sb.mean, sb.std),
        after: (sa.mean, sa.std),
        series,
    };
    let record = TransparencyRecord {
        trial,
        before: t.before,
        after: t.after,
    };
    parts::write_json(&record_path(&o.common.out, "transparency", trial), &record)?;
    Ok(t)
}

/// The controller's model entry the transparency check follows: `ctrl.A[k,k]`.
fn model_entry(o: &HandOptions) -> String {
    format!("ctrl.A[{k},{k}]", k = o.channel)
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &HandOptions) -> serde_json::Value {
    let c = &o.common;
    json!({"experiment": "hand", "seed": c.seed, "objects": o.objects, "settle_s": o.settle,
           "window_s": o.window, "transparency_trials": o.transparency_trials,
           "channel": o.channel, "overrides": c.overrides,
           "replace": super::replace_identity(&c.replace)})
}

fn from_identity(v: &serde_json::Value) -> Result<HandOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let u = |k: &str| v[k].as_u64().ok_or_else(|| bad(k));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    let mut o = HandOptions {
        objects: u("objects")? as usize,
        settle: f("settle_s")?,
        window: f("window_s")?,
        transparency_trials: u("transparency_trials")? as usize,
        channel: u("channel")? as usize,
        ..HandOptions::default()
    };
    o.common.seed = u("seed")?;
    o.common.overrides = parts::strings(v, "overrides")?;
    Ok(o)
}

/// The transparency trials that a run of `o`'s placement trials includes.
fn transparency_trials(o: &HandOptions) -> std::ops::Range<usize> {
    let c = &o.common;
    c.first_trial
        ..(c.first_trial + c.trials)
            .min(o.transparency_trials)
            .max(c.first_trial)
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
            let path = record_path(dir, &format!("placement_{setup}"), t);
            let p: PlacementResult = parts::read_json(&path)?;
            if p.setup != setup || p.trial != t {
                return Err(Error::system(format!(
                    "{}: the record is of another setup or trial",
                    path.display()
                )));
            }
            places.push(p);
            files.push((dir.clone(), file_name(&path)));
            files.push((dir.clone(), format!("placement_{setup}_trial{t:02}.csv")));
            files.push((dir.clone(), poses_csv_name(setup, t)));
        }
    }
    let mut trans = Vec::new();
    for t in transparency_trials(&o) {
        let dir = &parts::part_of(&ps, t).dir;
        let path = record_path(dir, "transparency", t);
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
            series: parts::read_columns(&transparency_csv(dir, t), ["time", &model_entry(&o)])?,
        });
        files.push((dir.clone(), file_name(&path)));
    }
    parts::finish_merge(&ps, &id, &o.common, &files, started, || {
        write_summary(&o, &places, &trans)
    })
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// Runs the hand experiment and writes `summary.json`, `summary.md`, `fig1.svg/.png`,
/// `placements.csv` and `transparency_trial<k>.csv` into `o.common.out`. Trials that finished
/// before an error or an interrupt are summarized; the error is in the outcome.
pub fn run(o: &HandOptions) -> Result<Outcome<HandTrial>> {
    trial::run(&Hand { o })
}

/// Writes `summary.json`, `summary.md`, `placements.csv`, the transparency CSVs and `fig1`;
/// nothing in them depends on how the trials were run (that is in `run.json`).
fn write_summary(
    o: &HandOptions,
    places: &[PlacementResult],
    trans: &[TransparencyResult],
) -> Result<Report> {
    let c = &o.common;
    let stat_of = |setup: &str| {
        Stat::of(
            &places
                .iter()
                .filter(|p| p.setup == setup)
                .map(|p| p.placed)
                .collect::<Vec<_>>(),
        )
    };
    let (sf, sd) = (stat_of("framework"), stat_of("direct"));
    let mean_of = |v: Vec<f64>| Stat::of(&v).mean;
    let tr_json: Vec<serde_json::Value> = trans
        .iter()
        .map(|t| json!({"trial": t.trial, "before": {"mean": t.before.0, "std": t.before.1}, "after": {"mean": t.after.0, "std": t.after.1}}))
        .collect();
    let transparency_summary = if trans.is_empty() {
        json!(null)
    } else {
        json!({
            "variable": model_entry(o),
            "window_s": o.window,
            "before": {"mean": mean_of(trans.iter().map(|t| t.before.0).collect()), "std": mean_of(trans.iter().map(|t| t.before.1).collect())},
            "after": {"mean": mean_of(trans.iter().map(|t| t.after.0).collect()), "std": mean_of(trans.iter().map(|t| t.after.1).collect())},
            "per_trial": tr_json,
        })
    };
    let summary = json!({
        "experiment": "hand",
        "trials": c.trials,
        "seed": c.seed,
        "objects": o.objects,
        "overrides": c.overrides,
        "protocol": {"settle_s": o.settle, "transparency_window_s": o.window},
        "results": {"framework": {"placed": sf}, "direct": {"placed": sd}},
        "transparency": transparency_summary,
        "paper": {"framework": {"placed": PAPER[0].1}, "direct": {"placed": PAPER[1].1}},
    });
    c.write_summary_json(summary)?;

    let mut sorted: Vec<&PlacementResult> = places.iter().collect();
    sorted.sort_by(|a, b| (a.setup.as_str(), a.trial).cmp(&(b.setup.as_str(), b.trial)));
    let rows: Vec<Vec<Cell>> = sorted
        .iter()
        .map(|p| {
            vec![
                Cell::Text(&p.setup),
                Cell::Number(p.trial as f64),
                Cell::Number(p.dropped),
                Cell::Number(p.placed),
            ]
        })
        .collect();
    write_table(
        &c.out.join("placements.csv"),
        &["setup", "trial", "dropped", "placed"],
        &rows,
    )?;
    let columns = [model_entry(o)];
    for t in trans {
        let mut csv = CsvWriter::create(&transparency_csv(&c.out, t.trial))?;
        csv.start(&columns)?;
        for &(time, v) in &t.series {
            csv.row(time, &[v])?;
        }
        csv.finish()?;
    }

    let mut md = format!(
        "# Hand: objects placed of {} (mean ± std, standard error in brackets)\n\n\
         {} trials per setup{}, seed {}, settle {} s before the first drop.\n\n\
         | setup | placed | paper |\n|---|---|---|\n\
         | framework | {:.1} ± {:.1} ({:.2}) | {} |\n| direct | {:.1} ± {:.1} ({:.2}) | {} |\n",
        o.objects,
        c.trials,
        c.range_note(),
        c.seed,
        o.settle,
        sf.mean,
        sf.std,
        sf.sem,
        PAPER[0].1,
        sd.mean,
        sd.std,
        sd.sem,
        PAPER[1].1
    );
    if !trans.is_empty() {
        md += &format!("\n## Transparency: ctrl.A[{k},{k}] over {w} s before and {w} s after the framework is switched on\n\n\
                        | trial | before (mean ± std) | after (mean ± std) |\n|---|---|---|\n", k = o.channel, w = o.window);
        for t in trans {
            md += &format!(
                "| {} | {:.4} ± {:.4} | {:.4} ± {:.4} |\n",
                t.trial, t.before.0, t.before.1, t.after.0, t.after.1
            );
        }
    }
    let report = super::write_report(&c.out, md)?;

    if !places.is_empty() {
        let groups = vec![(
            "objects placed",
            vec![
                Bar {
                    series: "framework",
                    stat: &sf,
                    paper: Some(PAPER[0].1),
                },
                Bar {
                    series: "direct",
                    stat: &sd,
                    paper: Some(PAPER[1].1),
                },
            ],
        )];
        let title = format!("Objects placed of {} (red: paper)", o.objects);
        let bars = (title.as_str(), "objects", groups.as_slice());
        let var = format!(
            "ctrl.A[{k},{k}], framework on at the red line",
            k = o.channel
        );
        match trans.first() {
            Some(t) => report::bars_and_series(
                &c.out.join("fig1"),
                bars,
                (
                    var.as_str(),
                    "model entry",
                    &t.series,
                    Some(o.settle + o.window),
                ),
            )?,
            None => report::bar_chart(&c.out.join("fig1"), bars.0, bars.1, bars.2)?,
        }
    }
    Ok(report)
}
