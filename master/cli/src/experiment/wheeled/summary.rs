//! What the wheeled experiment reports over its trials: `summary.json`, `summary.md`,
//! `goals.csv`, the bar chart (Fig. 2) and the trajectory figures (Fig. 3).

use super::options::WheeledOptions;
use super::protocol::{TrialResult, TASKS};
use super::setups::Setup;
use crate::experiment::report::{self, ArenaPlot, Bar, Stat};
use crate::experiment::Report;
use crate::table::{write_table, Cell};
use master::Result;
use serde_json::json;

/// The paper's means (Fig. 2): framework and pure homeokinetic control.
pub const PAPER: [(&str, [f64; 3]); 2] = [
    ("framework", [25.8, 19.5, 26.2]),
    ("direct", [1.8, 1.6, 2.3]),
];

/// Writes `summary.json`, `summary.md`, `goals.csv` and the figures. Nothing in them depends
/// on how the trials were run (threads, parts, wall time: those are in `run.json`).
pub(super) fn write_summary(
    o: &WheeledOptions,
    setups: &[Setup],
    done: &[TrialResult],
) -> Result<Report> {
    let stats = summary_json(o, setups, done)?;
    goals_csv(o, done)?;
    let report = crate::experiment::write_report(&o.common.out, report_md(o, &stats))?;
    if done.is_empty() {
        return Ok(report);
    }
    fig2(o, &stats)?;
    fig3(o, done)?;
    Ok(report)
}

/// The paper's mean for `setup` in task `k`, if it has one.
fn paper_of(setup: &str, k: usize) -> Option<f64> {
    PAPER.iter().find(|(s, _)| *s == setup).map(|(_, v)| v[k])
}

/// `summary.json`; returns the goals' statistics per setup and task.
fn summary_json(
    o: &WheeledOptions,
    setups: &[Setup],
    done: &[TrialResult],
) -> Result<Vec<(String, Vec<Stat>)>> {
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
            let per_task = TASKS.iter().zip(v).map(|(t, x)| (t.to_string(), json!(x)));
            (s.to_string(), serde_json::Value::Object(per_task.collect()))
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
    Ok(stats)
}

/// `goals.csv`: the goals of every task, one row per setup and trial.
fn goals_csv(o: &WheeledOptions, done: &[TrialResult]) -> Result<()> {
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
    write_table(
        &o.common.out.join(crate::layout::GOALS_CSV),
        &columns,
        &rows,
    )
}

/// The text of `summary.md`: the table of goals against the paper's.
fn report_md(o: &WheeledOptions, stats: &[(String, Vec<Stat>)]) -> String {
    let c = &o.common;
    let range = c.range_note();
    let mut md = format!(
        "# Wheeled robot: goals visited in {} s (mean ± std, standard error in brackets)\n\n\
         {} trials per setup{range}, seed {}, protocol {} s adaptation + {} s learning, tasks from the state saved \
         at the end of learning.\n\n\
         | setup | normal | obstacle | defective | paper normal | paper obstacle | paper defective |\n\
         |---|---|---|---|---|---|---|\n",
        o.task, c.trials, c.seed, o.adapt, o.learn
    );
    for (name, st) in stats {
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
    md
}

/// Fig. 2: goals per task and setup, beside the paper's.
fn fig2(o: &WheeledOptions, stats: &[(String, Vec<Stat>)]) -> Result<()> {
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
        &o.common.out.join("fig2"),
        "Goals visited in 10 min (mean ± std; red: paper)",
        "goals",
        &groups,
    )
}

/// Fig. 3: the trajectories of the median trials, direct and framework in the normal task
/// and framework in the obstacle task.
fn fig3(o: &WheeledOptions, done: &[TrialResult]) -> Result<()> {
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
            &o.common.out.join(format!("fig3_{setup}_{}", TASKS[k])),
            &title,
            &arena,
            &t.tasks[k].trace,
        )?;
    }
    Ok(())
}
