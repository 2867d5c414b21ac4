//! The wheeled-robot experiment (paper section 5, Fig. 2 and Fig. 3).
//!
//! Per trial: adaptation (framework passive) and learning with goals switching every
//! `goal_timeout` s, a snapshot of every instance at the end of learning, then the normal,
//! obstacle and defective tasks, each restored from that snapshot and run for `task` seconds
//! with goals switching only when reached. Goals counted are `goals_reached` increments.

use super::parts;
use super::report::{self, Arena, Bar, Stat};
use super::{apply, apply_user, interrupted, out_dir, pool, progress};
use master::{Error, Result};
use master::SystemBuilder;
use master::Value;
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;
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

/// Options of `master experiment wheeled`.
#[derive(Clone, Debug)]
pub struct WheeledOptions {
    /// Trials `first_trial..first_trial + trials` run (`--trial-range`); trial k has seed `seed + k`.
    pub trials: usize,
    pub first_trial: usize,
    pub seed: u64,
    /// Worker threads (0 = all cores).
    pub jobs: usize,
    pub out: PathBuf,
    /// Folder of the packaged systems (`wheeled_*.ssp`).
    pub systems: PathBuf,
    pub setups: Vec<String>,
    /// Adaptation (framework passive), learning and task durations in seconds.
    pub adapt: f64,
    pub learn: f64,
    pub task: f64,
    /// `goal_timeout` during adaptation and learning (the paper: 50 s).
    pub learn_goal_timeout: f64,
    /// Trace sampling: one CSV row every this many macro steps.
    pub trace_every: u64,
    /// `component.variable=VALUE` settings for every setup with that component (`--set`).
    pub overrides: Vec<String>,
    /// Components run with another FMU (`--replace`), in every setup that has them.
    pub replace: Vec<master::ssp::Replacement>,
}

impl Default for WheeledOptions {
    fn default() -> Self {
        WheeledOptions {
            trials: 25,
            first_trial: 0,
            seed: 1,
            jobs: 0,
            out: PathBuf::from("results/wheeled"),
            systems: super::default_systems_dir(),
            setups: SETUPS[..3].iter().map(|s| s.to_string()).collect(),
            adapt: 60.0,
            learn: 300.0,
            task: 600.0,
            learn_goal_timeout: 50.0,
            trace_every: 5,
            overrides: Vec::new(),
            replace: Vec::new(),
        }
    }
}

struct Setup {
    name: String,
    system: &'static str,
    framework: bool,
    settings: Vec<(String, Value)>,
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
            vec![("post.mode".to_string(), s("qlearning_primitives"))],
        ),
        "qlearning_motor" => (
            "wheeled_framework",
            true,
            vec![("post.mode".to_string(), s("qlearning_motor"))],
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
    pub defect_wheel: i32,
    pub tasks: Vec<TaskResult>,
}

const RECORD: [&str; 7] = [
    "plant.x",
    "plant.y",
    "plant.heading",
    "plant.speed",
    "plant.goal_index",
    "plant.goals_reached",
    "plant.collision",
];

fn run_trial(
    base: &SystemBuilder,
    setup: &Setup,
    trial: usize,
    o: &WheeledOptions,
) -> Result<TrialResult> {
    let seed = o.seed + trial as u64;
    // Every wheel is the defective one in a quarter of the trials.
    let defect_wheel = 1 + (trial % 4) as i32;
    let mut b = base.clone();
    apply_user(&mut b, &o.overrides)?;
    apply(&mut b, &setup.settings);
    let int = |x: u64| Value::Integer((x % i32::MAX as u64) as i32);
    b.set("plant", "seed", int(seed));
    b.set("plant", "goal_timeout", Value::Real(o.learn_goal_timeout));
    if setup.framework {
        b.set("post", "seed", int(seed));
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
    let mut sys = b.build()?;
    let h = sys.step_size();
    let refs: Vec<_> = RECORD.iter().map(|n| sys.var(n)).collect::<Result<_>>()?;
    let value = |sys: &master::System, k: usize| sys.buffered(refs[k]).unwrap_or(f64::NAN);
    let learn_steps = ((o.adapt + o.learn) / h).round() as u64;
    for _ in 0..learn_steps {
        if interrupted() {
            return Err(Error::Interrupted { time: sys.time() });
        }
        sys.step()?;
    }
    let snapshot = sys.save_state()?;
    let task_steps = (o.task / h).round() as u64;
    let dir = o.out.join("trials");
    let mut tasks = Vec::with_capacity(TASKS.len());
    for task in TASKS {
        sys.restore_state(&snapshot)?;
        sys.set_value("plant.goal_timeout", Value::Real(0.0))?;
        sys.set_value("plant.obstacles", Value::Boolean(task == "obstacle"))?;
        sys.set_value(
            "plant.defect_wheel",
            Value::Integer(if task == "defective" { defect_wheel } else { 0 }),
        )?;
        let start = [value(&sys, 0), value(&sys, 1), value(&sys, 2), sys.time()];
        let g0 = value(&sys, 5);
        let path = dir.join(format!("{}_trial{:02}_{task}.csv", setup.name, trial));
        let file = std::fs::File::create(&path).map_err(|e| Error::io(&path, e))?;
        let mut csv = std::io::BufWriter::new(file);
        let io = |e| Error::io(&path, e);
        writeln!(
            csv,
            "\"time\",\"x\",\"y\",\"heading\",\"speed\",\"goal_index\",\"goals\",\"collision\""
        )
        .map_err(io)?;
        let mut trace = Vec::with_capacity((task_steps / o.trace_every + 2) as usize);
        let mut speed_sum = 0.0;
        for k in 0..=task_steps {
            if k > 0 {
                if interrupted() {
                    return Err(Error::Interrupted { time: sys.time() });
                }
                sys.step()?;
                speed_sum += value(&sys, 3).abs();
            }
            if k % o.trace_every == 0 || k == task_steps {
                let (x, y) = (value(&sys, 0), value(&sys, 1));
                trace.push((x, y));
                writeln!(
                    csv,
                    "{:?},{:?},{:?},{:?},{:?},{},{},{}",
                    sys.time() - start[3],
                    x,
                    y,
                    value(&sys, 2),
                    value(&sys, 3),
                    value(&sys, 4),
                    value(&sys, 5) - g0,
                    value(&sys, 6)
                )
                .map_err(io)?;
            }
        }
        csv.flush().map_err(io)?;
        tasks.push(TaskResult {
            goals: value(&sys, 5) - g0,
            start,
            mean_speed: speed_sum / task_steps.max(1) as f64,
            trace,
        });
    }
    let t = TrialResult {
        setup: setup.name.clone(),
        trial,
        seed,
        defect_wheel,
        tasks,
    };
    write_record(o, &t)?;
    Ok(t)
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
                   "defect_wheel": t.defect_wheel, "tasks": tasks});
    let name = record_name(&t.setup, t.trial);
    report::write_json(&o.out.join("trials").join(format!("{name}.json")), &v)
}

fn read_trial(dir: &std::path::Path, setup: &str, trial: usize) -> Result<TrialResult> {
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
        defect_wheel: v["defect_wheel"]
            .as_i64()
            .ok_or_else(|| bad("\"defect_wheel\" missing"))? as i32,
        tasks,
    })
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &WheeledOptions) -> serde_json::Value {
    json!({"experiment": "wheeled", "seed": o.seed, "setups": o.setups,
           "overrides": o.overrides, "replace": super::replace_identity(&o.replace), "adapt_s": o.adapt, "learn_s": o.learn, "task_s": o.task,
           "learn_goal_timeout_s": o.learn_goal_timeout, "trace_every": o.trace_every})
}

fn from_identity(v: &serde_json::Value) -> Result<WheeledOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    let strings = |k: &str| -> Result<Vec<String>> {
        v[k].as_array()
            .and_then(|a| a.iter().map(|x| x.as_str().map(String::from)).collect())
            .ok_or_else(|| bad(k))
    };
    Ok(WheeledOptions {
        seed: v["seed"].as_u64().ok_or_else(|| bad("seed"))?,
        setups: strings("setups")?,
        overrides: strings("overrides")?,
        adapt: f("adapt_s")?,
        learn: f("learn_s")?,
        task: f("task_s")?,
        learn_goal_timeout: f("learn_goal_timeout_s")?,
        trace_every: v["trace_every"]
            .as_u64()
            .ok_or_else(|| bad("trace_every"))?,
        ..WheeledOptions::default()
    })
}

/// `master experiment merge` for wheeled parts: checks them, copies their trial files into
/// `out` and writes the summary, table and figures of all their trials.
pub fn merge(dirs: &[PathBuf], out: &std::path::Path) -> Result<()> {
    let started = Instant::now();
    let (id, first, n, ps) = parts::check_parts(dirs, out)?;
    let mut o = from_identity(&id)?;
    o.first_trial = first;
    o.trials = n;
    o.out = out.to_path_buf();
    let setups: Vec<Setup> = o.setups.iter().map(|s| setup(s)).collect::<Result<_>>()?;
    // Read everything before writing anything: a bad part leaves no half-merged folder.
    let mut done = Vec::new();
    for t in first..first + n {
        for s in &setups {
            done.push(read_trial(&parts::part_of(&ps, t).dir, &s.name, t)?);
        }
    }
    out_dir(&o.out.join("trials"))?;
    for t in &done {
        let name = record_name(&t.setup, t.trial);
        let mut files = vec![format!("{name}.json")];
        files.extend(TASKS.iter().map(|task| format!("{name}_{task}.csv")));
        parts::copy_trials(&parts::part_of(&ps, t.trial).dir, &o.out, &files)?;
    }
    parts::write_part(&o.out, &id, first, n)?;
    write_summary(&o, &setups, &done)?;
    let from: Vec<String> = ps.iter().map(|p| p.dir.display().to_string()).collect();
    parts::write_run(
        &o.out,
        json!({"merged_from": from, "merge_wall_time_s": started.elapsed().as_secs_f64()}),
    )
}

/// Runs the experiment and writes everything into `o.out`. Trials that finished before an
/// error or an interrupt are written; the error is returned afterwards.
pub fn run(o: &WheeledOptions) -> Result<Vec<TrialResult>> {
    let started = Instant::now();
    let setups: Vec<Setup> = o.setups.iter().map(|s| setup(s)).collect::<Result<_>>()?;
    out_dir(&o.out.join("trials"))?;
    let mut builders = Vec::new();
    for s in &setups {
        builders.push(super::load_system_with(
            &o.systems, s.system, &RECORD, &o.replace,
        )?);
    }
    super::check_components(
        &o.replace,
        &o.overrides,
        &builders.iter().collect::<Vec<_>>(),
    )?;
    // A part is only what finished: part.json is written after the last trial.
    parts::remove_part(&o.out)?;
    let jobs: Vec<(usize, usize)> = (o.first_trial..o.first_trial + o.trials)
        .flat_map(|t| (0..setups.len()).map(move |s| (s, t)))
        .collect();
    let pb = progress(jobs.len() as u64, "wheeled");
    let outcomes: Vec<Result<TrialResult>> = pool(o.jobs)?.install(|| {
        jobs.par_iter()
            .map(|&(s, t)| {
                let r = run_trial(&builders[s], &setups[s], t, o).map_err(|e| {
                    Error::system(format!("setup {}, trial {t}: {e}", setups[s].name))
                });
                pb.inc(1);
                r
            })
            .collect()
    });
    pb.finish_and_clear();
    let mut done = Vec::new();
    let mut first_error = None;
    for r in outcomes {
        match r {
            Ok(t) => done.push(t),
            Err(e) => {
                if first_error.is_none() {
                    first_error = Some(e);
                }
            }
        }
    }
    write_summary(o, &setups, &done)?;
    if first_error.is_none() {
        parts::write_part(&o.out, &identity(o), o.first_trial, o.trials)?;
    }
    parts::write_run(
        &o.out,
        json!({"wall_time_s": started.elapsed().as_secs_f64(), "jobs": o.jobs,
               "trial_range": [o.first_trial, o.first_trial + o.trials]}),
    )?;
    match first_error {
        Some(e) => Err(e),
        None => Ok(done),
    }
}

/// Writes `summary.json`, `summary.md`, `goals.csv` and the figures. Nothing in them depends
/// on how the trials were run (threads, parts, wall time: those are in `run.json`).
fn write_summary(o: &WheeledOptions, setups: &[Setup], done: &[TrialResult]) -> Result<()> {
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
    let mut summary = json!({
        "experiment": "wheeled",
        "trials": o.trials,
        "seed": o.seed,
        "overrides": o.overrides,
        "protocol": {"adapt_s": o.adapt, "learn_s": o.learn, "task_s": o.task,
                     "learn_goal_timeout_s": o.learn_goal_timeout,
                     "defect_wheel": "1 + trial % 4 (reversed wheel)"},
        "results": results,
        "paper": paper,
    });
    if o.first_trial != 0 {
        summary["first_trial"] = json!(o.first_trial);
    }
    report::write_json(&o.out.join("summary.json"), &summary)?;

    // Per-trial goals, one row per setup and trial.
    let mut rows = String::from(
        "\"setup\",\"trial\",\"seed\",\"defect_wheel\",\"normal\",\"obstacle\",\"defective\"\n",
    );
    let mut sorted: Vec<&TrialResult> = done.iter().collect();
    sorted.sort_by(|a, b| (a.setup.as_str(), a.trial).cmp(&(b.setup.as_str(), b.trial)));
    for t in &sorted {
        rows += &format!(
            "{},{},{},{},{},{},{}\n",
            t.setup,
            t.trial,
            t.seed,
            t.defect_wheel,
            t.tasks[0].goals,
            t.tasks[1].goals,
            t.tasks[2].goals
        );
    }
    let goals_csv = o.out.join("goals.csv");
    std::fs::write(&goals_csv, rows).map_err(|e| Error::io(&goals_csv, e))?;

    let paper_of =
        |setup: &str, k: usize| PAPER.iter().find(|(s, _)| *s == setup).map(|(_, v)| v[k]);
    let range = if o.first_trial == 0 {
        String::new()
    } else {
        format!(" (trials {}..{})", o.first_trial, o.first_trial + o.trials)
    };
    let mut md = format!(
        "# Wheeled robot: goals visited in {} s (mean ± std, standard error in brackets)\n\n\
         {} trials per setup{range}, seed {}, protocol {} s adaptation + {} s learning, tasks from the state saved \
         at the end of learning.\n\n\
         | setup | normal | obstacle | defective | paper normal | paper obstacle | paper defective |\n\
         |---|---|---|---|---|---|---|\n",
        o.task, o.trials, o.seed, o.adapt, o.learn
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
    let summary_md = o.out.join("summary.md");
    std::fs::write(&summary_md, md).map_err(|e| Error::io(&summary_md, e))?;

    if done.is_empty() {
        return Ok(());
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
        &o.out.join("fig2"),
        "Goals visited in 10 min (mean ± std; red: paper)",
        "goals",
        &groups,
    )?;

    let goals = goal_positions();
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
        let boxes = if k == 1 {
            obstacle_boxes(&o.overrides)
        } else {
            Vec::new()
        };
        let arena = Arena {
            half_side: 16.0,
            goals: &goals,
            goal_radius: 1.0,
            boxes: &boxes,
        };
        let title = format!(
            "{setup}, {} task: trial {} ({} goals)",
            TASKS[k], t.trial, t.tasks[k].goals
        );
        report::trace_plot(
            &o.out.join(format!("fig3_{setup}_{}", TASKS[k])),
            &title,
            &arena,
            &t.tasks[k].trace,
        )?;
    }
    Ok(())
}

/// The goals of the WheeledRobot's default arena (corners of the centred square of side 16).
fn goal_positions() -> Vec<(f64, f64)> {
    vec![(8.0, 8.0), (-8.0, 8.0), (-8.0, -8.0), (8.0, -8.0)]
}

/// Obstacle boxes as drawn: the plant places them at the midpoints of the square's sides,
/// `obstacle_offset` towards the centre (size and offset as `--set` gives them, else defaults).
fn obstacle_boxes(overrides: &[String]) -> Vec<(f64, f64, f64, f64)> {
    let setting = |name: &str, default: f64| {
        overrides
            .iter()
            .rev()
            .find_map(|o| {
                let (k, v) = o.split_once('=')?;
                (k.trim() == name).then(|| v.trim().parse::<f64>().ok())?
            })
            .unwrap_or(default)
    };
    let half = setting("plant.obstacle_size", 2.0) / 2.0;
    let c = 8.0 - setting("plant.obstacle_offset", 0.0);
    vec![
        (0.0, c, half, half),
        (-c, 0.0, half, half),
        (0.0, -c, half, half),
        (c, 0.0, half, half),
    ]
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
