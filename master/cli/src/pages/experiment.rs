//! `index.html` of an experiment's or a sweep's output folder.

use super::csvdata::read_table;
use super::html::{data_block, esc, write_page};
use super::replay;
use crate::layout;
use master::{Error, Result};
use serde_json::Value as Json;
use std::fmt::Write;
use std::path::Path;

/// The index page's script: sorting nothing, only the summary's JSON for whoever reads it.
const SUMMARY_ID: &str = "summary-data";

/// Writes `index.html` (and, for the wheeled experiment, the replays under `replay/`; for the
/// hand, the signal viewer of each transparency run there) from the files of the output folder
/// `out`: `summary.json`, the per-trial table (`goals.csv` or `placements.csv`), the figures
/// (`*.png`) and the trial files under `trials/`. Does nothing where there is no `summary.json`.
pub fn experiment_pages(out: &Path) -> Result<()> {
    let path = out.join(layout::SUMMARY_JSON);
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Ok(());
    };
    let summary: Json = serde_json::from_str(&text)
        .map_err(|e| Error::system(format!("{}: {e}", path.display())))?;
    let experiment = summary["experiment"].as_str().unwrap_or("experiment");
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<h1>{} experiment</h1>\n<p class=\"note\">The summary of <code>summary.json</code>, \
         the figures, the settings, and every trial with a link to its replay.</p>",
        esc(experiment)
    );
    summary_table(&mut body, &summary);
    figures(&mut body, out)?;
    settings(&mut body, &summary);
    match experiment {
        "wheeled" => {
            let replays = replay::wheeled_replays(out)?;
            trial_table(
                &mut body,
                &out.join(layout::GOALS_CSV),
                "goals",
                |row, col| {
                    let setup = row.first()?;
                    let trial: usize = row.get(1)?.parse().ok()?;
                    let task = col;
                    replays
                        .iter()
                        .find(|r| r.trial == trial && r.task == task && r.setups.contains(setup))
                        .map(|r| r.file.clone())
                },
            )?;
        }
        _ => {
            let replays = replay::hand_replays(out)?;
            trial_table(
                &mut body,
                &out.join(layout::PLACEMENTS_CSV),
                "placements",
                |row, col| {
                    let setup = row.first()?;
                    let trial: usize = row.get(1)?.parse().ok()?;
                    (col == "placed")
                        .then(|| {
                            replays
                                .iter()
                                .find(|r| r.trial == trial && r.setups.contains(setup))
                                .map(|r| r.file.clone())
                        })
                        .flatten()
                },
            )?;
            transparency_pages(&mut body, out)?;
        }
    }
    body.push_str(&data_block(SUMMARY_ID, &summary.to_string()));
    write_page(
        &out.join("index.html"),
        &format!("{experiment} experiment"),
        &body,
        &[],
    )
}

/// The columns of a setup's results that are statistics (objects with a `mean`), in the
/// protocol's order where it is known.
fn stat_columns(results: &serde_json::Map<String, Json>) -> Vec<String> {
    let mut cols: Vec<String> = Vec::new();
    for v in results.values() {
        if let Some(m) = v.as_object() {
            for (k, x) in m {
                if x.get("mean").is_some() && !cols.contains(k) {
                    cols.push(k.clone());
                }
            }
        }
    }
    let order: Vec<&str> = layout::TASKS.into_iter().chain(["placed"]).collect();
    cols.sort_by_key(|c| order.iter().position(|o| o == c).unwrap_or(order.len()));
    cols
}

/// A number as the table shows it: two decimals.
fn fmt2(x: Option<f64>) -> String {
    x.map_or("–".to_string(), |v| format!("{v:.2}"))
}

/// The summary table: one row per setup, one cell per statistic (mean ± std, standard error),
/// each cell carrying its numbers as data attributes (the browser test compares them with
/// `summary.json`), then the paper's value where it has one.
fn summary_table(body: &mut String, summary: &Json) {
    let Some(results) = summary["results"].as_object() else {
        return;
    };
    let cols = stat_columns(results);
    let paper = &summary["paper"];
    body.push_str("<h2>Summary</h2>\n<table id=\"summary\">\n<thead><tr><th>setup</th>");
    for c in &cols {
        let _ = write!(body, "<th>{}</th>", esc(c));
    }
    for c in &cols {
        let _ = write!(body, "<th>paper {}</th>", esc(c));
    }
    body.push_str("<th>trials</th></tr></thead>\n<tbody>\n");
    for (setup, r) in results {
        let _ = write!(
            body,
            "<tr data-setup=\"{}\"><td>{}</td>",
            esc(setup),
            esc(setup)
        );
        for c in &cols {
            let s = &r[c.as_str()];
            let (mean, std, sem) = (s["mean"].as_f64(), s["std"].as_f64(), s["sem"].as_f64());
            let attr = |x: Option<f64>| x.map_or("".to_string(), |v| v.to_string());
            let _ = write!(
                body,
                "<td class=\"stat\" data-col=\"{}\" data-mean=\"{}\" data-std=\"{}\" data-sem=\"{}\">{} ± {} ({})</td>",
                esc(c),
                attr(mean),
                attr(std),
                attr(sem),
                fmt2(mean),
                fmt2(std),
                fmt2(sem)
            );
        }
        for c in &cols {
            let p = paper[setup.as_str()][c.as_str()].as_f64();
            let _ = write!(
                body,
                "<td class=\"paper\" data-col=\"{}\">{}</td>",
                esc(c),
                p.map_or("–".to_string(), |v| v.to_string())
            );
        }
        let n = r["trials"]
            .as_u64()
            .or_else(|| summary["trials"].as_u64())
            .map_or(String::new(), |n| n.to_string());
        let _ = writeln!(body, "<td class=\"trials\">{n}</td></tr>");
    }
    body.push_str("</tbody></table>\n<p class=\"note\">mean ± std (standard error); the paper's means beside.</p>\n");
}

/// Every `*.png` of the folder, by name.
fn figures(body: &mut String, out: &Path) -> Result<()> {
    let mut names: Vec<String> = std::fs::read_dir(out)
        .map_err(|e| Error::io(out, e))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    names.sort();
    if names.is_empty() {
        return Ok(());
    }
    body.push_str("<h2>Figures</h2>\n<div class=\"figures\">\n");
    for n in &names {
        let _ = writeln!(
            body,
            "<figure><a href=\"{n}\"><img src=\"{n}\" alt=\"{n}\"></a><figcaption>{n}</figcaption></figure>",
            n = esc(n)
        );
    }
    body.push_str("</div>\n");
    Ok(())
}

/// The run's settings: every entry of `summary.json` but the results (seed, trials, the
/// protocol, the `--set`s).
fn settings(body: &mut String, summary: &Json) {
    let Some(m) = summary.as_object() else {
        return;
    };
    body.push_str("<h2>Settings</h2>\n<table id=\"settings\">\n");
    let mut row = |k: &str, v: &Json| {
        let text = match v {
            Json::String(s) => s.clone(),
            Json::Array(a) if a.is_empty() => "none".to_string(),
            Json::Array(a) => a
                .iter()
                .map(|x| x.as_str().map_or(x.to_string(), String::from))
                .collect::<Vec<_>>()
                .join(" "),
            other => other.to_string(),
        };
        let _ = writeln!(
            body,
            "<tr data-key=\"{k}\"><th>{k}</th><td>{}</td></tr>",
            esc(&text),
            k = esc(k)
        );
    };
    for (k, v) in m {
        match k.as_str() {
            "results" | "paper" | "transparency" => {}
            _ => match v.as_object() {
                Some(inner) => {
                    for (k2, v2) in inner {
                        row(&format!("{k}.{k2}"), v2);
                    }
                }
                None if k == "overrides" => row("--set", v),
                None => row(k, v),
            },
        }
    }
    body.push_str("</table>\n");
}

/// The per-trial table of `csv` (one row per setup and trial), a cell linking to a replay
/// where `link(row, column)` names one.
fn trial_table(
    body: &mut String,
    csv: &Path,
    id: &str,
    link: impl Fn(&[String], &str) -> Option<String>,
) -> Result<()> {
    if !csv.is_file() {
        return Ok(());
    }
    let (header, rows) = read_table(csv)?;
    let name = csv.file_name().map(|n| n.to_string_lossy().into_owned());
    let linked = rows.iter().any(|row| {
        row.iter()
            .enumerate()
            .any(|(j, _)| link(row, header.get(j).map_or("", String::as_str)).is_some())
    });
    let _ = writeln!(
        body,
        "<h2>Trials</h2>\n<p class=\"note\">The rows of <code>{}</code>{}</p>",
        esc(&name.unwrap_or_default()),
        if linked {
            "; a number links to the replay of that trial and task (every setup of the trial \
             side by side)."
        } else {
            "."
        }
    );
    let _ = write!(
        body,
        "<table id=\"trials\" data-source=\"{id}\">\n<thead><tr>"
    );
    for h in &header {
        let _ = write!(body, "<th>{}</th>", esc(h));
    }
    body.push_str("</tr></thead>\n<tbody>\n");
    for row in &rows {
        body.push_str("<tr>");
        for (j, cell) in row.iter().enumerate() {
            let col = header.get(j).map_or("", String::as_str);
            match link(row, col) {
                Some(href) => {
                    let _ = write!(
                        body,
                        "<td><a class=\"replay\" href=\"{}\">{}</a></td>",
                        esc(&href),
                        esc(cell)
                    );
                }
                None => {
                    let _ = write!(body, "<td>{}</td>", esc(cell));
                }
            }
        }
        body.push_str("</tr>\n");
    }
    body.push_str("</tbody></table>\n");
    Ok(())
}

/// The hand's transparency runs (`transparency_trial<NN>.csv`: the controller's model entry
/// around the switch) as signal-viewer pages `replay/transparency_trial<NN>.html`, listed on
/// the index.
fn transparency_pages(body: &mut String, out: &Path) -> Result<()> {
    let mut names: Vec<String> = std::fs::read_dir(out)
        .map_err(|e| Error::io(out, e))?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("transparency_trial") && n.ends_with(".csv"))
        .collect();
    names.sort();
    if names.is_empty() {
        return Ok(());
    }
    body.push_str(
        "<h2>Transparency runs</h2>\n<p class=\"note\">The controller's model entry before and \
         after the framework is switched on, in the signal viewer.</p>\n<ul id=\"transparency\">\n",
    );
    for n in &names {
        let page = format!("replay/{}.html", n.trim_end_matches(".csv"));
        super::report_csvs(&[out.join(n)], &out.join(&page))?;
        let _ = writeln!(body, "<li><a href=\"{}\">{}</a></li>", esc(&page), esc(n));
    }
    body.push_str("</ul>\n");
    Ok(())
}

/// Writes the sweep folder's `index.html`: the table of `sweep.csv`, the sweep's figure, and a
/// link to every point's own page.
pub fn sweep_page(out: &Path) -> Result<()> {
    let mut body = String::from(
        "<h1>Sweep</h1>\n<p class=\"note\">Every point is a whole experiment with the same \
         seeds; its page has its trials and replays.</p>\n",
    );
    let csv = out.join(layout::SWEEP_CSV);
    if csv.is_file() {
        let (header, rows) = read_table(&csv)?;
        body.push_str("<h2>Points</h2>\n<table id=\"sweep\">\n<thead><tr><th>page</th>");
        for h in &header {
            let _ = write!(body, "<th>{}</th>", esc(h));
        }
        body.push_str("</tr></thead>\n<tbody>\n");
        for row in &rows {
            // The first column is the point k, whose experiment is in point<kk>/ (sweep.rs).
            let k: usize = row.first().and_then(|c| c.parse().ok()).unwrap_or(0);
            let dir = format!("point{k:02}");
            let link = if out.join(&dir).join("index.html").is_file() {
                format!("<a href=\"{dir}/index.html\">{dir}</a>")
            } else {
                dir
            };
            let _ = write!(body, "<tr><td>{link}</td>");
            for c in row {
                let _ = write!(body, "<td>{}</td>", esc(c));
            }
            body.push_str("</tr>\n");
        }
        body.push_str("</tbody></table>\n");
    }
    figures(&mut body, out)?;
    write_page(&out.join("index.html"), "sweep", &body, &[])
}
