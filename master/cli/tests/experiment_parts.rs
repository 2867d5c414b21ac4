//! Trials as independent jobs: `master experiment ... --trial-range A..B` parts merged by
//! `master experiment merge` are byte for byte the files of one run of the same trials, and
//! `master sweep` points are the separate experiments. Bad parts and sweep inputs get one line
//! and exit status 1. Shortened protocol (the CLI's --adapt/--learn/--task) to keep it fast.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
mod common;

use common::SHORT;

fn master(args: &[&str]) -> Output {
    common::child::output(
        Command::new(env!("CARGO_BIN_EXE_master"))
            .args(args)
            .arg("--systems")
            .arg(common::ssp_dir()),
    )
}

fn master_plain(args: &[&str]) -> Output {
    common::child::output(Command::new(env!("CARGO_BIN_EXE_master")).args(args))
}

fn ok(o: &Output) {
    assert!(
        o.status.success(),
        "exit {:?}: {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
}

/// One error line and exit status 1.
fn fails_with(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains(needle), "expected {needle:?} in {err}");
}

/// Every file under `dir` (relative path → bytes), `run.json` aside: it is where the wall time
/// and the way the work was split go.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().unwrap() != "run.json" {
                out.insert(
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Runs `experiment` once per (trial range, jobs) into `t/part<range>`, in the order given, and
/// merges the parts into `t/merged`; returns the part folders and the merged one.
fn run_parts_and_merge(
    t: &Path,
    experiment: &str,
    parts: &[(&str, &str)],
    extra: &[&str],
) -> (Vec<PathBuf>, PathBuf) {
    let mut dirs = Vec::new();
    for &(r, jobs) in parts {
        let p = t.join(format!("part{r}"));
        let mut a: Vec<&str> = vec!["experiment", experiment, "--trial-range", r, "--jobs", jobs];
        a.extend(extra);
        a.extend(["--out", s(&p)]);
        ok(&master(&a));
        dirs.push(p);
    }
    let merged = t.join("merged");
    let mut m: Vec<&str> = vec!["experiment", "merge"];
    m.extend(dirs.iter().map(|p| s(p)));
    m.extend(["--out", s(&merged)]);
    ok(&master_plain(&m));
    (dirs, merged)
}

#[test]
fn three_parts_merge_into_the_one_process_run_byte_for_byte() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let whole = t.join("whole");
    let mut a: Vec<&str> = vec!["experiment", "wheeled", "--trials", "6", "--jobs", "2"];
    a.extend(SHORT);
    a.extend(["--out", s(&whole)]);
    ok(&master(&a));
    // Parts in another order than the trials, with another thread count: neither may matter.
    let (parts, merged) = run_parts_and_merge(
        t,
        "wheeled",
        &[("4..6", "1"), ("0..2", "2"), ("2..4", "1")],
        &SHORT,
    );

    let (fw, fm) = (files(&whole), files(&merged));
    for name in [
        "summary.json",
        "summary.md",
        "goals.csv",
        "fig2.svg",
        "fig2.png",
        "fig3_framework_obstacle.png",
        "trials/framework_trial05.json",
        "trials/direct_trial03_defective.csv",
        "index.html",
        "replay/trial05_obstacle.html",
    ] {
        assert!(fw.contains_key(Path::new(name)), "{name} missing");
    }
    assert_eq!(
        fw.keys().collect::<Vec<_>>(),
        fm.keys().collect::<Vec<_>>(),
        "the same files"
    );
    for (name, bytes) in &fw {
        assert!(fm[name] == *bytes, "{} differs", name.display());
    }
    // The summary is of all six trials; nothing in it depends on how they were run.
    let summary = String::from_utf8(fw[Path::new("summary.json")].clone()).unwrap();
    assert!(summary.contains("\"trials\": 6") && !summary.contains("wall"));
    assert!(std::fs::read_to_string(whole.join("run.json"))
        .unwrap()
        .contains("wall_time_s"));

    // A part's summary names its range.
    let p = std::fs::read_to_string(parts[0].join("summary.md")).unwrap();
    assert!(p.contains("2 trials per setup (trials 4..6)"), "{p}");

    // Missing and duplicated trials, and parts of different settings.
    let out = t.join("bad");
    fails_with(
        &master_plain(&[
            "experiment",
            "merge",
            s(&parts[1]),
            s(&parts[0]),
            "--out",
            s(&out),
        ]),
        "trials 2..4 are missing",
    );
    fails_with(
        &master_plain(&[
            "experiment",
            "merge",
            s(&parts[1]),
            s(&merged),
            "--out",
            s(&out),
        ]),
        "is in both",
    );
    let other = t.join("other_seed");
    let mut a: Vec<&str> = vec![
        "experiment",
        "wheeled",
        "--trial-range",
        "2..4",
        "--seed",
        "7",
    ];
    a.extend(SHORT);
    a.extend(["--out", s(&other)]);
    ok(&master(&a));
    fails_with(
        &master_plain(&[
            "experiment",
            "merge",
            s(&parts[1]),
            s(&other),
            "--out",
            s(&out),
        ]),
        "seed: 1 vs 7",
    );
    fails_with(
        &master_plain(&[
            "experiment",
            "merge",
            s(&t.join("nowhere")),
            "--out",
            s(&out),
        ]),
        "part.json",
    );
    assert!(!out.exists(), "a failed merge writes nothing");
    fails_with(
        &master(&["experiment", "wheeled", "--trial-range", "3..3"]),
        "--trial-range 3..3",
    );
}

#[test]
fn sweep_points_are_the_separate_experiments() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let sweep = t.join("sweep");
    let mut a: Vec<&str> = vec![
        "sweep",
        "wheeled",
        "--vary",
        "plant.obstacle_size=1,2",
        "--trials",
        "2",
        "--setups",
        "framework",
    ];
    a.extend(&SHORT[..6]);
    a.extend(["--out", s(&sweep)]);
    ok(&master(&a));
    let csv = std::fs::read_to_string(sweep.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "\"point\",\"plant.obstacle_size\",\"setup\",\"task\",\"trials\",\"mean\",\"std\",\"sem\",\"per_trial\""
    );
    assert_eq!(lines.len(), 1 + 2 * 3);
    for (k, size) in ["1", "2"].iter().enumerate() {
        let single = t.join(format!("single{k}"));
        let set = format!("plant.obstacle_size={size}");
        let mut e: Vec<&str> = vec!["experiment", "wheeled", "--trials", "2", "--set", &set];
        e.extend(&SHORT[..6]);
        e.extend(["--setups", "framework", "--out", s(&single)]);
        ok(&master(&e));
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(single.join("summary.json")).unwrap())
                .unwrap();
        for (ti, task) in ["normal", "obstacle", "defective"].iter().enumerate() {
            let r = &summary["results"]["framework"][task];
            let row: Vec<&str> = lines[1 + 3 * k + ti].split(',').collect();
            assert_eq!(
                row[..4],
                [&k.to_string(), &format!("\"{size}\""), "framework", task]
            );
            assert_eq!(row[5].parse::<f64>().unwrap(), r["mean"].as_f64().unwrap());
            assert_eq!(row[7].parse::<f64>().unwrap(), r["sem"].as_f64().unwrap());
        }
        // The point's folder is that experiment, file for file.
        assert_eq!(
            files(&single),
            files(&sweep.join(format!("point{k:02}"))),
            "point {k}"
        );
    }
    assert!(sweep.join("sweep.png").is_file() && sweep.join("sweep.md").is_file());

    // Bad input: one line, exit status 1, before anything runs.
    let bad = t.join("bad");
    for (vary, needle) in [
        ("plant.obstacle_sise=1,2", "obstacle_sise"),
        ("plnt.obstacle_size=1", "no component \"plnt\""),
        ("plant.obstacle_size=", "empty value list"),
        ("plant.obstacle_size=1,banana", "banana"),
    ] {
        fails_with(
            &master(&["sweep", "wheeled", "--vary", vary, "--out", s(&bad)]),
            needle,
        );
    }
    assert!(!bad.exists());
}

#[test]
fn hand_parts_merge_into_the_one_process_run_byte_for_byte() {
    // The transparency runs belong to trials 0..3, so the first two parts hold them.
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let short = ["--settle", "5", "--objects", "1", "--window", "3"];
    let whole = t.join("whole");
    let mut a = vec!["experiment", "hand", "--trials", "4", "--jobs", "1"];
    a.extend(short);
    a.extend(["--out", s(&whole)]);
    ok(&master(&a));
    let (_, merged) = run_parts_and_merge(
        t,
        "hand",
        &[("3..4", "1"), ("0..1", "1"), ("1..3", "1")],
        &short,
    );
    let (fw, fm) = (files(&whole), files(&merged));
    assert!(fw.contains_key(Path::new("transparency_trial02.csv")));
    assert!(fw.contains_key(Path::new("fig1.png")));
    assert!(fw.contains_key(Path::new("index.html")));
    assert!(fw.contains_key(Path::new("trials/placement_direct_trial02.csv")));
    assert!(fw.contains_key(Path::new("replay/hand_trial03.html")));
    assert_eq!(fw, fm);
}

/// `--plan`'s `job_args`: the arguments after `experiment`/`sweep` without the options a trial
/// job sets itself, whichever way their values are written (`--out X`, `--out=X`), and with
/// every other option and its value kept, so that a runner needs no list of the master's options.
#[test]
fn plan_gives_the_job_arguments_without_the_jobs_own_options() {
    let plan = |args: &[&str]| -> serde_json::Value {
        let o = master(args);
        ok(&o);
        serde_json::from_slice(&o.stdout).unwrap()
    };
    let p = plan(&[
        "experiment",
        "wheeled",
        "--trials",
        "3",
        "--out=/tmp/plan-out",
        "--jobs",
        "2",
        "--set",
        "plant.noise=0.01",
        "--isolate",
        "all",
        "--adapt",
        "5",
        "--plan",
    ]);
    assert_eq!(
        p["job_args"],
        serde_json::json!([
            "wheeled",
            "--set",
            "plant.noise=0.01",
            "--isolate",
            "all",
            "--adapt",
            "5"
        ])
    );
    assert_eq!(p["trials"], 3);
    let p = plan(&[
        "sweep",
        "hand",
        "--vary",
        "ctrl.eps=0.1,0.2",
        "--point",
        "1",
        "--trial-range",
        "0..2",
        "--objects",
        "4",
        "--plan",
    ]);
    assert_eq!(
        p["job_args"],
        serde_json::json!(["hand", "--vary", "ctrl.eps=0.1,0.2", "--objects", "4"])
    );
}
