//! The hand experiment (paper section 4, Fig. 1): objects placed on the palm with and without
//! the framework, and the transparency check of the controller's model.
//!
//! Placement trial: the controller settles for `settle` s (no drops), then `objects` balls are
//! dropped one after the other (the plant drops a ball whenever the hand is empty); the trial
//! ends `place_window` s after the last drop. Transparency: no drops; the framework is passive
//! for `window` s after settling and active (schedule mode, hand empty ⇒ p 0.4, q −0.4) for the
//! next `window` s; the controller's model entry `A[k,k]` is recorded throughout.

use super::parts;
use super::report::{self, Bar, Stat};
use super::{apply_user, interrupted, out_dir, pool, progress};
use master::{Error, Result};
use master::SystemBuilder;
use master::Value;
use rayon::prelude::*;
use serde_json::json;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// The paper's means (Fig. 1): objects placed of 10.
pub const PAPER: [(&str, f64); 2] = [("framework", 9.8), ("direct", 5.5)];

/// Options of `master experiment hand`.
#[derive(Clone, Debug)]
pub struct HandOptions {
    /// Placement trials `first_trial..first_trial + trials` run (`--trial-range`).
    pub trials: usize,
    pub first_trial: usize,
    pub seed: u64,
    pub jobs: usize,
    pub out: PathBuf,
    pub systems: PathBuf,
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
    /// `component.variable=VALUE` settings for every setup with that component (`--set`).
    pub overrides: Vec<String>,
    /// Components run with another FMU (`--replace`), in every setup that has them.
    pub replace: Vec<master::ssp::Replacement>,
}

impl Default for HandOptions {
    fn default() -> Self {
        HandOptions {
            trials: 10,
            first_trial: 0,
            seed: 1,
            jobs: 0,
            out: PathBuf::from("results/hand"),
            systems: super::default_systems_dir(),
            objects: 10,
            settle: 300.0,
            window: 180.0,
            transparency_trials: 3,
            channel: 6,
            overrides: Vec::new(),
            replace: Vec::new(),
        }
    }
}

const RECORD: [&str; 3] = [
    "plant.objects_dropped",
    "plant.objects_placed",
    "plant.object_present",
];

/// One placement trial.
#[derive(Clone, Debug)]
pub struct PlacementResult {
    pub setup: String,
    pub trial: usize,
    pub dropped: f64,
    pub placed: f64,
}

fn seed_of(o: &HandOptions, trial: usize) -> Value {
    Value::Integer(((o.seed + trial as u64) % i32::MAX as u64) as i32)
}

fn placement(
    base: &SystemBuilder,
    setup: &str,
    trial: usize,
    o: &HandOptions,
) -> Result<PlacementResult> {
    let mut b = base.clone();
    apply_user(&mut b, &o.overrides)?;
    b.set("plant", "seed", seed_of(o, trial));
    b.set("plant", "drop_start", Value::Real(o.settle));
    b.set(
        "plant",
        "objects_per_trial",
        Value::Integer(o.objects as i32),
    );
    b.set("plant", "drops_enabled", Value::Boolean(true));
    b.start_time(0.0);
    let mut sys = b.build()?;
    let dropped = sys.var(RECORD[0])?;
    let placed = sys.var(RECORD[1])?;
    let h = sys.step_size();
    let window = match sys.value("plant.place_window")? {
        Value::Real(x) => x,
        _ => 5.0,
    };
    let hold = match sys.value("plant.hold_time")? {
        Value::Real(x) => x,
        _ => 10.0,
    };
    let delay = match sys.value("plant.drop_delay")? {
        Value::Real(x) => x,
        _ => 3.0,
    };
    // Upper bound: every ball held for the whole hold time; normally it ends much earlier.
    let t_max = o.settle + o.objects as f64 * (delay + hold + window + 1.0) + 10.0;
    let mut last_drop_time = f64::NAN;
    let mut n_dropped = 0.0;
    while sys.time() < t_max {
        if interrupted() {
            return Err(Error::Interrupted { time: sys.time() });
        }
        sys.step()?;
        let d = sys.buffered(dropped).unwrap_or(0.0);
        if d > n_dropped {
            n_dropped = d;
            last_drop_time = sys.time();
        }
        if n_dropped as usize >= o.objects && sys.time() > last_drop_time + window + h {
            break;
        }
    }
    let p = PlacementResult {
        setup: setup.to_string(),
        trial,
        dropped: n_dropped,
        placed: sys.buffered(placed).unwrap_or(0.0),
    };
    let v = json!({"setup": p.setup, "trial": trial, "dropped": p.dropped, "placed": p.placed});
    report::write_json(
        &record_path(&o.out, &format!("placement_{setup}"), trial),
        &v,
    )?;
    Ok(p)
}

fn record_path(out: &std::path::Path, what: &str, trial: usize) -> PathBuf {
    out.join("trials")
        .join(format!("{what}_trial{trial:02}.json"))
}

fn transparency_csv(out: &std::path::Path, trial: usize) -> PathBuf {
    out.join(format!("transparency_trial{trial:02}.csv"))
}

/// The model entry before and after the framework is switched on.
#[derive(Clone, Debug)]
pub struct TransparencyResult {
    pub trial: usize,
    pub before: (f64, f64),
    pub after: (f64, f64),
    pub series: Vec<(f64, f64)>,
}

fn transparency(base: &SystemBuilder, trial: usize, o: &HandOptions) -> Result<TransparencyResult> {
    let mut b = base.clone();
    apply_user(&mut b, &o.overrides)?;
    let on = o.settle + o.window;
    b.set("plant", "seed", seed_of(o, trial));
    b.set("plant", "drops_enabled", Value::Boolean(false));
    b.set("post", "active_from", Value::Real(on));
    b.start_time(0.0);
    let mut sys = b.build()?;
    let a = sys.var(&format!("ctrl.A[{k},{k}]", k = o.channel))?;
    let h = sys.step_size();
    let settle_steps = (o.settle / h).round() as u64;
    let window_steps = (o.window / h).round() as u64;
    for _ in 0..settle_steps {
        if interrupted() {
            return Err(Error::Interrupted { time: sys.time() });
        }
        sys.step()?;
    }
    let mut series = Vec::with_capacity(2 * window_steps as usize);
    for _ in 0..2 * window_steps {
        if interrupted() {
            return Err(Error::Interrupted { time: sys.time() });
        }
        sys.step()?;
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
    let v = json!({"trial": trial, "before": [t.before.0, t.before.1], "after": [t.after.0, t.after.1]});
    report::write_json(&record_path(&o.out, "transparency", trial), &v)?;
    Ok(t)
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &HandOptions) -> serde_json::Value {
    json!({"experiment": "hand", "seed": o.seed, "objects": o.objects, "settle_s": o.settle,
           "window_s": o.window, "transparency_trials": o.transparency_trials,
           "channel": o.channel, "overrides": o.overrides,
           "replace": super::replace_identity(&o.replace)})
}

fn from_identity(v: &serde_json::Value) -> Result<HandOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let u = |k: &str| v[k].as_u64().ok_or_else(|| bad(k));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    Ok(HandOptions {
        seed: u("seed")?,
        objects: u("objects")? as usize,
        settle: f("settle_s")?,
        window: f("window_s")?,
        transparency_trials: u("transparency_trials")? as usize,
        channel: u("channel")? as usize,
        overrides: v["overrides"]
            .as_array()
            .and_then(|a| a.iter().map(|x| x.as_str().map(String::from)).collect())
            .ok_or_else(|| bad("overrides"))?,
        ..HandOptions::default()
    })
}

/// The transparency trials that a run of `o`'s placement trials includes.
fn transparency_trials(o: &HandOptions) -> std::ops::Range<usize> {
    o.first_trial
        ..(o.first_trial + o.trials)
            .min(o.transparency_trials)
            .max(o.first_trial)
}

/// `master experiment merge` for hand parts: checks them and writes the files of one run of
/// all their trials into `out`.
pub fn merge(dirs: &[PathBuf], out: &std::path::Path) -> Result<()> {
    let started = Instant::now();
    let (id, first, n, ps) = parts::check_parts(dirs, out)?;
    let mut o = from_identity(&id)?;
    o.first_trial = first;
    o.trials = n;
    o.out = out.to_path_buf();
    let mut places = Vec::new();
    let mut names = Vec::new();
    for t in first..first + n {
        let dir = &parts::part_of(&ps, t).dir;
        for setup in ["framework", "direct"] {
            let path = record_path(dir, &format!("placement_{setup}"), t);
            let v = parts::read_record(&path)?;
            if v["setup"] != setup || v["trial"] != t {
                return Err(Error::system(format!(
                    "{}: the record is of another setup or trial",
                    path.display()
                )));
            }
            places.push(PlacementResult {
                setup: setup.to_string(),
                trial: t,
                dropped: parts::num(&v, "dropped", &path)?,
                placed: parts::num(&v, "placed", &path)?,
            });
            names.push((dir.clone(), path));
        }
    }
    let mut trans = Vec::new();
    for t in transparency_trials(&o) {
        let dir = &parts::part_of(&ps, t).dir;
        let path = record_path(dir, "transparency", t);
        let v = parts::read_record(&path)?;
        let pair = |k: &str| -> Result<(f64, f64)> {
            match v[k]
                .as_array()
                .map(|a| a.iter().filter_map(|x| x.as_f64()).collect::<Vec<_>>())
            {
                Some(a) if a.len() == 2 => Ok((a[0], a[1])),
                _ => Err(Error::system(format!(
                    "{}: \"{k}\" is not [mean, std]",
                    path.display()
                ))),
            }
        };
        trans.push(TransparencyResult {
            trial: t,
            before: pair("before")?,
            after: pair("after")?,
            series: parts::read_columns(&transparency_csv(dir, t), [0, 1])?,
        });
        names.push((dir.clone(), path));
    }
    out_dir(&o.out.join("trials"))?;
    for (dir, path) in &names {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        parts::copy_trials(dir, &o.out, &[name])?;
    }
    parts::write_part(&o.out, &id, first, n)?;
    write_summary(&o, &places, &trans)?;
    let from: Vec<String> = ps.iter().map(|p| p.dir.display().to_string()).collect();
    parts::write_run(
        &o.out,
        json!({"merged_from": from, "merge_wall_time_s": started.elapsed().as_secs_f64()}),
    )
}

/// Runs the hand experiment and writes `summary.json`, `summary.md`, `fig1.svg/.png`,
/// `placements.csv` and `transparency_trial<k>.csv` into `o.out`.
pub fn run(o: &HandOptions) -> Result<()> {
    let started = Instant::now();
    out_dir(&o.out.join("trials"))?;
    // A part is only what finished: part.json is written after the last trial.
    parts::remove_part(&o.out)?;
    let framework = super::load_system_with(&o.systems, "hand_framework", &RECORD, &o.replace)?;
    let direct = super::load_system_with(&o.systems, "hand_direct", &RECORD, &o.replace)?;
    super::check_components(&o.replace, &o.overrides, &[&framework, &direct])?;
    enum Job {
        Place(&'static str, usize),
        Transparency(usize),
    }
    let mut jobs: Vec<Job> = Vec::new();
    for t in o.first_trial..o.first_trial + o.trials {
        jobs.push(Job::Place("framework", t));
        jobs.push(Job::Place("direct", t));
    }
    for t in transparency_trials(o) {
        jobs.push(Job::Transparency(t));
    }
    let pb = progress(jobs.len() as u64, "hand");
    enum Out {
        Place(PlacementResult),
        Transparency(TransparencyResult),
    }
    let outcomes: Vec<Result<Out>> = pool(o.jobs)?.install(|| {
        jobs.par_iter()
            .map(|j| {
                let r = match j {
                    Job::Place(setup, t) => {
                        let b = if *setup == "framework" {
                            &framework
                        } else {
                            &direct
                        };
                        placement(b, setup, *t, o)
                            .map(Out::Place)
                            .map_err(|e| Error::system(format!("setup {setup}, trial {t}: {e}")))
                    }
                    Job::Transparency(t) => transparency(&framework, *t, o)
                        .map(Out::Transparency)
                        .map_err(|e| Error::system(format!("transparency, trial {t}: {e}"))),
                };
                pb.inc(1);
                r
            })
            .collect()
    });
    pb.finish_and_clear();
    let mut places = Vec::new();
    let mut trans = Vec::new();
    let mut first_error = None;
    for r in outcomes {
        match r {
            Ok(Out::Place(p)) => places.push(p),
            Ok(Out::Transparency(t)) => trans.push(t),
            Err(e) => {
                first_error.get_or_insert(e);
            }
        }
    }
    write_summary(o, &places, &trans)?;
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
        None => Ok(()),
    }
}

/// Writes `summary.json`, `summary.md`, `placements.csv`, the transparency CSVs and `fig1`;
/// nothing in them depends on how the trials were run (that is in `run.json`).
fn write_summary(
    o: &HandOptions,
    places: &[PlacementResult],
    trans: &[TransparencyResult],
) -> Result<()> {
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
            "variable": format!("ctrl.A[{k},{k}]", k = o.channel),
            "window_s": o.window,
            "before": {"mean": mean_of(trans.iter().map(|t| t.before.0).collect()), "std": mean_of(trans.iter().map(|t| t.before.1).collect())},
            "after": {"mean": mean_of(trans.iter().map(|t| t.after.0).collect()), "std": mean_of(trans.iter().map(|t| t.after.1).collect())},
            "per_trial": tr_json,
        })
    };
    let mut summary = json!({
        "experiment": "hand",
        "trials": o.trials,
        "seed": o.seed,
        "objects": o.objects,
        "overrides": o.overrides,
        "protocol": {"settle_s": o.settle, "transparency_window_s": o.window},
        "results": {"framework": {"placed": sf}, "direct": {"placed": sd}},
        "transparency": transparency_summary,
        "paper": {"framework": {"placed": PAPER[0].1}, "direct": {"placed": PAPER[1].1}},
    });
    if o.first_trial != 0 {
        summary["first_trial"] = json!(o.first_trial);
    }
    report::write_json(&o.out.join("summary.json"), &summary)?;

    let mut csv = String::from("\"setup\",\"trial\",\"dropped\",\"placed\"\n");
    let mut sorted: Vec<&PlacementResult> = places.iter().collect();
    sorted.sort_by(|a, b| (a.setup.as_str(), a.trial).cmp(&(b.setup.as_str(), b.trial)));
    for p in sorted {
        csv += &format!("{},{},{},{}\n", p.setup, p.trial, p.dropped, p.placed);
    }
    let path = o.out.join("placements.csv");
    std::fs::write(&path, csv).map_err(|e| Error::io(&path, e))?;
    for t in trans {
        let path = transparency_csv(&o.out, t.trial);
        let mut f =
            std::io::BufWriter::new(std::fs::File::create(&path).map_err(|e| Error::io(&path, e))?);
        let io = |e| Error::io(&path, e);
        writeln!(f, "\"time\",\"ctrl.A[{k},{k}]\"", k = o.channel).map_err(io)?;
        for (time, v) in &t.series {
            writeln!(f, "{time:?},{v:?}").map_err(io)?;
        }
        f.flush().map_err(io)?;
    }

    let mut md = format!(
        "# Hand: objects placed of {} (mean ± std, standard error in brackets)\n\n\
         {} trials per setup{}, seed {}, settle {} s before the first drop.\n\n\
         | setup | placed | paper |\n|---|---|---|\n\
         | framework | {:.1} ± {:.1} ({:.2}) | {} |\n| direct | {:.1} ± {:.1} ({:.2}) | {} |\n",
        o.objects,
        o.trials,
        if o.first_trial == 0 {
            String::new()
        } else {
            format!(" (trials {}..{})", o.first_trial, o.first_trial + o.trials)
        },
        o.seed,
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
    let path = o.out.join("summary.md");
    std::fs::write(&path, md).map_err(|e| Error::io(&path, e))?;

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
                &o.out.join("fig1"),
                bars,
                (
                    var.as_str(),
                    "model entry",
                    &t.series,
                    Some(o.settle + o.window),
                ),
            )?,
            None => report::bar_chart(&o.out.join("fig1"), bars.0, bars.1, bars.2)?,
        }
    }
    Ok(())
}
