//! The wheeled-robot experiment (paper section 5, Fig. 2 and Fig. 3).
//!
//! Per trial: adaptation (framework passive) and learning with goals switching every
//! `goal_timeout` s, a snapshot of every instance at the end of learning, then the normal,
//! obstacle and defective tasks, each restored from that snapshot and run for `task` seconds
//! with goals switching only when reached. Goals counted are `goals_reached` increments.

use super::report::{self, ArenaPlot, Bar, Stat};
use super::trial::{self, Protocol};
use super::{parts, CommonOptions, Outcome, Report};
use crate::table::{write_table, Cell};
use master::{CsvWriter, Error, Recorder, Result, System, SystemBuilder, Value};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The three tasks, in the order they are run from the saved state.
pub const TASKS: [&str; 3] = ["normal", "obstacle", "defective"];

/// The paper's means (Fig. 2): framework and pure homeokinetic control.
pub const PAPER: [(&str, [f64; 3]); 2] = [
    ("framework", [25.8, 19.5, 26.2]),
    ("direct", [1.8, 1.6, 2.3]),
];

/// Every setup this experiment knows; the first three are the default.
pub const SETUPS: [&str; 5] = [
    "framework",
    "direct",
    "primitives",
    "qlearning_primitives",
    "qlearning_motor",
];

/// Trials per setup unless `--trials` says otherwise (the paper: 25).
pub const TRIALS: usize = 25;
/// Adaptation phase (s) unless `--adapt` says otherwise.
pub const ADAPT_S: f64 = 60.0;
/// Learning phase (s) unless `--learn` says otherwise.
pub const LEARN_S: f64 = 300.0;
/// Each task (s) unless `--task` says otherwise.
pub const TASK_S: f64 = 600.0;

/// The setups run unless `--setups` says otherwise.
pub fn default_setups() -> Vec<String> {
    SETUPS[..3].iter().map(|s| s.to_string()).collect()
}

/// Options of `master experiment wheeled`.
#[derive(Clone, Debug)]
pub struct WheeledOptions {
    pub common: CommonOptions,
    pub setups: Vec<String>,
    /// Adaptation (framework passive), learning and task durations in seconds.
    pub adapt: f64,
    pub learn: f64,
    pub task: f64,
    /// `goal_timeout` during adaptation and learning (the paper: 50 s).
    pub learn_goal_timeout: f64,
    /// Trace sampling: one CSV row every this many macro steps.
    pub trace_every: u64,
}

impl Default for WheeledOptions {
    fn default() -> Self {
        WheeledOptions {
            common: CommonOptions::defaults("wheeled", TRIALS),
            setups: default_setups(),
            adapt: ADAPT_S,
            learn: LEARN_S,
            task: TASK_S,
            learn_goal_timeout: 50.0,
            trace_every: 5,
        }
    }
}

struct Setup {
    name: String,
    system: &'static str,
    framework: bool,
    settings: Vec<(&'static str, &'static str, Value)>,
}

fn setup(name: &str) -> Result<Setup> {
    let s = |v: &str| Value::String(v.to_string());
    let (system, framework, settings) = match name {
        "framework" => ("wheeled_framework", true, vec![]),
        "direct" => ("wheeled_direct", false, vec![]),
        "primitives" => ("wheeled_primitives", true, vec![]),
        "qlearning_primitives" => (
            "wheeled_framework",
            true,
            vec![("post", "mode", s("qlearning_primitives"))],
        ),
        "qlearning_motor" => (
            "wheeled_framework",
            true,
            vec![("post", "mode", s("qlearning_motor"))],
        ),
        other => {
            return Err(Error::system(format!(
                "unknown setup \"{other}\" (one of {})",
                SETUPS.join(", ")
            )))
        }
    };
    Ok(Setup {
        name: name.to_string(),
        system,
        framework,
        settings,
    })
}

/// The packaged system a setup runs (`wheeled_framework`, ...).
pub fn system_of(name: &str) -> Result<&'static str> {
    setup(name).map(|s| s.system)
}

/// The arena a trial ran in, as the plant's own variables gave it after initialization (its
/// parameters as the start values, the system's bindings and `--set` made them, and the
/// calculated parameters it derives from them): what the trajectory figure draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Arena {
    /// Inner side of the square arena.
    pub arena_size: f64,
    /// Side of the centred square whose corners are the goals.
    pub goal_square: f64,
    pub goal_radius: f64,
    /// Side of the square obstacle boxes.
    pub obstacle_size: f64,
    /// Shift of the boxes from the goal square's side midpoints towards the centre.
    pub obstacle_offset: f64,
    /// The goal centres in the plant's order (`plant.goal_x[i]`, `plant.goal_y[i]`).
    pub goals: Vec<(f64, f64)>,
    /// The obstacle boxes (centre x, centre y, half x, half y) from `plant.obstacle_x[i]`,
    /// `obstacle_y[i]`, `obstacle_size_x[i]`, `obstacle_size_y[i]`.
    pub obstacle_boxes: Vec<(f64, f64, f64, f64)>,
}

impl Arena {
    /// The plant's parameters of the arena, in the order of the fields.
    const VARIABLES: [&'static str; 5] = [
        "arena_size",
        "goal_square",
        "goal_radius",
        "obstacle_size",
        "obstacle_offset",
    ];

    /// Reads the arena from the plant of a built (initialized) system.
    pub fn read(sys: &mut System) -> Result<Arena> {
        let mut v = [0.0; 5];
        for (x, name) in v.iter_mut().zip(Self::VARIABLES) {
            *x = sys.real(&format!("plant.{name}"))?;
        }
        // As many goals and boxes as the plant declares (`goal_x[1]`, `goal_x[2]`, ...).
        let mut goals = Vec::new();
        for i in 1.. {
            let Ok(x) = sys.var(&format!("plant.goal_x[{i}]")) else {
                break;
            };
            let y = sys.var(&format!("plant.goal_y[{i}]"))?;
            goals.push((real(sys, x)?, real(sys, y)?));
        }
        let mut obstacle_boxes = Vec::new();
        for i in 1.. {
            let Ok(x) = sys.var(&format!("plant.obstacle_x[{i}]")) else {
                break;
            };
            let y = sys.var(&format!("plant.obstacle_y[{i}]"))?;
            let sx = sys.var(&format!("plant.obstacle_size_x[{i}]"))?;
            let sy = sys.var(&format!("plant.obstacle_size_y[{i}]"))?;
            obstacle_boxes.push((
                real(sys, x)?,
                real(sys, y)?,
                real(sys, sx)? / 2.0,
                real(sys, sy)? / 2.0,
            ));
        }
        Ok(Arena {
            arena_size: v[0],
            goal_square: v[1],
            goal_radius: v[2],
            obstacle_size: v[3],
            obstacle_offset: v[4],
            goals,
            obstacle_boxes,
        })
    }

    fn to_json(&self) -> serde_json::Value {
        let v = [
            self.arena_size,
            self.goal_square,
            self.goal_radius,
            self.obstacle_size,
            self.obstacle_offset,
        ];
        let mut m: serde_json::Map<String, serde_json::Value> = Self::VARIABLES
            .iter()
            .zip(v)
            .map(|(k, x)| (k.to_string(), json!(x)))
            .collect();
        let goals: Vec<[f64; 2]> = self.goals.iter().map(|&(x, y)| [x, y]).collect();
        let boxes: Vec<[f64; 4]> = self
            .obstacle_boxes
            .iter()
            .map(|&(x, y, hx, hy)| [x, y, hx, hy])
            .collect();
        m.insert("goals".into(), json!(goals));
        m.insert("obstacle_boxes".into(), json!(boxes));
        serde_json::Value::Object(m)
    }

    fn from_json(v: &serde_json::Value, path: &Path) -> Result<Arena> {
        let mut x = [0.0; 5];
        for (x, k) in x.iter_mut().zip(Self::VARIABLES) {
            *x = parts::num(v, k, path)?;
        }
        let rows = |key: &str, n: usize| -> Result<Vec<Vec<f64>>> {
            let bad = || Error::system(format!("{}: arena \"{key}\" is malformed", path.display()));
            v[key]
                .as_array()
                .ok_or_else(bad)?
                .iter()
                .map(|r| {
                    let r: Vec<f64> = r
                        .as_array()
                        .ok_or_else(bad)?
                        .iter()
                        .filter_map(|x| x.as_f64())
                        .collect();
                    if r.len() == n {
                        Ok(r)
                    } else {
                        Err(bad())
                    }
                })
                .collect()
        };
        Ok(Arena {
            arena_size: x[0],
            goal_square: x[1],
            goal_radius: x[2],
            obstacle_size: x[3],
            obstacle_offset: x[4],
            goals: rows("goals", 2)?.iter().map(|r| (r[0], r[1])).collect(),
            obstacle_boxes: rows("obstacle_boxes", 4)?
                .iter()
                .map(|r| (r[0], r[1], r[2], r[3]))
                .collect(),
        })
    }
}

/// A Real (or Integer) variable's value as f64.
fn real(sys: &mut System, r: master::VarRef) -> Result<f64> {
    match sys.get(r)? {
        Value::Real(x) => Ok(x),
        Value::Integer(x) => Ok(x as f64),
        Value::Boolean(b) => Ok(b as i32 as f64),
        Value::String(_) => Err(Error::system("a String where a number was expected")),
    }
}

/// What one task of one trial produced.
#[derive(Clone, Debug)]
pub struct TaskResult {
    pub goals: f64,
    /// Plant pose and time right after the snapshot was restored: identical for all tasks.
    pub start: [f64; 4],
    pub mean_speed: f64,
    pub trace: Vec<(f64, f64)>,
}

/// One trial of one setup.
#[derive(Clone, Debug)]
pub struct TrialResult {
    pub setup: String,
    pub trial: usize,
    pub seed: u64,
    /// The plant's number of wheels (`plant.wheels`).
    pub wheels: usize,
    pub defect_wheel: i32,
    /// The arena the trial ran in.
    pub arena: Arena,
    pub tasks: Vec<TaskResult>,
}

/// The plant's variables recorded in every step, read back by name (through [`Recorded`]).
const X: &str = "plant.x";
const Y: &str = "plant.y";
const HEADING: &str = "plant.heading";
const SPEED: &str = "plant.speed";
const GOAL_INDEX: &str = "plant.goal_index";
const GOALS_REACHED: &str = "plant.goals_reached";
const COLLISION: &str = "plant.collision";
const RECORD: [&str; 7] = [X, Y, HEADING, SPEED, GOAL_INDEX, GOALS_REACHED, COLLISION];

/// The handles of the recorded variables, looked up once per trial by name.
struct Recorded {
    x: master::VarRef,
    y: master::VarRef,
    heading: master::VarRef,
    speed: master::VarRef,
    goal_index: master::VarRef,
    goals_reached: master::VarRef,
    collision: master::VarRef,
}

impl Recorded {
    fn of(sys: &System) -> Result<Recorded> {
        Ok(Recorded {
            x: sys.var(X)?,
            y: sys.var(Y)?,
            heading: sys.var(HEADING)?,
            speed: sys.var(SPEED)?,
            goal_index: sys.var(GOAL_INDEX)?,
            goals_reached: sys.var(GOALS_REACHED)?,
            collision: sys.var(COLLISION)?,
        })
    }
}

/// The columns of a task's trace CSV: time since the task started, then the pose, the goal
/// and the goals reached in this task.
const TRACE_COLUMNS: [&str; 7] = [
    "x",
    "y",
    "heading",
    "speed",
    "goal_index",
    "goals",
    "collision",
];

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
        let seed = Value::Integer(trial::seed_of(o.common.seed, trial));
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

/// Adaptation and learning, a snapshot, then each task from it with its trace CSV.
fn run_trial(
    mut sys: System,
    setup: &Setup,
    trial: usize,
    o: &WheeledOptions,
) -> Result<TrialResult> {
    // Every wheel is the defective one in as many trials as any other: 1 + trial % wheels,
    // with the plant's count of wheels.
    let wheels = sys.real("plant.wheels")? as usize;
    if wheels == 0 {
        return Err(Error::system("the plant has no wheels (plant.wheels = 0)"));
    }
    let defect_wheel = 1 + (trial % wheels) as i32;
    let arena = Arena::read(&mut sys)?;
    let h = sys.step_size();
    let r = Recorded::of(&sys)?;
    let value = |sys: &System, v: master::VarRef| sys.buffered(v).unwrap_or(f64::NAN);
    trial::steps(&mut sys, ((o.adapt + o.learn) / h).round() as u64)?;
    let snapshot = sys.save_state()?;
    let task_steps = (o.task / h).round() as u64;
    let dir = o.common.out.join("trials");
    let columns: Vec<String> = TRACE_COLUMNS.iter().map(|c| c.to_string()).collect();
    let mut tasks = Vec::with_capacity(TASKS.len());
    for task in TASKS {
        sys.restore_state(&snapshot)?;
        sys.set_value("plant.goal_timeout", Value::Real(0.0))?;
        sys.set_value("plant.obstacles", Value::Boolean(task == "obstacle"))?;
        sys.set_value(
            "plant.defect_wheel",
            Value::Integer(if task == "defective" { defect_wheel } else { 0 }),
        )?;
        let start = [
            value(&sys, r.x),
            value(&sys, r.y),
            value(&sys, r.heading),
            sys.time(),
        ];
        let g0 = value(&sys, r.goals_reached);
        let path = dir.join(format!("{}_trial{:02}_{task}.csv", setup.name, trial));
        let mut csv = CsvWriter::create(&path)?;
        csv.start(&columns)?;
        let mut trace = Vec::with_capacity((task_steps / o.trace_every + 2) as usize);
        let mut speed_sum = 0.0;
        for k in 0..=task_steps {
            if k > 0 {
                trial::step(&mut sys)?;
                speed_sum += value(&sys, r.speed).abs();
            }
            if k % o.trace_every == 0 || k == task_steps {
                let (x, y) = (value(&sys, r.x), value(&sys, r.y));
                trace.push((x, y));
                // In the order of TRACE_COLUMNS.
                let row = [
                    x,
                    y,
                    value(&sys, r.heading),
                    value(&sys, r.speed),
                    value(&sys, r.goal_index),
                    value(&sys, r.goals_reached) - g0,
                    value(&sys, r.collision),
                ];
                csv.row(sys.time() - start[3], &row)?;
            }
        }
        csv.finish()?;
        tasks.push(TaskResult {
            goals: value(&sys, r.goals_reached) - g0,
            start,
            mean_speed: speed_sum / task_steps.max(1) as f64,
            trace,
        });
    }
    Ok(TrialResult {
        setup: setup.name.clone(),
        trial,
        seed: o.common.seed + trial as u64,
        wheels,
        defect_wheel,
        arena,
        tasks,
    })
}

fn record_name(setup: &str, trial: usize) -> String {
    format!("{setup}_trial{trial:02}")
}

/// The trial's numbers as `trials/<setup>_trial<NN>.json` (its traces are in the task CSVs).
fn write_record(o: &WheeledOptions, t: &TrialResult) -> Result<()> {
    let tasks: Vec<serde_json::Value> = TASKS
        .iter()
        .zip(&t.tasks)
        .map(|(name, r)| {
            json!({"task": name, "goals": r.goals, "start": r.start, "mean_speed": r.mean_speed})
        })
        .collect();
    let v = json!({"setup": t.setup, "trial": t.trial, "seed": t.seed,
                   "wheels": t.wheels, "defect_wheel": t.defect_wheel, "arena": t.arena.to_json(), "tasks": tasks});
    let name = record_name(&t.setup, t.trial);
    report::write_json(
        &o.common.out.join("trials").join(format!("{name}.json")),
        &v,
    )
}

fn read_trial(dir: &Path, setup: &str, trial: usize) -> Result<TrialResult> {
    let name = record_name(setup, trial);
    let path = dir.join("trials").join(format!("{name}.json"));
    let v = parts::read_record(&path)?;
    let bad = |what: &str| Error::system(format!("{}: {what}", path.display()));
    if v["setup"] != setup || v["trial"] != trial {
        return Err(bad("the record is of another setup or trial"));
    }
    let mut tasks = Vec::new();
    for (k, task) in TASKS.iter().enumerate() {
        let r = &v["tasks"][k];
        if r["task"] != *task {
            return Err(bad(&format!("task {k} is not \"{task}\"")));
        }
        let start: Vec<f64> = r["start"]
            .as_array()
            .map(|a| a.iter().filter_map(|x| x.as_f64()).collect())
            .unwrap_or_default();
        if start.len() != 4 {
            return Err(bad("\"start\" is not four numbers"));
        }
        let csv = dir.join("trials").join(format!("{name}_{task}.csv"));
        tasks.push(TaskResult {
            goals: parts::num(r, "goals", &path)?,
            start: [start[0], start[1], start[2], start[3]],
            mean_speed: parts::num(r, "mean_speed", &path)?,
            trace: parts::read_columns(&csv, [1, 2])?,
        });
    }
    Ok(TrialResult {
        setup: setup.to_string(),
        trial,
        seed: v["seed"].as_u64().ok_or_else(|| bad("\"seed\" missing"))?,
        wheels: v["wheels"]
            .as_u64()
            .ok_or_else(|| bad("\"wheels\" missing"))? as usize,
        defect_wheel: v["defect_wheel"]
            .as_i64()
            .ok_or_else(|| bad("\"defect_wheel\" missing"))? as i32,
        arena: Arena::from_json(&v["arena"], &path)?,
        tasks,
    })
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &WheeledOptions) -> serde_json::Value {
    let c = &o.common;
    json!({"experiment": "wheeled", "seed": c.seed, "setups": o.setups,
           "overrides": c.overrides, "replace": super::replace_identity(&c.replace),
           "adapt_s": o.adapt, "learn_s": o.learn, "task_s": o.task,
           "learn_goal_timeout_s": o.learn_goal_timeout, "trace_every": o.trace_every})
}

fn from_identity(v: &serde_json::Value) -> Result<WheeledOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    let mut o = WheeledOptions {
        setups: parts::strings(v, "setups")?,
        adapt: f("adapt_s")?,
        learn: f("learn_s")?,
        task: f("task_s")?,
        learn_goal_timeout: f("learn_goal_timeout_s")?,
        trace_every: v["trace_every"]
            .as_u64()
            .ok_or_else(|| bad("trace_every"))?,
        ..WheeledOptions::default()
    };
    o.common.seed = v["seed"].as_u64().ok_or_else(|| bad("seed"))?;
    o.common.overrides = parts::strings(v, "overrides")?;
    Ok(o)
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
            let name = record_name(&s.name, t);
            files.push((dir.clone(), format!("{name}.json")));
            files.extend(
                TASKS
                    .iter()
                    .map(|task| (dir.clone(), format!("{name}_{task}.csv"))),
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

/// Writes `summary.json`, `summary.md`, `goals.csv` and the figures. Nothing in them depends
/// on how the trials were run (threads, parts, wall time: those are in `run.json`).
fn write_summary(o: &WheeledOptions, setups: &[Setup], done: &[TrialResult]) -> Result<Report> {
    let c = &o.common;
    let mut results = serde_json::Map::new();
    let mut stats: Vec<(String, Vec<Stat>)> = Vec::new();
    for s in setups {
        let trials: Vec<&TrialResult> = done.iter().filter(|t| t.setup == s.name).collect();
        let mut per_task = serde_json::Map::new();
        let mut st = Vec::new();
        for (k, task) in TASKS.iter().enumerate() {
            let goals: Vec<f64> = trials.iter().map(|t| t.tasks[k].goals).collect();
            let stat = Stat::of(&goals);
            let speeds: Vec<f64> = trials.iter().map(|t| t.tasks[k].mean_speed).collect();
            let mut v = serde_json::to_value(&stat).unwrap();
            v["mean_speed"] = json!(Stat::of(&speeds).mean);
            per_task.insert(task.to_string(), v);
            st.push(stat);
        }
        per_task.insert("trials".into(), json!(trials.len()));
        results.insert(s.name.clone(), serde_json::Value::Object(per_task));
        stats.push((s.name.clone(), st));
    }
    let paper: serde_json::Map<String, serde_json::Value> = PAPER
        .iter()
        .map(|(s, v)| {
            (
                s.to_string(),
                json!({"normal": v[0], "obstacle": v[1], "defective": v[2]}),
            )
        })
        .collect();
    // The plant's wheel count as the trials read it (4 for WheeledRobot).
    let wheels = done
        .first()
        .map_or("wheels".to_string(), |t| t.wheels.to_string());
    let summary = json!({
        "experiment": "wheeled",
        "trials": c.trials,
        "seed": c.seed,
        "overrides": c.overrides,
        "protocol": {"adapt_s": o.adapt, "learn_s": o.learn, "task_s": o.task,
                     "learn_goal_timeout_s": o.learn_goal_timeout,
                     "defect_wheel": format!("1 + trial % {wheels} (reversed wheel)")},
        "results": results,
        "paper": paper,
    });
    c.write_summary_json(summary)?;

    // Per-trial goals, one row per setup and trial.
    let mut sorted: Vec<&TrialResult> = done.iter().collect();
    sorted.sort_by(|a, b| (a.setup.as_str(), a.trial).cmp(&(b.setup.as_str(), b.trial)));
    let rows: Vec<Vec<Cell>> = sorted
        .iter()
        .map(|t| {
            let mut row = vec![
                Cell::Text(&t.setup),
                Cell::Number(t.trial as f64),
                Cell::Number(t.seed as f64),
                Cell::Number(t.defect_wheel as f64),
            ];
            row.extend(t.tasks.iter().map(|r| Cell::Number(r.goals)));
            row
        })
        .collect();
    let mut columns = vec!["setup", "trial", "seed", "defect_wheel"];
    columns.extend(TASKS);
    write_table(&c.out.join("goals.csv"), &columns, &rows)?;

    let paper_of =
        |setup: &str, k: usize| PAPER.iter().find(|(s, _)| *s == setup).map(|(_, v)| v[k]);
    let range = c.range_note();
    let mut md = format!(
        "# Wheeled robot: goals visited in {} s (mean ± std, standard error in brackets)\n\n\
         {} trials per setup{range}, seed {}, protocol {} s adaptation + {} s learning, tasks from the state saved \
         at the end of learning.\n\n\
         | setup | normal | obstacle | defective | paper normal | paper obstacle | paper defective |\n\
         |---|---|---|---|---|---|---|\n",
        o.task, c.trials, c.seed, o.adapt, o.learn
    );
    for (name, st) in &stats {
        let cell = |s: &Stat| format!("{:.1} ± {:.1} ({:.1})", s.mean, s.std, s.sem);
        let p = |k| paper_of(name, k).map_or("–".to_string(), |v| format!("{v}"));
        md += &format!(
            "| {name} | {} | {} | {} | {} | {} | {} |\n",
            cell(&st[0]),
            cell(&st[1]),
            cell(&st[2]),
            p(0),
            p(1),
            p(2)
        );
    }
    let report = super::write_report(&c.out, md)?;

    if done.is_empty() {
        return Ok(report);
    }
    let groups: Vec<(&str, Vec<Bar>)> = TASKS
        .iter()
        .enumerate()
        .map(|(k, task)| {
            (
                *task,
                stats
                    .iter()
                    .map(|(name, st)| Bar {
                        series: name.as_str(),
                        stat: &st[k],
                        paper: paper_of(name, k),
                    })
                    .collect(),
            )
        })
        .collect();
    report::bar_chart(
        &c.out.join("fig2"),
        "Goals visited in 10 min (mean ± std; red: paper)",
        "goals",
        &groups,
    )?;

    for (setup, k) in [("direct", 0), ("framework", 0), ("framework", 1)] {
        let mut ts: Vec<&TrialResult> = done.iter().filter(|t| t.setup == setup).collect();
        if ts.is_empty() {
            continue;
        }
        // The trial with the median number of goals: representative, not the best.
        ts.sort_by(|a, b| {
            a.tasks[k]
                .goals
                .total_cmp(&b.tasks[k].goals)
                .then(a.trial.cmp(&b.trial))
        });
        let t = ts[ts.len() / 2];
        // Only the obstacle task has the boxes in the arena.
        let boxes: &[_] = if TASKS[k] == "obstacle" {
            &t.arena.obstacle_boxes
        } else {
            &[]
        };
        let arena = ArenaPlot {
            half_side: t.arena.arena_size / 2.0,
            goals: &t.arena.goals,
            goal_radius: t.arena.goal_radius,
            boxes,
        };
        let title = format!(
            "{setup}, {} task: trial {} ({} goals)",
            TASKS[k], t.trial, t.tasks[k].goals
        );
        report::trace_plot(
            &c.out.join(format!("fig3_{setup}_{}", TASKS[k])),
            &title,
            &arena,
            &t.tasks[k].trace,
        )?;
    }
    Ok(report)
}

/// Parses the `--setups` list (`all` = every setup).
pub fn parse_setups(s: &str) -> Result<Vec<String>> {
    if s == "all" {
        return Ok(SETUPS.iter().map(|s| s.to_string()).collect());
    }
    let v: Vec<String> = s
        .split(',')
        .map(|x| x.trim().to_string())
        .filter(|x| !x.is_empty())
        .collect();
    for name in &v {
        setup(name)?;
    }
    Ok(v)
}
