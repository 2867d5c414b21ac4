//! The replay pages of the wheeled experiment: `replay/trial<NN>_<task>.html`, every setup of
//! that trial side by side on one time axis, from the trial files the run wrote.

use super::csvdata::{read_table, CsvData};
use super::html::{data_block, esc, json_str, push_array, write_page};
use crate::layout;
use master::{Error, Result};
use serde_json::Value as Json;
use std::fmt::Write;
use std::path::Path;

/// The replay's script.
const REPLAY_JS: &str = include_str!("replay.js");
/// What both replays share: the player's controls and their script (`window.GosReplay`).
const PLAYER_HTML: &str = include_str!("player.html");
const PLAYER_JS: &str = include_str!("player.js");

/// The wheeled tasks (as in `experiment::wheeled::TASKS`).
const TASKS: [&str; 3] = layout::TASKS;

/// One written replay page: which trial and task it shows, its setups, its file (relative to
/// the output folder).
#[derive(Clone, Debug)]
pub(super) struct ReplayPage {
    pub trial: usize,
    pub task: String,
    pub setups: Vec<String>,
    pub file: String,
}

/// Decimals kept per column in the embedded copy: positions to 0.1 mm, the rest to 1e-3.
fn digits(column: &str) -> usize {
    match column {
        "x" | "y" | "z" | "heading" => 4,
        c if c.starts_with("orientation[") => 4,
        _ => 3,
    }
}

/// Decimals kept per column of a hand trace: the ball's centre to 1e-4, the rest to 1e-3.
fn hand_digits(column: &str) -> usize {
    if column.starts_with("object_") {
        4
    } else {
        3
    }
}

/// Writes the replay of every trial and task listed in `goals.csv`; returns the pages.
pub(super) fn wheeled_replays(out: &Path) -> Result<Vec<ReplayPage>> {
    let goals = out.join(layout::GOALS_CSV);
    if !goals.is_file() {
        return Ok(Vec::new());
    }
    let (_, rows) = read_table(&goals)?;
    // (trial, setups in the table's order)
    let mut trials: Vec<(usize, Vec<String>)> = Vec::new();
    for row in &rows {
        let (Some(setup), Some(trial)) = (row.first(), row.get(1).and_then(|t| t.parse().ok()))
        else {
            continue;
        };
        match trials.iter_mut().find(|(t, _)| *t == trial) {
            Some((_, s)) => s.push(setup.clone()),
            None => trials.push((trial, vec![setup.clone()])),
        }
    }
    trials.sort_by_key(|(t, _)| *t);
    let mut pages = Vec::new();
    for (trial, setups) in &trials {
        for task in TASKS {
            let file = format!("replay/trial{trial:02}_{task}.html");
            if write_wheeled(out, &out.join(&file), *trial, task, setups)? {
                pages.push(ReplayPage {
                    trial: *trial,
                    task: task.to_string(),
                    setups: setups.clone(),
                    file,
                });
            }
        }
    }
    Ok(pages)
}

/// Writes one replay page; false (and no page) where no setup has the task's CSV.
fn write_wheeled(
    out: &Path,
    page: &Path,
    trial: usize,
    task: &str,
    setups: &[String],
) -> Result<bool> {
    let k = TASKS.iter().position(|t| *t == task).unwrap_or(0);
    let mut data = String::new();
    let _ = write!(
        data,
        "{{\"trial\":{trial},\"task\":{},\"tasks\":[\"normal\",\"obstacle\",\"defective\"],\"runs\":[",
        json_str(task)
    );
    let mut n = 0;
    for setup in setups {
        let csv = layout::wheeled_trace(out, setup, trial, task);
        let record = layout::wheeled_record(out, setup, trial);
        if !csv.is_file() || !record.is_file() {
            continue;
        }
        let text = std::fs::read_to_string(&record).map_err(|e| Error::io(&record, e))?;
        let rec: Json = serde_json::from_str(&text)
            .map_err(|e| Error::system(format!("{}: {e}", record.display())))?;
        let trace = CsvData::read(&csv)?;
        if n > 0 {
            data.push(',');
        }
        n += 1;
        let _ = write!(
            data,
            "{{\"setup\":{},\"seed\":{},\"wheels\":{},\"defect_wheel\":{},\"goals\":{},\"arena\":{},\"obstacles\":{},\"defect\":{},\"rows\":{},\"cols\":{{",
            json_str(setup),
            rec["seed"],
            rec["wheels"],
            rec["defect_wheel"],
            rec["tasks"][k]["goals"],
            rec["arena"],
            task == "obstacle",
            task == "defective",
            trace.rows()
        );
        for (j, (name, col)) in trace.names.iter().zip(&trace.columns).enumerate() {
            if j > 0 {
                data.push(',');
            }
            let _ = write!(data, "{}:", json_str(name));
            push_array(&mut data, col, if j == 0 { 3 } else { digits(name) });
        }
        data.push_str("}}");
    }
    if n == 0 {
        return Ok(false);
    }
    data.push_str("]}");
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p class=\"nav\"><a href=\"../index.html\">← experiment</a> · trial {trial} · {}",
        esc(task)
    );
    for t in TASKS {
        if t != task {
            let _ = write!(
                body,
                " · <a href=\"trial{trial:02}_{t}.html\">{t}</a>",
                t = esc(t)
            );
        }
    }
    body.push_str("</p>\n");
    body.push_str(PLAYER_HTML);
    body.push_str(include_str!("replay.html"));
    body.push_str(&data_block("replay-data", &data));
    write_page(
        page,
        &format!("trial {trial}, {task}: replay"),
        &body,
        &[PLAYER_JS, REPLAY_JS],
    )?;
    Ok(true)
}

/// The hand replay's script.
const HAND_JS: &str = include_str!("hand.js");

/// Writes the replay of every placement trial listed in `placements.csv`
/// (`replay/hand_trial<NN>.html`, both setups side by side); returns the pages.
pub(super) fn hand_replays(out: &Path) -> Result<Vec<ReplayPage>> {
    let table = out.join(layout::PLACEMENTS_CSV);
    if !table.is_file() {
        return Ok(Vec::new());
    }
    let (_, rows) = read_table(&table)?;
    // (trial, its rows: [setup, trial, dropped, placed]) in the table's order
    let mut trials: Vec<(usize, Vec<&[String]>)> = Vec::new();
    for row in &rows {
        let [_, trial, _, _] = row.as_slice() else {
            continue;
        };
        let Ok(trial) = trial.parse::<usize>() else {
            continue;
        };
        match trials.iter_mut().find(|(t, _)| *t == trial) {
            Some((_, s)) => s.push(row),
            None => trials.push((trial, vec![row])),
        }
    }
    trials.sort_by_key(|(t, _)| *t);
    let mut pages = Vec::new();
    for (trial, setups) in &trials {
        let mut data = format!("{{\"trial\":{trial},\"runs\":[");
        let mut names = Vec::new();
        for row in setups {
            let [setup, _, dropped, placed] = row else {
                continue;
            };
            let csv = layout::placement_trace(out, setup, *trial);
            if !csv.is_file() {
                continue;
            }
            let trace = CsvData::read(&csv)?;
            let record = layout::placement_record(out, setup, *trial);
            let text = std::fs::read_to_string(&record).map_err(|e| Error::io(&record, e))?;
            let rec: Json = serde_json::from_str(&text)
                .map_err(|e| Error::system(format!("{}: {e}", record.display())))?;
            if !names.is_empty() {
                data.push(',');
            }
            let _ = write!(
                data,
                "{{\"setup\":{},\"dropped\":{},\"placed\":{},\"geometry\":{},\"rows\":{},\"cols\":{{",
                json_str(setup),
                json_str(dropped),
                json_str(placed),
                rec["geometry"],
                trace.rows()
            );
            for (j, (name, col)) in trace.names.iter().zip(&trace.columns).enumerate() {
                if j > 0 {
                    data.push(',');
                }
                let _ = write!(data, "{}:", json_str(name));
                push_array(&mut data, col, if j == 0 { 3 } else { hand_digits(name) });
            }
            data.push('}');
            // The segments' poses at their own (fewer) rows, in thousandths: the pose CSV's
            // precision, two characters a value shorter than decimals.
            let poses = layout::placement_poses(out, setup, *trial);
            if poses.is_file() {
                let p = CsvData::read(&poses)?;
                data.push_str(",\"poses\":{\"scale\":1000,");
                for (j, (name, col)) in p.names.iter().zip(&p.columns).enumerate() {
                    if j > 0 {
                        data.push(',');
                    }
                    let _ = write!(data, "{}:", json_str(name));
                    if j == 0 {
                        push_array(&mut data, col, 3);
                    } else {
                        let milli: Vec<f64> = col.iter().map(|x| (x * 1e3).round()).collect();
                        push_array(&mut data, &milli, 0);
                    }
                }
                data.push('}');
            }
            data.push('}');
            names.push(setup.clone());
        }
        if names.is_empty() {
            continue;
        }
        data.push_str("]}");
        let file = format!("replay/hand_trial{trial:02}.html");
        let mut body = format!(
            "<p class=\"nav\"><a href=\"../index.html\">← experiment</a> · placement trial {trial}</p>\n"
        );
        body.push_str(PLAYER_HTML);
        body.push_str(include_str!("hand.html"));
        body.push_str(&data_block("replay-data", &data));
        write_page(
            &out.join(&file),
            &format!("hand trial {trial}: replay"),
            &body,
            &[PLAYER_JS, HAND_JS],
        )?;
        pages.push(ReplayPage {
            trial: *trial,
            task: "placement".into(),
            setups: names,
            file,
        });
    }
    Ok(pages)
}
