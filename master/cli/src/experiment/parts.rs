//! Experiments split into trial ranges that run as independent jobs and are merged afterwards.
//!
//! Every experiment output folder is a *part*: `part.json` names the experiment, every setting
//! that decides its numbers (the identity) and the trials it holds; `trials/` holds one JSON
//! record per trial beside the trial CSVs. Merging checks that the parts are of one experiment
//! and hold every trial once, then writes the summary from the records through the same code
//! as a one-process run, so the files are the same byte for byte. What depends on how the work
//! was split (wall time, threads) goes into `run.json`, which is not part of the result.

use super::{CommonOptions, Report};
use crate::layout;
use master::{Error, Result};
use serde_json::{json, Value as Json};
use std::path::{Path, PathBuf};

/// The part file of an experiment output folder.
pub const PART_FILE: &str = "part.json";

/// Parses `A..B` (trials A to B−1).
pub fn parse_range(s: &str) -> Result<(usize, usize)> {
    let bad = || {
        Error::system(format!(
            "--trial-range {s}: expected A..B with A < B (trials A to B-1)"
        ))
    };
    let (a, b) = s.split_once("..").ok_or_else(bad)?;
    let a: usize = a.trim().parse().map_err(|_| bad())?;
    let b: usize = b.trim().parse().map_err(|_| bad())?;
    if a >= b {
        return Err(bad());
    }
    Ok((a, b))
}

/// Writes `part.json`: the experiment's identity and the trials `first..first + trials`.
pub fn write_part(out: &Path, identity: &Json, first: usize, trials: usize) -> Result<()> {
    let v = json!({"identity": identity, "first_trial": first, "trials": trials});
    super::report::write_json(&out.join(PART_FILE), &v)
}

/// Removes a `part.json` left by an earlier run into the same folder.
pub fn remove_part(out: &Path) -> Result<()> {
    let path = out.join(PART_FILE);
    match std::fs::remove_file(&path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(&path, e)),
        _ => Ok(()),
    }
}

/// Writes `run.json`: how this folder was produced (not compared by merges).
pub fn write_run(out: &Path, info: Json) -> Result<()> {
    super::report::write_json(&out.join(layout::RUN_JSON), &info)
}

/// One part found on disk.
#[derive(Debug, Clone)]
pub struct Part {
    pub dir: PathBuf,
    pub identity: Json,
    pub first: usize,
    pub trials: usize,
}

/// Reads a part folder's `part.json`.
pub fn read_part(dir: &Path) -> Result<Part> {
    let path = dir.join(PART_FILE);
    if !path.is_file() {
        return Err(Error::system(format!(
            "{}: no {PART_FILE}: not the output of a finished `master experiment` run",
            dir.display()
        )));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    let v: Json = serde_json::from_str(&text)
        .map_err(|e| Error::system(format!("{}: {e}", path.display())))?;
    let num = |k: &str| {
        v[k].as_u64().map(|x| x as usize).ok_or_else(|| {
            Error::system(format!(
                "{}: \"{k}\" missing or not a count",
                path.display()
            ))
        })
    };
    if !v["identity"].is_object() {
        return Err(Error::system(format!(
            "{}: \"identity\" missing",
            path.display()
        )));
    }
    Ok(Part {
        dir: dir.to_path_buf(),
        identity: v["identity"].clone(),
        first: num("first_trial")?,
        trials: num("trials")?,
    })
}

/// Reads and checks parts for a merge: one experiment with the same settings, every trial of
/// `first..first + trials` exactly once. Returns the identity, the first trial, the count and
/// the parts ordered by their first trial.
pub fn check_parts(dirs: &[PathBuf], out: &Path) -> Result<(Json, usize, usize, Vec<Part>)> {
    if dirs.is_empty() {
        return Err(Error::system("merge: no part folders given"));
    }
    let out_abs = std::fs::canonicalize(out).ok();
    let mut parts = Vec::new();
    for d in dirs {
        if out_abs.is_some() && std::fs::canonicalize(d).ok() == out_abs {
            return Err(Error::system(format!(
                "merge: --out {} is one of the parts",
                out.display()
            )));
        }
        parts.push(read_part(d)?);
    }
    let first = parts[0].clone();
    for p in &parts[1..] {
        if p.identity != first.identity {
            return Err(Error::system(format!(
                "merge: {} and {} are parts of different experiments or settings ({})",
                first.dir.display(),
                p.dir.display(),
                differences(&first.identity, &p.identity)
            )));
        }
    }
    parts.sort_by_key(|p| (p.first, p.trials));
    for w in parts.windows(2) {
        let end = w[0].first + w[0].trials;
        if w[1].first < end {
            return Err(Error::system(format!(
                "merge: trial {} is in both {} and {}",
                w[1].first,
                w[0].dir.display(),
                w[1].dir.display()
            )));
        }
        if w[1].first > end {
            return Err(Error::system(format!(
                "merge: trials {end}..{} are missing (between {} and {})",
                w[1].first,
                w[0].dir.display(),
                w[1].dir.display()
            )));
        }
    }
    let lo = parts[0].first;
    let last = parts.last().unwrap();
    let n = last.first + last.trials - lo;
    Ok((first.identity.clone(), lo, n, parts))
}

/// Which top-level settings differ between two identities (for the error message).
fn differences(a: &Json, b: &Json) -> String {
    let (Some(a), Some(b)) = (a.as_object(), b.as_object()) else {
        return "identity".into();
    };
    let mut keys: Vec<&String> = a.keys().chain(b.keys()).collect();
    keys.sort();
    keys.dedup();
    let diff: Vec<String> = keys
        .into_iter()
        .filter(|k| a.get(*k) != b.get(*k))
        .map(|k| {
            format!(
                "{k}: {} vs {}",
                a.get(k).unwrap_or(&Json::Null),
                b.get(k).unwrap_or(&Json::Null)
            )
        })
        .collect();
    diff.join("; ")
}

/// The part that holds trial `t`.
pub fn part_of(parts: &[Part], t: usize) -> &Part {
    parts
        .iter()
        .find(|p| (p.first..p.first + p.trials).contains(&t))
        .expect("checked parts cover every trial")
}

/// Reads a per-trial JSON record.
pub fn read_record(path: &Path) -> Result<Json> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| Error::system(format!("{}: {e}", path.display())))
}

/// A record read into its serde type; an error names the file and what is wrong in it.
pub fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| Error::system(format!("{}: {e}", path.display())))
}

/// Writes a record of a serde type (as [`super::report::write_json`] writes JSON).
pub fn write_json<T: serde::Serialize>(path: &Path, record: &T) -> Result<()> {
    let v = serde_json::to_value(record)
        .map_err(|e| Error::system(format!("{}: {e}", path.display())))?;
    super::report::write_json(path, &v)
}

/// A number of a record, or an error naming the file and field.
pub fn num(v: &Json, key: &str, path: &Path) -> Result<f64> {
    v[key].as_f64().ok_or_else(|| {
        Error::system(format!(
            "{}: \"{key}\" missing or not a number",
            path.display()
        ))
    })
}

/// Two columns of a trace CSV (the master's CSV: a header of quoted names, `time` first), found
/// by their names, one pair per row.
pub fn read_columns(path: &Path, names: [&str; 2]) -> Result<Vec<(f64, f64)>> {
    let bad = |e: csv::Error| Error::system(format!("{}: {e}", path.display()));
    let mut r = csv::Reader::from_path(path).map_err(bad)?;
    let header = r.headers().map_err(bad)?.clone();
    let index = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Error::system(format!("{}: no column \"{name}\"", path.display())))
    };
    let cols = [index(names[0])?, index(names[1])?];
    let mut out = Vec::new();
    for (i, record) in r.records().enumerate() {
        let record = record.map_err(bad)?;
        let get = |c: usize| -> Result<f64> {
            record
                .get(c)
                .and_then(|f| f.parse::<f64>().ok())
                .ok_or_else(|| {
                    Error::system(format!(
                        "{}:{}: \"{}\" is not a number",
                        path.display(),
                        i + 2,
                        &header[c]
                    ))
                })
        };
        out.push((get(cols[0])?, get(cols[1])?));
    }
    Ok(out)
}

/// A list of strings of a record or an identity, or an error naming the field.
pub fn strings(v: &Json, key: &str) -> Result<Vec<String>> {
    v[key]
        .as_array()
        .and_then(|a| a.iter().map(|x| x.as_str().map(String::from)).collect())
        .ok_or_else(|| Error::system(format!("part.json: \"{key}\" missing or malformed")))
}

/// The end of every merge, once all parts were read: copies the trial files (`(part folder,
/// file name)` under `trials/`) into `c.out`, writes the part file of the whole, the summary
/// (`summarize`) and `run.json`.
pub fn finish_merge(
    parts: &[Part],
    identity: &Json,
    c: &CommonOptions,
    files: &[PathBuf],
    started: std::time::Instant,
    summarize: impl FnOnce() -> Result<Report>,
) -> Result<Report> {
    let dst = layout::trials_dir(&c.out);
    std::fs::create_dir_all(&dst).map_err(|e| Error::io(&dst, e))?;
    for src in files {
        std::fs::copy(src, dst.join(layout::file_name(src))).map_err(|e| Error::io(src, e))?;
    }
    write_part(&c.out, identity, c.first_trial, c.trials)?;
    let report = summarize()?;
    // From the merged folder's files: the same pages as a one-process run's.
    crate::pages::experiment_pages(&c.out)?;
    let from: Vec<String> = parts.iter().map(|p| p.dir.display().to_string()).collect();
    write_run(
        &c.out,
        json!({"merged_from": from, "merge_wall_time_s": started.elapsed().as_secs_f64()}),
    )?;
    Ok(report)
}
