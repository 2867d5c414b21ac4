//! The `master` binary: exit codes, messages and the CSV it writes.

mod common;
use common::*;

#[test]
fn info_prints_the_model() {
    let (code, out, err) = run_master(&["info", passthrough().to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("FMI version:      2.0"), "{out}");
    assert!(
        out.contains("Co-Simulation (modelIdentifier Passthrough)"),
        "{out}"
    );
    assert!(out.contains("GUID:             {"), "{out}");
    assert!(out.contains("start 0, stop 10, step 0.1"), "{out}");
    let line = out
        .lines()
        .find(|l| l.trim_start().starts_with("gain "))
        .expect("gain listed");
    assert!(
        line.contains("parameter") && line.contains("tunable") && line.contains("tunable gain"),
        "{line}"
    );
}

#[test]
fn simulate_single_fmu_writes_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--stop-time",
        "0.3",
        "--start-value",
        "u=2",
        "--start-value",
        "gain=1.5",
        "--record",
        "y,steps,flag_out",
        "--output",
        csv.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        text,
        "\"time\",\"y\",\"steps\",\"flag_out\"\n0,3,0,0\n0.1,3,1,0\n0.2,3,2,0\n0.3,3,3,0\n"
    );
}

#[test]
fn simulate_system_and_errors() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = dir.path().join("ring.ssd");
    std::fs::write(&ssd, ring_ssd(3, true, 1.0, "Passthrough.fmu", "")).unwrap();
    let csv = dir.path().join("r.csv");
    let (code, _, err) = run_master(&[
        "simulate",
        ssd.to_str().unwrap(),
        "--algorithm",
        "gauss-seidel",
        "--order",
        "p1,p2,p3",
        "--step-size",
        "0.25",
        "--record",
        "p3.y",
        "--output",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    // Three Gauss–Seidel rounds of initialization around the ring give 3 at the start.
    assert_eq!(text, "\"time\",\"p3.y\"\n0,3\n0.25,4\n0.5,5\n0.75,6\n1,7\n");

    // A fault mid-run: exit 1, one-line error, rows so far kept.
    let (code, _, err) = run_master(&[
        "simulate",
        ssd.to_str().unwrap(),
        "--step-size",
        "0.25",
        "--start-value",
        "p2.fault_call=doStep",
        "--start-value",
        "p2.fault_time=0.5",
        "--output",
        csv.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 1);
    let last = err.lines().last().unwrap();
    assert!(
        last.starts_with("error: p2: fmi2DoStep returned fmi2Error at t = 0.5"),
        "{err}"
    );
    assert_eq!(
        err.lines().filter(|l| l.starts_with("error:")).count(),
        1,
        "{err}"
    );
    let rows = std::fs::read_to_string(&csv).unwrap().lines().count();
    assert_eq!(rows, 1 + 3, "header and rows at 0, 0.25, 0.5");

    for (args, want) in [
        (
            vec!["--start-value", "p7.u=1"],
            "\"p7.u\" does not name a component's variable",
        ),
        (
            vec!["--start-value", "p1.u=abc"],
            "p1.u: \"abc\" is not a Real",
        ),
        (
            vec!["--order", "p1,p2"],
            "execution order: component p3 is missing",
        ),
        (
            vec!["--record", "p1.nothing"],
            "--record: component p1 (FMU Passthrough) has no variable \"nothing\"",
        ),
    ] {
        let mut a = vec![
            "simulate",
            ssd.to_str().unwrap(),
            "--output",
            csv.to_str().unwrap(),
            "-q",
        ];
        a.extend(args);
        let (code, _, err) = run_master(&a);
        assert_eq!(code, 1, "{err}");
        assert!(err.starts_with("error: ") && err.contains(want), "{err}");
    }
    let bad = dir.path().join("bad.fmu");
    std::fs::write(&bad, "nope").unwrap();
    let (code, _, err) = run_master(&["info", bad.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        err.starts_with("error: ") && err.contains("bad.fmu: not a zip archive"),
        "{err}"
    );
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--preload",
        "/nonexistent/libx.so",
    ]);
    assert_eq!(code, 1);
    assert!(err.contains("cannot preload the library"), "{err}");
}
