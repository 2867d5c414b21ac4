//! SIGINT/SIGTERM during `master simulate` and `master experiment`: a clean stop with every
//! completed row kept (valid CSV), finished trials written, and a second signal exits at once;
//! after SIGKILL the rows the writer thread wrote before it are whole.

mod common;

use common::ssp_dir;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn signal(child: &Child, sig: &str) {
    let ok =
        common::child::status(Command::new("kill").args([sig, &child.id().to_string()])).success();
    assert!(ok, "kill {sig} failed");
}

fn wait(child: &mut Child, limit: Duration) -> std::process::ExitStatus {
    let t0 = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        assert!(
            t0.elapsed() < limit,
            "the master did not stop within {limit:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Waits until the result file has at least `rows` lines (the run is under way).
fn wait_for_rows(path: &std::path::Path, rows: usize) {
    let t0 = Instant::now();
    while std::fs::read_to_string(path)
        .map(|s| s.lines().count())
        .unwrap_or(0)
        < rows
    {
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "no rows appeared in {}",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn simulate(out: &std::path::Path) -> Child {
    Command::new(env!("CARGO_BIN_EXE_master"))
        .arg("simulate")
        .arg(ssp_dir().join("wheeled_direct.ssp"))
        .args([
            "--stop-time",
            "100000",
            "--record",
            "plant.x,plant.y,plant.goals_reached",
            "--output",
        ])
        .arg(out)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// `master simulate` of the test FMU whose doStep at t = 1 stalls for 30 s (fault injection),
/// recording y and steps to `out`; `extra` goes before the output option.
fn stalling_run(out: &std::path::Path, extra: &[&str]) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_master"));
    c.arg("simulate")
        .arg(common::passthrough())
        .args(["--stop-time", "10", "--record", "y,steps"])
        .args(extra)
        .args(["--start-value", "fault_call=doStep"])
        .args(["--start-value", "fault_status=stall"])
        .args(["--start-value", "fault_time=1"])
        .arg("--output")
        .arg(out);
    c
}

fn check_csv(path: &std::path::Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "\"time\",\"plant.x\",\"plant.y\",\"plant.goals_reached\""
    );
    let mut n = 0;
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 4, "a partial row: {line:?}");
        for c in cells {
            c.parse::<f64>()
                .unwrap_or_else(|_| panic!("not a number: {c:?} in {line:?}"));
        }
        n += 1;
    }
    assert!(text.ends_with('\n'), "the last row is not complete");
    n
}

#[test]
fn sigint_stops_simulate_and_keeps_every_completed_row() {
    for sig in ["-INT", "-TERM"] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r.csv");
        let mut child = simulate(&out);
        wait_for_rows(&out, 50);
        signal(&child, sig);
        let status = wait(&mut child, Duration::from_secs(20));
        assert_eq!(status.code(), Some(130), "{sig}");
        let mut err = String::new();
        std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
        assert!(err.contains("interrupted at t ="), "{err}");
        assert!(check_csv(&out) >= 49);
    }
}

/// A second signal exits at once, without waiting for the step in progress: the test FMU's
/// doStep at t = 1 stalls for 30 s (fault injection). The first signal asks for a clean stop,
/// which has to wait for that step (the master is still running 0.5 s later); the second one
/// exits with 130 at once, the rows before the stalled step intact.
#[test]
fn second_signal_exits_at_once_without_waiting_for_the_step() {
    for second in ["-INT", "-TERM"] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("r.csv");
        let mut child = stalling_run(&out, &[])
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Header and the rows of t = 0 .. 1: the step from t = 1 is now stalled.
        wait_for_rows(&out, 12);
        signal(&child, "-INT");
        std::thread::sleep(Duration::from_millis(500));
        assert!(
            child.try_wait().unwrap().is_none(),
            "the first signal did not wait for the step in progress"
        );
        signal(&child, second);
        let status = wait(&mut child, Duration::from_secs(10));
        assert_eq!(status.code(), Some(130), "{second}");
        let mut err = String::new();
        std::io::Read::read_to_string(child.stderr.as_mut().unwrap(), &mut err).unwrap();
        assert!(err.contains("second interrupt: exiting now"), "{err}");
        assert!(!err.contains("interrupted at t ="), "a clean stop: {err}");
        let text = std::fs::read_to_string(&out).unwrap();
        let rows: Vec<&str> = text.lines().skip(1).collect();
        assert_eq!(rows.len(), 11, "{text}");
        assert!(
            rows[10].starts_with("1,") || rows[10].starts_with("1.0"),
            "{text}"
        );
        assert!(text.ends_with('\n'));
    }
}

#[test]
fn interrupted_experiment_writes_the_finished_trials() {
    let dir = tempfile::tempdir().unwrap();
    // One worker: trials run one after the other, so trial 1's first file means trial 0 is done.
    let mut child = Command::new(env!("CARGO_BIN_EXE_master"))
        .args([
            "experiment",
            "wheeled",
            "--trials",
            "3",
            "--jobs",
            "1",
            "--setups",
            "direct",
            "--out",
        ])
        .arg(dir.path())
        .arg("--systems")
        .arg(ssp_dir())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = dir.path().join("trials/direct_trial01_normal.csv");
    let t0 = Instant::now();
    while !started.is_file() {
        assert!(
            t0.elapsed() < Duration::from_secs(120),
            "trial 1 never started"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    signal(&child, "-INT");
    let status = wait(&mut child, Duration::from_secs(30));
    assert_eq!(status.code(), Some(130));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["results"]["direct"]["trials"], 1, "{summary}");
    assert_eq!(
        summary["results"]["direct"]["normal"]["per_trial"]
            .as_array()
            .unwrap()
            .len(),
        1
    );
    assert!(dir.path().join("goals.csv").is_file());
}

/// `--timeout`: after that much wall time the run stops as on SIGINT, every completed row kept,
/// exit status 124.
#[test]
fn timeout_stops_a_long_run_with_status_124() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.csv");
    let t0 = Instant::now();
    let p = common::child::output(
        Command::new(env!("CARGO_BIN_EXE_master"))
            .arg("simulate")
            .arg(ssp_dir().join("wheeled_direct.ssp"))
            .args(["--stop-time", "100000", "--timeout", "1.5"])
            .args([
                "--record",
                "plant.x,plant.y,plant.goals_reached",
                "--output",
            ])
            .arg(&out),
    );
    let took = t0.elapsed();
    let err = String::from_utf8_lossy(&p.stderr);
    assert_eq!(p.status.code(), Some(124), "{err}");
    assert!(
        err.contains("--timeout: stopped, interrupted at t ="),
        "{err}"
    );
    assert!(took >= Duration::from_millis(1500), "{took:?}");
    assert!(check_csv(&out) > 10);
}

/// `--timeout` also ends a run whose FMU hangs inside doStep (the test FMU stalls 30 s at t = 1):
/// the process exits 124 shortly after the grace period, with the rows before the stall, and
/// leaves no unpacked FMU behind (no destructor runs on that exit).
#[test]
fn timeout_ends_a_hanging_fmu() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.csv");
    let tmp = dir.path().join("tmp");
    std::fs::create_dir(&tmp).unwrap();
    let t0 = Instant::now();
    let p = common::child::output(stalling_run(&out, &["--timeout", "1"]).env("TMPDIR", &tmp));
    let took = t0.elapsed();
    let err = String::from_utf8_lossy(&p.stderr);
    assert_eq!(p.status.code(), Some(124), "{err}");
    assert!(
        err.contains("a step is still running: exiting now"),
        "{err}"
    );
    assert!(
        took < Duration::from_secs(20),
        "waited for the stalled step: {took:?}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(
        text.lines().count(),
        12,
        "header and the rows of t = 0 .. 1:\n{text}"
    );
    let left: Vec<_> = std::fs::read_dir(&tmp).unwrap().collect();
    assert!(left.is_empty(), "left in TMPDIR: {left:?}");
}

/// SIGKILL runs no handler and no destructor: what is in the file then is what the writer
/// thread wrote on its own. The test FMU's doStep at t = 1 stalls for 30 s; the rows of
/// t = 0 .. 1 must reach the file during the stall (well before it ends) and survive the kill
/// whole, as the README promises for an abrupt kill.
#[test]
fn a_killed_run_keeps_the_rows_written_before_the_kill() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r.csv");
    let t0 = Instant::now();
    let mut child = stalling_run(&out, &[])
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_for_rows(&out, 12);
    assert!(
        t0.elapsed() < Duration::from_secs(25),
        "the rows came only when the 30 s stall ended"
    );
    signal(&child, "-KILL");
    let status = wait(&mut child, Duration::from_secs(10));
    assert_eq!(status.code(), None, "killed by a signal");
    let text = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 11, "{text}");
    assert!(text.ends_with('\n'), "{text}");
    for (i, row) in rows.iter().enumerate() {
        let cells: Vec<f64> = row.split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells.len(), 3, "{row}");
        assert!((cells[0] - 0.1 * i as f64).abs() < 1e-9, "{row}");
    }
}
