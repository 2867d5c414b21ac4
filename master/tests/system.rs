//! Systems of real Passthrough FMUs: algorithms against closed forms, faults, snapshots,
//! SSD/SSP loading and connection errors.

mod common;
use common::*;
use master::{ssp, Algorithm, LogLevel, RecordSelection, Results, SystemBuilder, Value};
use std::path::Path;

const GS: &str = r#"<ssc:Annotations><ssc:Annotation type="org.gos.execution"><gos:Execution algorithm="gauss-seidel" order="p1,p2,p3,p4,p5,p6" stepSize="0.1"/></ssc:Annotation></ssc:Annotations>"#;

fn load(path: &Path) -> SystemBuilder {
    let mut b = ssp::load(path).unwrap().builder;
    b.log_level(LogLevel::Quiet);
    b
}

fn err_of(path: &Path) -> String {
    match ssp::load(path) {
        Err(e) => e.to_string(),
        Ok(l) => {
            let mut b = l.builder;
            b.log_level(LogLevel::Quiet);
            b.build().map(|_| ()).unwrap_err().to_string()
        }
    }
}

/// Jacobi on the ring: y_k(n) = o * (floor((n - k + 1) / N) + 1) for n >= k - 1, else 0.
fn jacobi_closed_form(k: usize, n: usize, big_n: usize, o: f64) -> f64 {
    if n + 1 < k {
        0.0
    } else {
        o * (((n + 1 - k) / big_n) as f64 + 1.0)
    }
}

#[test]
fn ring_gauss_seidel_and_jacobi_match_closed_forms() {
    let d = PassthroughDir::new();
    let path = d.file("ring.ssd", &ring_ssd(6, true, 0.5, "Passthrough.fmu", GS));
    let steps = 20;

    let mut b = load(&path);
    b.stop_time(steps as f64 * 0.1);
    let mut sys = b.build().unwrap();
    assert_eq!(sys.algorithm(), &Algorithm::GaussSeidel);
    assert_eq!(sys.order(), vec!["p1", "p2", "p3", "p4", "p5", "p6"]);
    assert_eq!(sys.step_size(), 0.1);
    let mut gs = Results::new();
    sys.simulate(&mut gs, None).unwrap();
    assert_eq!(gs.len(), steps + 1);
    for k in 1..=6 {
        let col = gs.column(&format!("p{k}.y")).unwrap();
        for (n, &v) in col.iter().enumerate() {
            // Initialization (FMI 2.0 section 4.4, SSP 1.0 section 5.3.5: connected inputs
            // are set in Initialization Mode, where y = gain*u + offset): six rounds in the
            // Gauss–Seidel order, each adding o to every y of the ring, so y_k(0) = 6 o. Then
            // every component sees the latest value: y_k(n) = (6 + n) o.
            assert_eq!(v, (6 + n) as f64 * 0.5, "GS p{k}.y at step {n}");
        }
    }
    let steps_col = gs.column("p3.steps").unwrap();
    assert_eq!(
        steps_col[steps], steps as f64,
        "outputs of every type are recorded by default"
    );

    let mut b = load(&path);
    b.stop_time(steps as f64 * 0.1).algorithm(Algorithm::Jacobi);
    let mut sys = b.build().unwrap();
    let mut ja = Results::new();
    sys.simulate(&mut ja, None).unwrap();
    for k in 1..=6 {
        let col = ja.column(&format!("p{k}.y")).unwrap();
        for (n, &v) in col.iter().enumerate() {
            // The six Jacobi rounds of the initialization are six steps of the same
            // recurrence (libcosim and ecos do one round per component too).
            assert_eq!(
                v,
                jacobi_closed_form(k, n + 6, 6, 0.5),
                "Jacobi p{k}.y at step {n}"
            );
        }
    }
    assert_ne!(gs.column("p6.y"), ja.column("p6.y"));

    // A different Gauss–Seidel order changes the result: p6 first sees p5 of the last step.
    let mut b = load(&path);
    b.stop_time(1.0).order(
        ["p6", "p1", "p2", "p3", "p4", "p5"]
            .map(String::from)
            .to_vec(),
    );
    let mut sys = b.build().unwrap();
    let mut r = Results::new();
    sys.simulate(&mut r, None).unwrap();
    // p6 runs first on p5's value of the previous step: one step behind p1..p5.
    let p6 = r.column("p6.y").unwrap();
    let p5 = r.column("p5.y").unwrap();
    for n in 2..r.len() {
        assert_eq!(p6[n], p5[n - 1], "step {n}");
    }
}

#[test]
fn integer_and_boolean_connections() {
    let d = PassthroughDir::new();
    // p1.flag_out -> p2.flag, p2.flag_out -> p1.flag ; p1.k_out -> p2.k.
    let xml = ring_ssd(2, false, 0.0, "Passthrough.fmu", "").replace(
        "</ssd:Connections>",
        r#"<ssd:Connection startElement="p1" startConnector="flag_out" endElement="p2" endConnector="flag"/>
<ssd:Connection startElement="p2" startConnector="flag_out" endElement="p1" endConnector="flag"/>
<ssd:Connection startElement="p1" startConnector="k_out" endElement="p2" endConnector="k"/>
</ssd:Connections>"#,
    );
    let path = d.file("flags.ssd", &xml);
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let mut b = load(&path);
        b.algorithm(alg.clone())
            .step_size(0.1)
            .stop_time(0.6)
            .set_text("p1.k=3")
            .unwrap();
        b.record(RecordSelection::parse("p1.flag_out,p2.flag_out,p2.k_out"));
        let mut sys = b.build().unwrap();
        let mut r = Results::new();
        sys.simulate(&mut r, None).unwrap();
        let f1 = r.column("p1.flag_out").unwrap();
        let f2 = r.column("p2.flag_out").unwrap();
        let k2 = r.column("p2.k_out").unwrap();
        assert_eq!(r.columns, vec!["p1.flag_out", "p2.flag_out", "p2.k_out"]);
        match alg {
            Algorithm::Jacobi => {
                // f1(n+1) = !f2(n), f2(n+1) = !f1(n), both start false: they alternate.
                assert_eq!(f1, vec![0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
                assert_eq!(f2, f1);
                // k travels one step: p1.k_out(0) = start 1, then 3.
                assert_eq!(k2, vec![1.0, 1.0, 3.0, 3.0, 3.0, 3.0, 3.0]);
            }
            Algorithm::GaussSeidel => {
                // f1(n+1) = !f2(n); f2(n+1) = !f1(n+1) = f2(n) = false.
                assert_eq!(f1, vec![0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
                assert_eq!(f2, vec![0.0; 7]);
                assert_eq!(k2, vec![1.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0]);
            }
        }
    }
}

#[test]
fn fault_in_the_middle_keeps_earlier_rows() {
    let d = PassthroughDir::new();
    let path = d.file(
        "ring.ssd",
        &ring_ssd(
            3,
            true,
            1.0,
            "Passthrough.fmu",
            GS.replace(",p4,p5,p6", "").as_str(),
        ),
    );
    let csv = d.dir.path().join("out.csv");
    let mut b = load(&path);
    b.stop_time(2.0)
        .set("p2", "fault_call", Value::String("doStep".into()))
        .set("p2", "fault_status", Value::String("error".into()))
        .set("p2", "fault_time", Value::Real(0.5));
    let mut sys = b.build().unwrap();
    let mut w = master::CsvWriter::create(&csv).unwrap();
    let e = sys.simulate(&mut w, None).unwrap_err().to_string();
    assert!(
        e.starts_with("p2: fmi2DoStep returned fmi2Error at t = 0.5"),
        "{e}"
    );
    assert!(e.contains("injected fault"), "{e}");
    drop(w);
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        lines[0].starts_with(r#""time","p1.y","p1.steps""#),
        "{}",
        lines[0]
    );
    // Rows at t = 0, 0.1, ..., 0.5 are kept (the step from 0.5 failed).
    assert_eq!(lines.len(), 1 + 6, "{text}");
    assert!(lines[6].starts_with("0.5,"), "{}", lines[6]);

    // A warning is logged and the run continues.
    let mut b = load(&path);
    b.stop_time(1.0)
        .set("p2", "fault_call", Value::String("doStep".into()))
        .set("p2", "fault_status", Value::String("warning".into()));
    let mut sys = b.build().unwrap();
    let mut r = Results::new();
    sys.simulate(&mut r, None).unwrap();
    assert_eq!(r.len(), 11);

    // Discard stops the run as well.
    let mut b = load(&path);
    b.stop_time(1.0)
        .set("p3", "fault_call", Value::String("getReal".into()))
        .set("p3", "fault_status", Value::String("discard".into()))
        .set("p3", "fault_time", Value::Real(0.3));
    let mut sys = b.build().unwrap();
    let e = sys
        .simulate(&mut Results::new(), None)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("p3: fmi2GetReal returned fmi2Discard"), "{e}");

    // Fatal: stops the run; the instance is not called again (dropping the system is safe).
    let mut b = load(&path);
    b.stop_time(1.0)
        .set("p1", "fault_call", Value::String("doStep".into()))
        .set("p1", "fault_status", Value::String("fatal".into()))
        .set("p1", "fault_time", Value::Real(0.2));
    let mut sys = b.build().unwrap();
    let mut r = Results::new();
    let e = sys.simulate(&mut r, None).unwrap_err().to_string();
    assert!(
        e.starts_with("p1: fmi2DoStep returned fmi2Fatal at t = 0.2"),
        "{e}"
    );
    assert_eq!(r.len(), 3);
    drop(sys);

    // A panic inside the FMU becomes fmi2Fatal, not a crash of the master.
    let mut b = load(&path);
    b.stop_time(1.0)
        .set("p3", "fault_call", Value::String("doStep".into()))
        .set("p3", "fault_status", Value::String("panic".into()));
    let mut sys = b.build().unwrap();
    let e = sys
        .simulate(&mut Results::new(), None)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("p3: fmi2DoStep returned fmi2Fatal at t = 0"),
        "{e}"
    );
    drop(sys);

    // A fault during initialization names the call.
    let mut b = load(&path);
    b.set(
        "p1",
        "fault_call",
        Value::String("exitInitializationMode".into()),
    );
    let e = b.build().unwrap_err().to_string();
    assert!(
        e.starts_with("p1: fmi2ExitInitializationMode returned fmi2Error at t = 0"),
        "{e}"
    );
}

#[test]
fn snapshot_restore_continues_identically() {
    let d = PassthroughDir::new();
    let path = d.file("ring.ssd", &ring_ssd(6, true, 0.25, "Passthrough.fmu", GS));
    let mut b = load(&path);
    b.stop_time(100.0);
    let mut sys = b.build().unwrap();
    sys.run_steps(7).unwrap();
    let snap = sys.save_state().unwrap();
    assert!((snap.time() - 0.7).abs() < 1e-12);
    let mut first = Results::new();
    first.start(sys.columns()).unwrap();
    for _ in 0..100 {
        sys.step().unwrap();
        sys.record(&mut first).unwrap();
    }
    let t_end = sys.time();
    // Tunable parameters changed after the snapshot are part of the restored state too.
    sys.set_value("p1.offset", Value::Real(100.0)).unwrap();
    sys.restore_state(&snap).unwrap();
    assert_eq!(sys.time(), snap.time());
    assert_eq!(sys.steps(), 7);
    let mut second = Results::new();
    second.start(sys.columns()).unwrap();
    for _ in 0..100 {
        sys.step().unwrap();
        sys.record(&mut second).unwrap();
    }
    assert_eq!(sys.time(), t_end);
    assert_eq!(first, second);
    // Six Gauss–Seidel rounds of initialization, then 107 steps, each adding the offset.
    assert_eq!(
        first.column("p1.y").unwrap()[99],
        (6 + 7 + 100) as f64 * 0.25
    );

    // The serialized snapshot restores into another system built from the same SSD, in
    // another thread.
    let snap2 = snap.clone();
    let expected = first.clone();
    let path2 = path.clone();
    std::thread::spawn(move || {
        let mut b = load(&path2);
        b.stop_time(100.0);
        let mut other = b.build().unwrap();
        other.restore_state(&snap2).unwrap();
        let mut r = Results::new();
        r.start(other.columns()).unwrap();
        for _ in 0..100 {
            other.step().unwrap();
            other.record(&mut r).unwrap();
        }
        assert_eq!(r, expected);
    })
    .join()
    .unwrap();
    use master::Recorder;
}

#[test]
fn reading_and_setting_by_name() {
    let d = PassthroughDir::new();
    let path = d.file("ring.ssd", &ring_ssd(2, false, 0.0, "Passthrough.fmu", ""));
    let mut b = load(&path);
    b.step_size(0.5).record(RecordSelection::None);
    let mut sys = b.build().unwrap();
    assert!(sys.columns().is_empty());
    sys.set_value("p1.u", Value::Real(4.0)).unwrap();
    sys.set_value("p1.gain", Value::Real(-2.0)).unwrap();
    sys.step().unwrap();
    assert_eq!(sys.real("p1.y").unwrap(), -8.0);
    let r = sys.var("p2.y").unwrap();
    assert_eq!(
        sys.buffered(r),
        None,
        "p2.y is neither connected nor recorded"
    );
    assert_eq!(
        sys.get(r).unwrap(),
        Value::Real(0.0),
        "p2 stepped on p1.y(0) = 0"
    );
    sys.step().unwrap();
    assert_eq!(sys.value("p2.y").unwrap(), Value::Real(-8.0));
    assert_eq!(
        sys.buffered(sys.var("p1.y").unwrap()),
        Some(-8.0),
        "connected source is buffered"
    );
    let e = sys
        .set_value("p2.u", Value::Real(1.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("connected input"), "{e}");
    let e = sys
        .set_value("p9.u", Value::Real(1.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("p9.u"), "{e}");
    let e = sys
        .set_value("p1.u", Value::Boolean(true))
        .unwrap_err()
        .to_string();
    assert!(e.contains("does not fit a Real"), "{e}");
    assert_eq!(
        sys.value("p1.label").unwrap(),
        Value::String("50% <test> & \"x\"".into())
    );
}

fn with_connection(extra: &str) -> String {
    ring_ssd(2, false, 0.0, "Passthrough.fmu", "").replace(
        "</ssd:Connections>",
        &format!("{extra}\n</ssd:Connections>"),
    )
}

#[test]
fn connection_errors_name_component_and_variable() {
    let d = PassthroughDir::new();
    let cases = [
        (
            r#"<ssd:Connection startElement="p9" startConnector="y" endElement="p1" endConnector="u"/>"#,
            "c0.ssd:10: connection p9.y -> p1.u",
            "unknown element \"p9\"",
        ),
        (
            r#"<ssd:Connection startElement="p2" startConnector="yy" endElement="p1" endConnector="u"/>"#,
            "connection p2.yy -> p1.u",
            "component p2 has no variable \"yy\"",
        ),
        (
            r#"<ssd:Connection startElement="p2" startConnector="u" endElement="p1" endConnector="u"/>"#,
            "connection p2.u -> p1.u",
            "p2.u has causality input, a connection must start at an output",
        ),
        (
            r#"<ssd:Connection startElement="p2" startConnector="y" endElement="p1" endConnector="gain"/>"#,
            "connection p2.y -> p1.gain",
            "p1.gain has causality parameter, a connection must end at an input",
        ),
        (
            r#"<ssd:Connection startElement="p2" startConnector="steps" endElement="p1" endConnector="u"/>"#,
            "connection p2.steps -> p1.u",
            "type mismatch: p2.steps is Integer but p1.u is Real",
        ),
        (
            r#"<ssd:Connection startElement="p1" startConnector="y" endElement="p2" endConnector="u"/>"#,
            "input p2.u has two sources",
            "p1.y and p1.y",
        ),
    ];
    for (i, (con, a, b)) in cases.iter().enumerate() {
        let p = d.file(&format!("c{i}.ssd"), &with_connection(con));
        let e = err_of(&p);
        assert!(e.contains(a) && e.contains(b), "case {i}: {e}");
    }
    // Connector kind and type are checked against the FMU.
    let base = ring_ssd(2, false, 0.0, "Passthrough.fmu", "");
    let p = d.file(
        "k.ssd",
        &base.replacen(r#"name="u" kind="input""#, r#"name="u" kind="output""#, 1),
    );
    let e = err_of(&p);
    assert!(
        e.contains(
            "component p1: connector u has kind output but the FMU variable has causality input"
        ),
        "{e}"
    );
    let p = d.file(
        "t.ssd",
        &base.replacen(
            r#"kind="input"><ssc:Real/>"#,
            r#"kind="input"><ssc:Integer/>"#,
            1,
        ),
    );
    let e = err_of(&p);
    assert!(
        e.contains("component p1: connector u has type Integer but the FMU variable is Real"),
        "{e}"
    );
    let p = d.file(
        "n.ssd",
        &base.replacen(r#"name="u" kind="input""#, r#"name="uu" kind="input""#, 1),
    );
    assert!(err_of(&p).contains("connector uu is not a variable of FMU Passthrough"));
    let p = d.file("s.ssd", &base.replace("Passthrough.fmu", "Missing.fmu"));
    assert!(err_of(&p).contains("component p1: source \"Missing.fmu\" not found"));
    let p = d.file("o.ssd", &ring_ssd(2, false, 0.0, "Passthrough.fmu", GS));
    assert!(err_of(&p).contains("execution order: unknown component \"p3\""));
    let p = d.file(
        "pb.ssd",
        &base.replace(r#"name="offset""#, r#"name="offsett""#),
    );
    // SSP 1.0 section 5.3.5: a bound name that matches no variable is ignored, not an
    // error; the loader reports it with its parameter set.
    let loaded = ssp::load(&p).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.ignored.len(), 1);
    assert_eq!(loaded.ignored[0].names, ["p1.offsett"]);
    assert_eq!(loaded.ignored[0].set.line, 5);
}

#[test]
fn ssp_archive_and_bad_parameter_value() {
    let d = PassthroughDir::new();
    let ssd = ring_ssd(3, true, 2.0, "resources/Passthrough.fmu", "");
    let ssp = d.dir.path().join("ring.ssp");
    let fmu = std::fs::read(passthrough()).unwrap();
    write_zip(
        &ssp,
        &[
            ("SystemStructure.ssd", ssd.as_bytes()),
            ("resources/Passthrough.fmu", &fmu),
        ],
    );
    let loaded = ssp::load(&ssp).unwrap();
    assert_eq!(loaded.fmus.len(), 1, "one FMU shared by three components");
    let mut b = loaded.builder;
    b.log_level(LogLevel::Quiet).step_size(0.5);
    let mut sys = b.build().unwrap();
    let mut r = Results::new();
    sys.simulate(&mut r, None).unwrap();
    assert_eq!(r.times(), vec![0.0, 0.5, 1.0]);
    // Jacobi after three rounds of initialization: jacobi_closed_form(k, n + 3, 3, 2).
    assert_eq!(r.column("p1.y").unwrap(), vec![4.0, 4.0, 4.0]);
    assert_eq!(r.column("p2.y").unwrap(), vec![2.0, 4.0, 4.0]);

    let bad = d.dir.path().join("bad.ssp");
    write_zip(&bad, &[("resources/Passthrough.fmu", &fmu)]);
    assert!(ssp::load(&bad)
        .unwrap_err()
        .to_string()
        .contains("no SystemStructure.ssd"));

    // Out-of-range parameter: the FMU rejects it, the message names instance and call.
    let p = d.file(
        "g.ssd",
        &ring_ssd(2, false, 0.0, "Passthrough.fmu", "").replace(
            r#"<ssv:Parameter name="offset"><ssv:Real value="0"/></ssv:Parameter>"#,
            r#"<ssv:Parameter name="gain"><ssv:Real value="1000"/></ssv:Parameter>"#,
        ),
    );
    let e = err_of(&p);
    assert!(
        e.starts_with("p1: fmi2SetReal returned fmi2Error at t = 0"),
        "{e}"
    );
}

#[test]
fn systems_run_in_parallel_threads() {
    let d = PassthroughDir::new();
    let path = d.file("ring.ssd", &ring_ssd(6, true, 1.0, "Passthrough.fmu", GS));
    let handles: Vec<_> = (0..4)
        .map(|i| {
            let path = path.clone();
            std::thread::spawn(move || {
                let mut b = load(&path);
                b.stop_time(10.0).set("p1", "offset", Value::Real(i as f64));
                let mut sys = b.build().unwrap();
                let mut r = Results::new();
                sys.simulate(&mut r, None).unwrap();
                *r.column("p6.y").unwrap().last().unwrap()
            })
        })
        .collect();
    let ends: Vec<f64> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    // 6 Gauss–Seidel rounds of initialization and 100 steps, each adding the offset i.
    assert_eq!(ends, vec![0.0, 106.0, 212.0, 318.0]);
}
