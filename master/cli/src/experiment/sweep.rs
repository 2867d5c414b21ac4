//! `master sweep wheeled|hand --vary COMP.VAR=V1,V2,...`: the experiment at every point of a
//! grid of settings, every point with the same seeds (paired comparison).
//!
//! Point k of the grid is a whole experiment in `<out>/point<kk>/` (with the point's settings
//! appended to `--set`); `sweep.csv`, `sweep.md` and `sweep.svg/.png` are written from the
//! points' `summary.json`. A point's trials can run as separate jobs (`--point K
//! --trial-range A..B --out PART`, then `master experiment merge`), which is how runners that
//! distribute the work use it; `--collect` then writes the sweep's files from the point folders.

use super::command::{hand_options, wheeled_options};
use super::report::{self, Stat};
use super::{hand, load_system, wheeled, HandArgs, WheeledArgs};
use crate::table::{write_table, Cell};
use master::SystemBuilder;
use master::{Error, Result};
use serde_json::{json, Value as Json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// `master sweep ...`.
#[derive(clap::Subcommand, Debug, Clone)]
pub enum SweepCommand {
    /// Sweep settings of the wheeled-robot experiment.
    Wheeled(SweepWheeledArgs),
    /// Sweep settings of the hand experiment.
    Hand(SweepHandArgs),
}

/// `master sweep wheeled`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepWheeledArgs {
    #[command(flatten)]
    pub exp: WheeledArgs,
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// `master sweep hand`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepHandArgs {
    #[command(flatten)]
    pub exp: HandArgs,
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// The sweep's own options.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepArgs {
    /// A varied setting and its values; repeated, the grid is every combination (the first
    /// `--vary` changes slowest). Output folder default: results/sweep_<experiment>.
    #[arg(long, value_name = "COMP.VAR=V1,V2,...", required = true)]
    pub vary: Vec<String>,
    /// Run only point K (0-based, in grid order) into --out, as a part of that point's
    /// experiment (with --trial-range: a trial job; merge with `master experiment merge`).
    #[arg(long, value_name = "K")]
    pub point: Option<usize>,
    /// Run nothing: write sweep.csv, sweep.md and the figure from the point folders in --out.
    #[arg(long, conflicts_with = "point")]
    pub collect: bool,
}

/// One varied setting.
#[derive(Clone, Debug)]
pub struct Axis {
    pub name: String,
    pub values: Vec<String>,
}

/// Parses `--vary COMP.VAR=V1,V2,...`.
pub fn parse_axes(vary: &[String]) -> Result<Vec<Axis>> {
    let mut axes: Vec<Axis> = Vec::new();
    for v in vary {
        let (name, values) = v
            .split_once('=')
            .ok_or_else(|| Error::system(format!("--vary {v}: expected COMP.VAR=V1,V2,...")))?;
        let name = name.trim();
        let ok = name
            .split_once('.')
            .is_some_and(|(c, var)| !c.is_empty() && !var.is_empty());
        if !ok {
            return Err(Error::system(format!(
                "--vary {v}: expected COMP.VAR=V1,V2,... (a component and a variable)"
            )));
        }
        let values: Vec<String> = values
            .split(',')
            .map(|x| x.trim().to_string())
            .filter(|x| !x.is_empty())
            .collect();
        if values.is_empty() {
            return Err(Error::system(format!("--vary {v}: empty value list")));
        }
        if axes.iter().any(|a| a.name == name) {
            return Err(Error::system(format!("--vary {name}: given twice")));
        }
        axes.push(Axis {
            name: name.to_string(),
            values,
        });
    }
    Ok(axes)
}

/// The grid's points in order (the first axis changes slowest): the value index per axis.
pub fn points(axes: &[Axis]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for a in axes {
        out = out
            .into_iter()
            .flat_map(|p| {
                (0..a.values.len()).map(move |i| {
                    let mut q = p.clone();
                    q.push(i);
                    q
                })
            })
            .collect();
    }
    out
}

fn settings_of(axes: &[Axis], point: &[usize]) -> Vec<String> {
    axes.iter()
        .zip(point)
        .map(|(a, &i)| format!("{}={}", a.name, a.values[i]))
        .collect()
}

/// Checks every value of every axis by building the setups' systems with it: an unknown
/// component or variable, or a value the FMU rejects, is an error before anything runs.
fn validate(axes: &[Axis], builders: &[(String, SystemBuilder)]) -> Result<()> {
    for a in axes {
        let comp = a.name.split_once('.').map(|(c, _)| c).unwrap_or("");
        let with: Vec<&(String, SystemBuilder)> = builders
            .iter()
            .filter(|(_, b)| b.component_names().iter().any(|n| n == comp))
            .collect();
        if with.is_empty() {
            let setups: Vec<&str> = builders.iter().map(|(s, _)| s.as_str()).collect();
            return Err(Error::system(format!(
                "--vary {}: no component \"{comp}\" in the systems of the setups ({})",
                a.name,
                setups.join(", ")
            )));
        }
        for v in &a.values {
            for (setup, b) in &with {
                let mut b = b.clone();
                b.set_text(&format!("{}={v}", a.name))?;
                b.start_time(0.0).stop_time(1.0);
                b.build().map_err(|e| {
                    Error::system(format!("--vary {}={v} (setup {setup}): {e}", a.name))
                })?;
            }
        }
    }
    Ok(())
}

fn point_dir(out: &Path, k: usize) -> PathBuf {
    out.join(format!("point{k:02}"))
}

/// Runs `master sweep ...`.
pub fn command(cmd: &SweepCommand) -> Result<()> {
    let (sweep, common) = match cmd {
        SweepCommand::Wheeled(a) => (&a.sweep, &a.exp.common),
        SweepCommand::Hand(a) => (&a.sweep, &a.exp.common),
    };
    super::set_isolation(common.isolate.options()?);
    let axes = parse_axes(&sweep.vary)?;
    let experiment = match cmd {
        SweepCommand::Wheeled(_) => "wheeled",
        SweepCommand::Hand(_) => "hand",
    };
    let systems = common
        .systems
        .clone()
        .unwrap_or_else(super::default_systems_dir);
    let (builders, setups, tasks): (Vec<(String, SystemBuilder)>, Vec<String>, Vec<String>) =
        match cmd {
            SweepCommand::Wheeled(a) => {
                let setups = wheeled::parse_setups(&a.exp.setups)?;
                let mut bs = Vec::new();
                for s in &setups {
                    bs.push((
                        s.clone(),
                        load_system(&systems, wheeled::system_of(s)?, &[], &[])?,
                    ));
                }
                let tasks = wheeled::TASKS.iter().map(|t| t.to_string()).collect();
                (bs, setups, tasks)
            }
            SweepCommand::Hand(_) => {
                let setups: Vec<String> = hand::SETUPS.iter().map(|s| s.to_string()).collect();
                let mut bs = Vec::new();
                for s in &setups {
                    bs.push((
                        s.clone(),
                        load_system(&systems, &format!("hand_{s}"), &[], &[])?,
                    ));
                }
                (bs, setups, vec!["placed".to_string()])
            }
        };
    validate(&axes, &builders)?;
    let out = common
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("results/sweep_{experiment}")));
    let grid = points(&axes);
    let (first, trials) = common.range(match cmd {
        SweepCommand::Wheeled(_) => wheeled::TRIALS,
        SweepCommand::Hand(_) => hand::TRIALS,
    })?;
    if common.plan {
        let pts: Vec<Json> = grid
            .iter()
            .enumerate()
            .map(|(k, p)| json!({"index": k, "dir": point_dir(&out, k), "set": settings_of(&axes, p)}))
            .collect();
        let plan = json!({"kind": "sweep", "experiment": experiment, "out": out,
                          "first_trial": first, "trials": trials, "points": pts,
                          "job_args": common.job_args});
        println!("{plan}");
        return Ok(());
    }
    let run_point = |k: usize, dir: &Path| -> Result<()> {
        let extra = settings_of(&axes, &grid[k]);
        match cmd {
            SweepCommand::Wheeled(a) => {
                let mut o = wheeled_options(&a.exp)?;
                o.common.out = dir.to_path_buf();
                o.common.overrides.extend(extra);
                wheeled::run(&o)?.into_trials().map(|_| ())
            }
            SweepCommand::Hand(a) => {
                let mut o = hand_options(&a.exp)?;
                o.common.out = dir.to_path_buf();
                o.common.overrides.extend(extra);
                hand::run(&o)?.into_trials().map(|_| ())
            }
        }
    };
    if let Some(k) = sweep.point {
        if k >= grid.len() {
            return Err(Error::system(format!(
                "--point {k}: the grid has {} points (0..{})",
                grid.len(),
                grid.len()
            )));
        }
        run_point(k, &out)?;
        eprintln!("point {k} in {}", out.display());
        return Ok(());
    }
    if !sweep.collect {
        for k in 0..grid.len() {
            eprintln!(
                "point {k} of {}: {}",
                grid.len(),
                settings_of(&axes, &grid[k]).join(" ")
            );
            run_point(k, &point_dir(&out, k))
                .map_err(|e| Error::system(format!("point {k}: {e}")))?;
        }
    }
    let base_overrides = common.set.clone();
    let table = collect(
        &out,
        &axes,
        &grid,
        &setups,
        &tasks,
        &base_overrides,
        experiment,
    )?;
    eprintln!("sweep results in {}", out.display());
    println!("{table}");
    Ok(())
}

/// What a sweep reads of a point's `summary.json` (the rest of the file is ignored).
#[derive(serde::Deserialize)]
struct PointSummary {
    #[serde(default)]
    overrides: Vec<String>,
    /// Per setup, per task: its statistics (and `trials`, a count, beside them).
    results: BTreeMap<String, BTreeMap<String, TaskEntry>>,
}

/// An entry of a setup's results: a task's statistics, or another field (the trial count).
#[derive(serde::Deserialize)]
#[serde(untagged)]
enum TaskEntry {
    Stat(StatEntry),
    Other(serde::de::IgnoredAny),
}

/// A task's statistics as the summary writes them (NaN is written as null).
#[derive(serde::Deserialize)]
struct StatEntry {
    mean: Option<f64>,
    std: Option<f64>,
    sem: Option<f64>,
    #[serde(default)]
    per_trial: Vec<Option<f64>>,
}

/// One point's statistics per setup and task, read from its `summary.json`.
fn read_point(
    dir: &Path,
    expected_overrides: &[String],
    setups: &[String],
    tasks: &[String],
) -> Result<Vec<Vec<Stat>>> {
    let path = dir.join(crate::layout::SUMMARY_JSON);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    let v: PointSummary = serde_json::from_str(&text)
        .map_err(|e| Error::system(format!("{}: {e}", path.display())))?;
    if v.overrides != expected_overrides {
        return Err(Error::system(format!(
            "{}: a run with the settings {:?}, not this point's {expected_overrides:?}",
            path.display(),
            v.overrides
        )));
    }
    let f = |x: Option<f64>| x.unwrap_or(f64::NAN);
    let mut out = Vec::new();
    for s in setups {
        let mut row = Vec::new();
        for t in tasks {
            let Some(TaskEntry::Stat(r)) = v.results.get(s).and_then(|r| r.get(t)) else {
                return Err(Error::system(format!(
                    "{}: no results for setup {s}, {t}",
                    path.display()
                )));
            };
            row.push(Stat {
                mean: f(r.mean),
                std: f(r.std),
                sem: f(r.sem),
                per_trial: r.per_trial.iter().map(|&x| f(x)).collect(),
            });
        }
        out.push(row);
    }
    Ok(out)
}

/// Writes `sweep.csv`, `sweep.md` and `sweep.svg/.png` from the point folders; returns the
/// table of `sweep.md`.
fn collect(
    out: &Path,
    axes: &[Axis],
    grid: &[Vec<usize>],
    setups: &[String],
    tasks: &[String],
    base_overrides: &[String],
    experiment: &str,
) -> Result<String> {
    let mut stats = Vec::new();
    for (k, p) in grid.iter().enumerate() {
        let mut expected = base_overrides.to_vec();
        expected.extend(settings_of(axes, p));
        stats.push(read_point(&point_dir(out, k), &expected, setups, tasks)?);
    }
    let sweep = Collected {
        out,
        axes,
        grid,
        setups,
        tasks,
        stats,
        what: if experiment == "wheeled" {
            "goals visited"
        } else {
            "objects placed"
        },
    };
    sweep.write_csv()?;
    let md = sweep.markdown(experiment);
    let path = out.join("sweep.md");
    std::fs::write(&path, &md).map_err(|e| Error::io(&path, e))?;
    sweep.figures()?;
    crate::pages::sweep_page(out)?;
    Ok(md)
}

/// A sweep's statistics, per point, setup and task, and what they count.
struct Collected<'a> {
    out: &'a Path,
    axes: &'a [Axis],
    grid: &'a [Vec<usize>],
    setups: &'a [String],
    tasks: &'a [String],
    stats: Vec<Vec<Vec<Stat>>>,
    what: &'static str,
}

impl Collected<'_> {
    /// `sweep.csv`: one row per point, setup and task, with every trial's value.
    fn write_csv(&self) -> Result<()> {
        let mut columns = vec!["point"];
        columns.extend(self.axes.iter().map(|a| a.name.as_str()));
        columns.extend(["setup", "task", "trials", "mean", "std", "sem", "per_trial"]);
        let per_trial: Vec<Vec<Vec<String>>> = self
            .stats
            .iter()
            .map(|point| {
                point
                    .iter()
                    .map(|row| {
                        row.iter()
                            .map(|st| {
                                let v: Vec<String> =
                                    st.per_trial.iter().map(|x| format!("{x}")).collect();
                                v.join(" ")
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let mut rows = Vec::new();
        for (k, p) in self.grid.iter().enumerate() {
            for (si, s) in self.setups.iter().enumerate() {
                for (ti, t) in self.tasks.iter().enumerate() {
                    let st = &self.stats[k][si][ti];
                    let mut row = vec![Cell::Number(k as f64)];
                    row.extend(
                        self.axes
                            .iter()
                            .zip(p)
                            .map(|(a, &i)| Cell::Quoted(&a.values[i])),
                    );
                    row.extend([
                        Cell::Text(s),
                        Cell::Text(t),
                        Cell::Number(st.per_trial.len() as f64),
                        Cell::Number(st.mean),
                        Cell::Number(st.std),
                        Cell::Number(st.sem),
                        Cell::Quoted(&per_trial[k][si][ti]),
                    ]);
                    rows.push(row);
                }
            }
        }
        write_table(&self.out.join(crate::layout::SWEEP_CSV), &columns, &rows)
    }

    /// The series' names: one per setup and task.
    fn series(&self) -> Vec<String> {
        let mut series = Vec::new();
        for s in self.setups {
            for t in self.tasks {
                series.push(format!("{s} {t}"));
            }
        }
        series
    }

    /// `sweep.md`: the table of means, standard deviations and errors.
    fn markdown(&self, experiment: &str) -> String {
        let (axes, what) = (self.axes, self.what);
        let n = self
            .stats
            .first()
            .and_then(|p| p.first())
            .and_then(|r| r.first())
            .map_or(0, |s| s.per_trial.len());
        let names: Vec<&str> = axes.iter().map(|a| a.name.as_str()).collect();
        let mut md = format!(
            "# Sweep of the {experiment} experiment over {}: {what} (mean ± std, standard error in brackets)\n\n\
             {n} trials per point, the same seeds at every point (paired).\n\n| point |",
            names.join(" × ")
        );
        for a in axes {
            md += &format!(" {} |", a.name);
        }
        let series = self.series();
        for name in &series {
            md += &format!(" {name} |");
        }
        md += "\n|---|";
        md += &"---|".repeat(axes.len() + series.len());
        md += "\n";
        for (k, p) in self.grid.iter().enumerate() {
            md += &format!("| {k} |");
            for (a, &i) in axes.iter().zip(p) {
                md += &format!(" {} |", a.values[i]);
            }
            for row in &self.stats[k] {
                for st in row {
                    md += &format!(" {:.1} ± {:.1} ({:.1}) |", st.mean, st.std, st.sem);
                }
            }
            md += "\n";
        }
        md
    }

    /// Per series (setup, task) the mean and standard error at every point: heat maps over a
    /// two-axis grid, else lines.
    fn figures(&self) -> Result<()> {
        let (axes, what, tasks) = (self.axes, self.what, self.tasks);
        let series = self.series();
        let cell = |k: usize, j: usize| {
            let (si, ti) = (j / tasks.len(), j % tasks.len());
            let st = &self.stats[k][si][ti];
            (st.mean, st.sem)
        };
        let base = self.out.join("sweep");
        if axes.len() == 2 {
            let (nx, ny) = (axes[0].values.len(), axes[1].values.len());
            let panels: Vec<(String, Vec<Vec<f64>>)> = series
                .iter()
                .enumerate()
                .map(|(j, name)| {
                    let m = (0..nx)
                        .map(|x| (0..ny).map(|y| cell(x * ny + y, j).0).collect())
                        .collect();
                    (name.clone(), m)
                })
                .collect();
            return report::heat_maps(
                &base,
                &format!("{what} (mean)"),
                (&axes[0].name, &axes[0].values),
                (&axes[1].name, &axes[1].values),
                &panels,
            );
        }
        let (x_name, labels): (String, Vec<String>) = if axes.len() == 1 {
            (axes[0].name.clone(), axes[0].values.clone())
        } else {
            (
                "point".into(),
                (0..self.grid.len()).map(|k| k.to_string()).collect(),
            )
        };
        let lines: Vec<(String, Vec<(f64, f64)>)> = series
            .iter()
            .enumerate()
            .map(|(j, name)| {
                let points = (0..self.grid.len()).map(|k| cell(k, j)).collect();
                (name.clone(), points)
            })
            .collect();
        report::line_chart(
            &base,
            &format!("{what} (mean ± standard error)"),
            (&x_name, &labels),
            what,
            &lines,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_every_combination_first_axis_slowest() {
        let axes = parse_axes(&["a.x=1,2".into(), "b.y=p, q ,r".into()]).unwrap();
        assert_eq!(axes[1].values, ["p", "q", "r"]);
        let g = points(&axes);
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], [0, 0]);
        assert_eq!(g[1], [0, 1]);
        assert_eq!(g[3], [1, 0]);
        assert_eq!(settings_of(&axes, &g[5]), ["a.x=2", "b.y=r"]);
    }

    #[test]
    fn bad_vary_texts_are_named() {
        for (text, msg) in [
            ("plant.obstacle_size=", "empty value list"),
            ("plant.obstacle_size= , ", "empty value list"),
            ("obstacle_size=1,2", "a component and a variable"),
            ("plant.obstacle_size", "expected COMP.VAR"),
        ] {
            let e = parse_axes(&[text.to_string()]).unwrap_err().to_string();
            assert!(e.contains(text) && e.contains(msg), "{text}: {e}");
        }
        let e = parse_axes(&["a.x=1".into(), "a.x=2".into()]).unwrap_err();
        assert!(e.to_string().contains("given twice"));
    }
}
