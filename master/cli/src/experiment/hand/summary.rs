//! What the hand experiment reports over its trials: `summary.json`, `summary.md`,
//! `placements.csv`, the transparency CSVs and Fig. 1.

use super::options::{model_entry, HandOptions};
use super::records::{PlacementResult, TransparencyResult};
use crate::experiment::report::{self, Bar, Stat};
use crate::experiment::Report;
use crate::layout;
use crate::table::{write_table, Cell};
use master::{CsvWriter, Recorder, Result};
use serde_json::json;

/// The paper's means (Fig. 1): objects placed of 10.
pub const PAPER: [(&str, f64); 2] = [("framework", 9.8), ("direct", 5.5)];

/// Writes `summary.json`, `summary.md`, `placements.csv`, the transparency CSVs and `fig1`;
/// nothing in them depends on how the trials were run (that is in `run.json`).
pub(super) fn write_summary(
    o: &HandOptions,
    places: &[PlacementResult],
    trans: &[TransparencyResult],
) -> Result<Report> {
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
    summary_json(o, trans, &sf, &sd)?;
    placements_csv(o, places)?;
    transparency_csvs(o, trans)?;
    let report = crate::experiment::write_report(&o.common.out, report_md(o, trans, &sf, &sd))?;
    if !places.is_empty() {
        fig1(o, trans, &sf, &sd)?;
    }
    Ok(report)
}

/// `summary.json`: the placements per setup (`sf` framework, `sd` direct) and the
/// transparency check.
fn summary_json(o: &HandOptions, trans: &[TransparencyResult], sf: &Stat, sd: &Stat) -> Result<()> {
    let c = &o.common;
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

    Ok(())
}

/// `placements.csv`: one row per setup and trial.
fn placements_csv(o: &HandOptions, places: &[PlacementResult]) -> Result<()> {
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
        &o.common.out.join(layout::PLACEMENTS_CSV),
        &["setup", "trial", "dropped", "placed"],
        &rows,
    )
}

/// `transparency_trial<NN>.csv`: the model entry's series of each transparency run.
fn transparency_csvs(o: &HandOptions, trans: &[TransparencyResult]) -> Result<()> {
    let columns = [model_entry(o)];
    for t in trans {
        let mut csv = CsvWriter::create(&layout::transparency_csv(&o.common.out, t.trial))?;
        csv.start(&columns)?;
        for &(time, v) in &t.series {
            csv.row(time, &[v])?;
        }
        csv.finish()?;
    }

    Ok(())
}

/// The text of `summary.md`: placements against the paper's, and the transparency table.
fn report_md(o: &HandOptions, trans: &[TransparencyResult], sf: &Stat, sd: &Stat) -> String {
    let c = &o.common;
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
    md
}

/// Fig. 1: placements against the paper's, beside the model entry of the first transparency
/// run.
fn fig1(o: &HandOptions, trans: &[TransparencyResult], sf: &Stat, sd: &Stat) -> Result<()> {
    let groups = vec![(
        "objects placed",
        vec![
            Bar {
                series: "framework",
                stat: sf,
                paper: Some(PAPER[0].1),
            },
            Bar {
                series: "direct",
                stat: sd,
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
            &o.common.out.join("fig1"),
            bars,
            (
                var.as_str(),
                "model entry",
                &t.series,
                Some(o.settle + o.window),
            ),
        )?,
        None => report::bar_chart(&o.common.out.join("fig1"), bars.0, bars.1, bars.2)?,
    }
    Ok(())
}
