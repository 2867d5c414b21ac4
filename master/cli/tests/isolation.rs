//! Isolated instances (`--isolate`): a crash, a hang or a leak of an FMU in its child process
//! ends the run with one line, the rows of the completed steps and no folder left behind; a
//! single-instance FMU (`canBeInstantiatedOnlyOncePerProcess`, FMI 2.0 section 4.3.1) gets a
//! process per extra instance; and an isolated run gives the same bytes as an in-process one,
//! snapshots (the experiments' task branching) included.

use master::{IsolateOptions, Isolation, SystemBuilder, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};
mod common;

const MASTER: &str = env!("CARGO_BIN_EXE_master");

/// Runs `master` with its temporary folder `tmp` (where FMUs are unpacked).
fn master_in(tmp: &Path, args: &[&str]) -> Output {
    common::child::output(Command::new(MASTER).args(args).env("TMPDIR", tmp))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Nothing left in the temporary folder (no unpacked FMU of the parent or of a child).
fn empty(tmp: &Path) {
    let left: Vec<_> = std::fs::read_dir(tmp)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "left in {}: {left:?}", tmp.display());
}

fn fault_args(status: &str) -> Vec<String> {
    [
        "fault_call=doStep".to_string(),
        format!("fault_status={status}"),
        "fault_time=0.5".to_string(),
        "u=2".to_string(),
    ]
    .into_iter()
    .flat_map(|s| ["--start-value".to_string(), s])
    .collect()
}

/// `simulate Passthrough` to t = 1 with a fault at t = 0.5 (steps of 0.1), with `extra`.
/// `simulate` of the pass-through FMU until `stop`, every variable recorded into `csv`, with
/// the faults of `status`.
fn fault_sim_args(stop: &str, status: &str, csv: &Path) -> Vec<String> {
    let pt = common::passthrough();
    let mut a: Vec<String> = vec![
        "simulate".into(),
        pt.to_string_lossy().into_owned(),
        "--stop-time".into(),
        stop.into(),
        "--step-size".into(),
        "0.1".into(),
        "--record".into(),
        "all".into(),
        "-o".into(),
        csv.to_string_lossy().into_owned(),
    ];
    a.extend(fault_args(status));
    a
}

fn faulty_run(tmp: &Path, status: &str, csv: &Path, extra: &[&str]) -> Output {
    let mut a = fault_sim_args("1", status, csv);
    a.extend(extra.iter().map(|s| s.to_string()));
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    master_in(tmp, &a)
}

/// The CSV of an in-process run of the same FMU and faults, stopped at `stop` (before the
/// fault fires).
fn stopped_at(dir: &Path, stop: &str, status: &str) -> Vec<u8> {
    let csv = dir.join(format!("stopped_{stop}.csv"));
    let tmp = tempfile::tempdir().unwrap();
    let a = fault_sim_args(stop, status, &csv);
    let a: Vec<&str> = a.iter().map(String::as_str).collect();
    let o = master_in(tmp.path(), &a);
    assert!(o.status.success(), "{}", stderr(&o));
    std::fs::read(csv).unwrap()
}

#[test]
fn a_crash_is_one_line_with_its_signal_call_and_time_and_the_rows_before_it() {
    let dir = tempfile::tempdir().unwrap();
    let expected = stopped_at(dir.path(), "0.5", "error");
    for (status, signal) in [("segv", "SIGSEGV"), ("abort", "SIGABRT")] {
        let tmp = tempfile::tempdir().unwrap();
        let csv = dir.path().join(format!("{status}.csv"));
        let o = faulty_run(tmp.path(), status, &csv, &["--isolate", "all"]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert_eq!(
            err.trim_end(),
            format!(
                "error: component Passthrough: the FMU crashed ({signal}) in fmi2DoStep at t = 0.5"
            ),
        );
        assert_eq!(std::fs::read(&csv).unwrap(), expected, "{status}: rows");
        empty(tmp.path());
    }
}

#[test]
fn a_hanging_fmu_is_killed_after_the_timeout_and_the_rows_stay() {
    let dir = tempfile::tempdir().unwrap();
    let expected = stopped_at(dir.path(), "0.5", "error");
    let tmp = tempfile::tempdir().unwrap();
    let csv = dir.path().join("hang.csv");
    let t0 = Instant::now();
    let o = faulty_run(
        tmp.path(),
        "hang",
        &csv,
        &["--isolate", "all", "--timeout", "1"],
    );
    let wall = t0.elapsed();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(124), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: --timeout: stopped"), "{err}");
    // Killed a second after the timeout, before the program's own 2 s grace.
    assert!(wall < Duration::from_millis(2900), "{wall:?}");
    assert_eq!(std::fs::read(&csv).unwrap(), expected);
    empty(tmp.path());
}

#[test]
fn a_leak_beyond_isolate_memory_is_a_crash_naming_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let csv = dir.path().join("leak.csv");
    let o = faulty_run(
        tmp.path(),
        "leak",
        &csv,
        &["--isolate", "all", "--isolate-memory", "256M"],
    );
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.starts_with("error: component Passthrough: the FMU crashed (SIGABRT) in fmi2DoStep")
            && err.contains("at most 256 MiB (--isolate-memory)"),
        "{err}"
    );
    // 64 MiB per step from t = 0.5 on: it fails a few steps later; the rows are those of a
    // run stopped there.
    let got = std::fs::read_to_string(&csv).unwrap();
    let rows = got.lines().count() - 1;
    assert!((6..11).contains(&rows), "{got}");
    let last: f64 = got
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let stop = format!("{last}");
    assert_eq!(got.as_bytes(), stopped_at(dir.path(), &stop, "leak"));
    empty(tmp.path());
}

#[test]
fn a_crash_in_an_experiment_ends_it_with_one_line() {
    let out = tempfile::tempdir().unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let ssp = common::ssp_dir();
    let child = Command::new(MASTER)
        .args([
            "experiment",
            "wheeled",
            "--trials",
            "1",
            "--adapt",
            "5",
            "--learn",
            "10",
            "--task",
            "100000",
            "--setups",
            "framework",
            "--jobs",
            "1",
            "--isolate",
            "plant",
        ])
        .arg("--out")
        .arg(out.path())
        .arg("--systems")
        .arg(&ssp)
        .env("TMPDIR", tmp.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Killed if the test fails before it ends.
    struct Kill(std::process::Child);
    impl Drop for Kill {
        fn drop(&mut self) {
            let _ = self.0.kill();
        }
    }
    let mut child = Kill(child);
    // The plant's process: a child of the master named after its component.
    let parent = child.0.id();
    let deadline = Instant::now() + Duration::from_secs(60);
    let plant = loop {
        assert!(Instant::now() < deadline, "no isolated plant appeared");
        if let Some(p) = isolated_child(parent, "plant") {
            break p;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    // Well inside the run: the trial has stepped for a while.
    std::thread::sleep(Duration::from_millis(300));
    // SIGABRT, not SIGSEGV: Rust's handler for stack overflows ignores a SIGSEGV sent with
    // kill(2) (it re-raises only real faults).
    // SAFETY: a signal to the process this test found.
    assert_eq!(unsafe { libc::kill(plant as i32, libc::SIGABRT) }, 0);
    let deadline = Instant::now() + Duration::from_secs(30);
    let status = loop {
        if let Some(st) = child.0.try_wait().unwrap() {
            break st;
        }
        assert!(
            Instant::now() < deadline,
            "the experiment went on after the crash"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(child.0.stderr.as_mut().unwrap(), &mut err).unwrap();
    assert_eq!(status.code(), Some(1), "{err}");
    let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
    assert_eq!(errors.len(), 1, "{err}");
    assert!(
        errors[0].contains("component plant: the FMU crashed (SIGABRT) in fmi2"),
        "{err}"
    );
    empty(tmp.path());
}

/// The pid of the isolated instance `component` whose parent is `parent`.
fn isolated_child(parent: u32, component: &str) -> Option<u32> {
    for e in std::fs::read_dir("/proc").ok()? {
        let e = e.ok()?;
        let Ok(pid) = e.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        let Ok(cmd) = std::fs::read(e.path().join("cmdline")) else {
            continue;
        };
        let args: Vec<&[u8]> = cmd.split(|&b| b == 0).collect();
        if args.len() >= 7
            && args[1] == master::isolate::CHILD_ARG.as_bytes()
            && args[5] == parent.to_string().as_bytes()
            && args[6] == component.as_bytes()
        {
            return Some(pid);
        }
    }
    None
}

/// `master simulate FILE ARGS -o OUT` in-process and with `--isolate all`: the same bytes.
fn same_bytes_isolated(file: &Path, args: &[&str], dir: &Path) {
    let name = file.file_stem().unwrap().to_string_lossy().into_owned();
    let mut csvs = Vec::new();
    for (k, iso) in [&[][..], &["--isolate", "all"][..]].into_iter().enumerate() {
        let csv = dir.join(format!("{name}_{k}.csv"));
        let mut a: Vec<&str> = vec!["simulate", file.to_str().unwrap(), "-q", "-o"];
        a.push(csv.to_str().unwrap());
        a.extend_from_slice(args);
        a.extend_from_slice(iso);
        let o = common::child::output(Command::new(MASTER).args(&a));
        assert!(o.status.success(), "{name} {iso:?}: {}", stderr(&o));
        csvs.push(std::fs::read(&csv).unwrap());
    }
    assert!(csvs[0] == csvs[1], "{name} {args:?}: isolated run differs");
}

#[test]
fn every_shipped_system_and_fmu_gives_the_same_bytes_isolated() {
    let dir = tempfile::tempdir().unwrap();
    let ws = common::workspace();
    let mut files: Vec<PathBuf> = Vec::new();
    for sub in ["target/ssp", "target/fmu", "target/fmu-test"] {
        let mut v: Vec<PathBuf> = std::fs::read_dir(ws.join(sub))
            .map(|d| d.map(|e| e.unwrap().path()).collect())
            .unwrap_or_default();
        v.sort();
        files.extend(
            v.into_iter()
                .filter(|p| p.extension().is_some_and(|e| e == "ssp" || e == "fmu")),
        );
    }
    assert!(files.len() >= 10, "{files:?}: run `cargo xtask fmus` first");
    for f in &files {
        let system = f.extension().is_some_and(|e| e == "ssp");
        let args: &[&str] = if system {
            &["--stop-time", "3"]
        } else {
            &["--stop-time", "1", "--record", "all"]
        };
        same_bytes_isolated(f, args, dir.path());
    }
}

#[test]
fn the_conformance_cases_give_the_same_bytes_isolated() {
    let dir = tempfile::tempdir().unwrap();
    let pt = common::passthrough();
    // Discard + fmi2Terminated ends the run (FMI 2.0, 4.2.3), and the row at the FMU's last
    // successful time.
    same_bytes_isolated(
        &pt,
        &[
            "--stop-time",
            "1",
            "--record",
            "y,steps",
            "--start-value",
            "fault_call=doStep",
            "--start-value",
            "fault_status=terminate",
            "--start-value",
            "fault_time=0.5",
            "--start-value",
            "u=2",
        ],
        dir.path(),
    );
    // noSetFMUStatePriorToCurrentPoint as in-process (4.2.2).
    same_bytes_isolated(
        &pt,
        &[
            "--stop-time",
            "1",
            "--record",
            "steps,time",
            "--start-value",
            "commit_when_told=true",
        ],
        dir.path(),
    );
    // The tolerance of fmi2SetupExperiment (4.2.1), given and not.
    let decay = common::test_fmu("Decay");
    same_bytes_isolated(&decay, &["--record", "x,tolerance"], dir.path());
    same_bytes_isolated(
        &decay,
        &["--record", "x,tolerance", "--tolerance", "1e-4"],
        dir.path(),
    );
}

/// Every file under `dir` but run.json (wall times), relative path → bytes.
fn tree(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.file_name().is_some_and(|n| n != "run.json") {
                out.push((
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                ));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn an_experiment_with_task_branching_gives_the_same_files_isolated() {
    let ssp = common::ssp_dir();
    let mut trees = Vec::new();
    for iso in [&[][..], &["--isolate", "all"][..]] {
        let out = tempfile::tempdir().unwrap();
        let o = common::child::output(
            Command::new(MASTER)
                .args(["experiment", "wheeled", "--trials", "2", "--jobs", "2"])
                .args(common::SHORT)
                .args(iso)
                .arg("--out")
                .arg(out.path())
                .arg("--systems")
                .arg(&ssp),
        );
        assert!(o.status.success(), "{iso:?}: {}", stderr(&o));
        trees.push(tree(out.path()));
    }
    assert_eq!(trees[0].len(), trees[1].len());
    for (a, b) in trees[0].iter().zip(&trees[1]) {
        assert_eq!(a.0, b.0);
        assert!(a.1 == b.1, "{} differs isolated", a.0.display());
    }
}

/// Two instances of `Single` stepped 3 times: each one's `n` after every step.
fn two_singles(isolation: Isolation) -> Vec<[i128; 2]> {
    let fmu = master::Fmu::load(&common::test_fmu("Single")).unwrap();
    assert!(
        fmu.md
            .co_simulation
            .can_be_instantiated_only_once_per_process
    );
    let mut b = SystemBuilder::new();
    b.component("a", fmu.clone())
        .component("b", fmu)
        .step_size(0.1)
        .isolate(IsolateOptions {
            isolation,
            executable: Some(PathBuf::from(MASTER)),
            ..Default::default()
        });
    let mut sys = b.build().unwrap();
    let (ra, rb) = (sys.var("a.n").unwrap(), sys.var("b.n").unwrap());
    let mut out = Vec::new();
    for _ in 0..3 {
        sys.step().unwrap();
        let n = |v: Value| match v {
            Value::Integer(n) => n,
            v => panic!("{v:?}"),
        };
        out.push([n(sys.get(ra).unwrap()), n(sys.get(rb).unwrap())]);
    }
    out
}

#[test]
fn a_single_instance_fmu_shares_its_global_in_one_process_and_not_isolated() {
    // One process, the automatic isolation switched off: both instances count into the
    // same global (what canBeInstantiatedOnlyOncePerProcess warns about).
    let shared = two_singles(Isolation::Off);
    assert_eq!(shared, [[1, 2], [3, 4], [5, 6]]);
    // By default the second instance gets a process of its own; or both do (`all`).
    for iso in [Isolation::None, Isolation::All] {
        assert_eq!(
            two_singles(iso.clone()),
            [[1, 1], [2, 2], [3, 3]],
            "{iso:?}"
        );
    }
}

/// `--isolate-exe` and `--isolate-spin-us`, and the environment variables the program maps
/// onto them: a missing program is one error line naming it; a spin of 0 or 500 µs gives the
/// same bytes as the default.
#[test]
fn the_isolation_program_and_spin_come_from_options_or_the_environment() {
    let dir = tempfile::tempdir().unwrap();
    let pt = common::passthrough();
    let pt = pt.to_str().unwrap();
    let run = |extra: &[&str], env: &[(&str, &str)], out: &str| {
        let csv = dir.path().join(out);
        let mut c = Command::new(MASTER);
        c.args([
            "simulate",
            pt,
            "-q",
            "--stop-time",
            "1",
            "--isolate",
            "all",
            "-o",
        ])
        .arg(&csv)
        .args(extra)
        .env_remove("GOS_FMI_ISOLATE_EXE")
        .env_remove("GOS_FMI_ISOLATE_SPIN_US");
        for (k, v) in env {
            c.env(k, v);
        }
        let o = common::child::output(&mut c);
        (o, csv)
    };
    for (extra, env) in [
        (&["--isolate-exe", "/nonexistent/serve"][..], &[][..]),
        (
            &[][..],
            &[("GOS_FMI_ISOLATE_EXE", "/nonexistent/serve")][..],
        ),
    ] {
        let (o, _) = run(extra, env, "missing.csv");
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{err}");
        assert!(
            err.contains("cannot start /nonexistent/serve for the isolated instance"),
            "{err}"
        );
    }
    let (o, default) = run(&[], &[], "default.csv");
    assert!(o.status.success(), "{}", stderr(&o));
    let default = std::fs::read(default).unwrap();
    for (extra, env, name) in [
        (&["--isolate-spin-us", "0"][..], &[][..], "spin0.csv"),
        (
            &[][..],
            &[("GOS_FMI_ISOLATE_SPIN_US", "500")][..],
            "spin500.csv",
        ),
        (&["--isolate-exe", MASTER][..], &[][..], "exe.csv"),
    ] {
        let (o, csv) = run(extra, env, name);
        assert!(o.status.success(), "{extra:?} {env:?}: {}", stderr(&o));
        assert!(std::fs::read(csv).unwrap() == default, "{extra:?} {env:?}");
    }
    let (o, _) = run(&["--isolate-spin-us", "soon"], &[], "bad.csv");
    assert_eq!(o.status.code(), Some(2), "clap's usage error");
    assert!(stderr(&o).contains("--isolate-spin-us"), "{}", stderr(&o));
}
