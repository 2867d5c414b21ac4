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
            "recorded variables: component p1 (FMU Passthrough) has no variable \"nothing\"",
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

/// Without --output, `simulate` writes `<model or system name>_out.csv` in the current folder
/// (fmpy's and the FMU Compliance Checker's name), never a shared `results.csv`.
#[test]
fn simulate_without_output_writes_name_out_csv() {
    let dir = tempfile::tempdir().unwrap();
    let run_in = |args: &[&str]| {
        let out = common::child::output(
            std::process::Command::new(env!("CARGO_BIN_EXE_master"))
                .args(args)
                .current_dir(dir.path()),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let (_, info, _) = run_master(&["info", passthrough().to_str().unwrap()]);
    let model = info
        .lines()
        .find_map(|l| l.strip_prefix("Model:"))
        .unwrap()
        .trim()
        .to_string();
    let fmu = passthrough();
    let err = run_in(&["simulate", fmu.to_str().unwrap(), "--stop-time", "0.2"]);
    let csv = dir.path().join(format!("{model}_out.csv"));
    assert!(
        err.contains(&format!("results in {model}_out.csv")),
        "{err}"
    );
    assert_eq!(std::fs::read_to_string(&csv).unwrap().lines().count(), 4);

    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = dir.path().join("ring.ssd");
    std::fs::write(&ssd, ring_ssd(2, true, 1.0, "Passthrough.fmu", "")).unwrap();
    let text = std::fs::read_to_string(&ssd).unwrap();
    let system = text
        .split("<ssd:SystemStructureDescription")
        .nth(1)
        .and_then(|r| r.split("name=\"").nth(1))
        .and_then(|r| r.split('"').next())
        .unwrap()
        .to_string();
    run_in(&["simulate", "ring.ssd", "--stop-time", "0.2", "-q"]);
    assert!(dir.path().join(format!("{system}_out.csv")).is_file());
    assert!(!dir.path().join("results.csv").exists());
}

/// `--record none` records nothing: no result file is written, and the run still ends normally.
#[test]
fn record_none_writes_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--stop-time",
        "1",
        "--record",
        "none",
        "--output",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("nothing recorded (--record none)"), "{err}");
    assert!(!csv.exists());
}

/// `--report` writes the signal viewer of the run's CSV, as `master report` does of a CSV
/// already written: one self-contained page (its data embedded, no address but its own); with
/// `--record none` there is nothing to draw, which is one error line before anything runs.
#[test]
fn simulate_report_writes_the_viewer_page_of_its_csv() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, page, again) = (
        dir.path().join("r.csv"),
        dir.path().join("r.html"),
        dir.path().join("again.html"),
    );
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--stop-time",
        "1",
        "-q",
        "--output",
        csv.to_str().unwrap(),
        "--report",
        page.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("id=\"viewer-data\"") && html.contains("\"label\":\"r.csv\""));
    assert!(!html.contains("http://") && !html.contains("https://"));
    let (code, _, err) = run_master(&[
        "report",
        csv.to_str().unwrap(),
        "-o",
        again.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(std::fs::read(&again).unwrap(), html.as_bytes());
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--record",
        "none",
        "--report",
        page.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("--report"), "{err}");
}

fn csv_rows(path: &std::path::Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect()
}

/// `--input` in fmpy's format: the Real input interpolated linearly, the Integer one held; the
/// values of the step that starts at t are the file's at t (Passthrough: y(t + h) = gain u(t)).
#[test]
fn input_file_drives_the_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("in.csv");
    std::fs::write(&input, "time,u,k\n0,0,1\n0.5,5,3\n1,10,3\n").unwrap();
    let csv = dir.path().join("r.csv");
    let (code, _, err) = run_master(&[
        "simulate",
        passthrough().to_str().unwrap(),
        "--stop-time",
        "1",
        "--input",
        input.to_str().unwrap(),
        "--record",
        "y,k_out",
        "--output",
        csv.to_str().unwrap(),
        "-q",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows = csv_rows(&csv);
    assert_eq!(rows.len(), 11);
    for r in &rows[1..] {
        let t_prev = r[0] - 0.1;
        assert!((r[1] - 10.0 * t_prev).abs() < 1e-9, "{r:?}");
        let k = if t_prev < 0.5 - 1e-9 { 1.0 } else { 3.0 };
        assert_eq!(r[2], k, "{r:?}");
    }
}

#[test]
fn bad_input_files_name_row_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        (
            "time,v\n0,1\n",
            "row 1, column 2 (v): FMU Passthrough has no variable \"v\"",
        ),
        ("time,y\n0,1\n", "row 1, column 2 (y): not an input"),
        (
            "time,u\n0,1\n0.5,abc\n",
            "row 3, column 2 (u): \"abc\" is not a number",
        ),
        (
            "time,u\n1,1\n0.5,2\n",
            "row 3, column 1 (time): 0.5 is before the previous row's 1",
        ),
        (
            "time,k\n0,1.5\n",
            "row 1, column 2 (k): row 2: not an Integer",
        ),
    ];
    for (text, needle) in cases {
        let input = dir.path().join("in.csv");
        std::fs::write(&input, text).unwrap();
        let csv = dir.path().join("r.csv");
        let (code, _, err) = run_master(&[
            "simulate",
            passthrough().to_str().unwrap(),
            "--stop-time",
            "1",
            "--input",
            input.to_str().unwrap(),
            "--output",
            csv.to_str().unwrap(),
        ]);
        assert_eq!(code, 1, "{text}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(needle), "{text}: {err}");
    }
    // In a system only unconnected inputs can be driven.
    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = dir.path().join("ring.ssd");
    std::fs::write(&ssd, ring_ssd(2, true, 1.0, "Passthrough.fmu", "")).unwrap();
    let input = dir.path().join("in.csv");
    std::fs::write(&input, "time,p2.u\n0,1\n").unwrap();
    let (code, _, err) = run_master(&[
        "simulate",
        ssd.to_str().unwrap(),
        "--input",
        input.to_str().unwrap(),
        "--output",
        dir.path().join("r.csv").to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("row 1, column 2 (p2.u): a connected input"),
        "{err}"
    );
}

/// `--output-interval`: the communication points on multiples of DT, and the last one.
#[test]
fn output_interval_records_multiples_and_the_end() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let run = |dt: &str| {
        run_master(&[
            "simulate",
            passthrough().to_str().unwrap(),
            "--stop-time",
            "1",
            "--output-interval",
            dt,
            "--record",
            "steps",
            "--output",
            csv.to_str().unwrap(),
        ])
    };
    let (code, _, err) = run("0.3");
    assert_eq!(code, 0, "{err}");
    let times: Vec<f64> = csv_rows(&csv).iter().map(|r| r[0]).collect();
    assert_eq!(times, vec![0.0, 0.3, 0.6, 0.9, 1.0]);
    let (code, _, err) = run("0.25");
    assert_eq!(code, 1);
    assert!(
        err.contains("output interval 0.25 is not a multiple of the step size 0.1"),
        "{err}"
    );
}

/// `master experiment --replace`: with the same FMU as the replacement the results are the same
/// bytes (the path through the replacement changes nothing by itself); a replacement without the
/// connected variables, or for a component no setup has, is one error line.
#[test]
fn experiment_replace() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = common::ssp_dir();
    let ctrl = ssp.parent().unwrap().join("fmu").join("Homeokinesis1.fmu");
    let run = |out: &str, extra: &[String]| {
        let mut args: Vec<String> = [
            "experiment",
            "wheeled",
            "--trials",
            "1",
            "--setups",
            "direct",
            "--adapt",
            "2",
            "--learn",
            "2",
            "--task",
            "3",
            "--jobs",
            "1",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        args.push(dir.path().join(out).display().to_string());
        args.extend(extra.iter().cloned());
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        run_master(&refs)
    };
    let (code, _, err) = run("plain", &[]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = run(
        "replaced",
        &["--replace".into(), format!("ctrl1={}", ctrl.display())],
    );
    assert_eq!(code, 0, "{err}");
    for f in ["summary.json", "goals.csv"] {
        assert_eq!(
            std::fs::read(dir.path().join("plain").join(f)).unwrap(),
            std::fs::read(dir.path().join("replaced").join(f)).unwrap(),
            "{f}"
        );
    }
    let (code, _, err) = run(
        "bad",
        &[
            "--replace".into(),
            format!("ctrl1={}", passthrough().display()),
        ],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("FMU Passthrough lacks the connected variables x[1], y[1] of component ctrl1"),
        "{err}"
    );
    let (code, _, err) = run(
        "bad2",
        &["--replace".into(), format!("ctrl9={}", ctrl.display())],
    );
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("no setup of this experiment has a component ctrl9"),
        "{err}"
    );
}

/// Runs a one-trial direct wheeled experiment with `--set SET` and checks that it is refused
/// with one error line holding `message`, before any trial runs.
fn experiment_set_is_refused(set: &str, message: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("e");
    let (code, stdout, err) = run_master(&[
        "experiment",
        "wheeled",
        "--trials",
        "1",
        "--setups",
        "direct",
        "--adapt",
        "1",
        "--learn",
        "1",
        "--task",
        "1",
        "--out",
        out.to_str().unwrap(),
        "--systems",
        common::ssp_dir().to_str().unwrap(),
        "--set",
        set,
    ]);
    assert_eq!(code, 1, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains(message), "{err}");
    assert!(
        stdout.is_empty() && !out.join("summary.md").exists(),
        "{stdout}"
    );
}

/// A `--set` naming a component no setup has is an error naming it (it used to change nothing).
#[test]
fn experiment_set_with_an_unknown_component_is_refused() {
    experiment_set_is_refused(
        "plnt.seed=3",
        "--set plnt.seed=3: no setup of this experiment has a component plnt",
    );
}

/// A `--set` naming a variable that the component does not have is an error naming it,
/// before any trial runs.
#[test]
fn experiment_set_with_an_unknown_variable_is_refused() {
    experiment_set_is_refused(
        "plant.obstacle_sise=1.5",
        "--set plant.obstacle_sise=1.5: no variable obstacle_sise in component plant",
    );
}
