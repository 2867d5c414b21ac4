//! The master library as a host other than the `master` program uses it: `Simulation` is
//! `master simulate` (same CSV bytes), a `StopToken` stops a run, warnings and FMU messages
//! reach the `log` facade (targets `master` and `fmu`) without the program's `warning: `.

mod common;
use common::*;
use master::{
    CsvWriter, Error, LoadOptions, RecordSelection, Results, RunEnd, SimulateOptions, Simulation,
    StopToken,
};
use std::sync::Mutex;

/// Every record logged in this test binary: (target, level, message).
static LOGGED: Mutex<Vec<(String, log::Level, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        LOGGED
            .lock()
            .unwrap()
            .push((r.target().to_string(), r.level(), r.args().to_string()));
    }
    fn flush(&self) {}
}

fn capture() {
    static C: Capture = Capture;
    if log::set_logger(&C).is_ok() {
        log::set_max_level(log::LevelFilter::Trace);
    }
}

fn opts(extra: &[&str]) -> SimulateOptions {
    SimulateOptions {
        stop_time: Some(1.0),
        start_values: extra.iter().map(|s| s.to_string()).collect(),
        record: Some(RecordSelection::parse("steps,time")),
        ..SimulateOptions::default()
    }
}

#[test]
fn simulation_writes_what_master_simulate_writes() {
    let dir = tempfile::tempdir().unwrap();
    let (cli, lib) = (dir.path().join("cli.csv"), dir.path().join("lib.csv"));
    let p = passthrough();
    let (code, _, err) = run_master(&[
        "simulate",
        p.to_str().unwrap(),
        "--stop-time",
        "1",
        "--record",
        "steps,time",
        "--start-value",
        "commit_when_told=true",
        "--output-interval",
        "0.2",
        "-o",
        cli.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let mut o = opts(&["commit_when_told=true"]);
    o.output_interval = Some(0.2);
    o.load = LoadOptions {
        unpack_limit: 1 << 30,
    };
    let mut sim = Simulation::prepare(&p, &o).unwrap();
    assert_eq!(sim.name, "Passthrough");
    let mut w = CsvWriter::create(&lib).unwrap();
    let mut seen = Vec::new();
    let end = sim.run(&mut w, Some(&mut |t| seen.push(t))).unwrap();
    assert_eq!(end, RunEnd::Completed);
    drop(w);
    assert_eq!(
        std::fs::read_to_string(&lib).unwrap(),
        std::fs::read_to_string(&cli).unwrap()
    );
    assert_eq!(sim.system.steps(), 10);
}

#[test]
fn a_stop_token_interrupts_the_run_and_no_token_never_does() {
    let stop = StopToken::new();
    let mut o = opts(&[]);
    o.stop = Some(stop.clone());
    let mut sim = Simulation::prepare(&passthrough(), &o).unwrap();
    stop.request();
    let mut rec = Results::new();
    match sim.run(&mut rec, None) {
        Err(Error::Interrupted { time }) => assert_eq!(time, 0.0),
        r => panic!("not interrupted: {r:?}"),
    }
    // The start row was recorded, no step was taken.
    assert_eq!(rec.data.len(), 1 + rec.columns.len());
    assert_eq!(sim.system.steps(), 0);
    // The same token in a system built without it: no effect.
    let mut sim = Simulation::prepare(&passthrough(), &opts(&[])).unwrap();
    sim.run(&mut Results::new(), None).unwrap();
    assert_eq!(sim.system.steps(), 10);
    // Set on a built system.
    let mut sim = Simulation::prepare(&passthrough(), &opts(&[])).unwrap();
    sim.system.set_stop_token(stop);
    assert!(sim.system.stop_requested());
    assert!(matches!(
        sim.run(&mut Results::new(), None),
        Err(Error::Interrupted { .. })
    ));
}

#[test]
fn warnings_and_fmu_messages_go_to_the_log_facade() {
    capture();
    let o = opts(&[
        "fault_call=doStep",
        "fault_status=foreign_env",
        "fault_time=0.5",
    ]);
    let mut sim = Simulation::prepare(&passthrough(), &o).unwrap();
    sim.run(&mut Results::new(), None).unwrap();
    let logged = LOGGED.lock().unwrap().clone();
    assert!(
        logged.iter().any(|(t, l, m)| t == "master"
            && *l == log::Level::Warn
            && m.starts_with("instance \"Passthrough\" called the logger with a componentEnvironment the master never gave")),
        "{logged:?}"
    );
    assert!(
        logged.iter().any(|(t, l, m)| t == "fmu"
            && *l == log::Level::Warn
            && m == "[Passthrough] fmi2Warning: injected fault in fmi2DoStep at t = 0.5"),
        "{logged:?}"
    );
    assert!(
        logged.iter().all(|(_, _, m)| !m.starts_with("warning: ")),
        "{logged:?}"
    );
}

#[test]
fn input_columns_from_memory_drive_the_inputs() {
    let input = master::input::InputFile::from_columns(
        vec!["u".into()],
        vec![0.0, 1.0],
        vec![master::input::Cells::Reals(vec![0.0, 10.0])],
    )
    .unwrap();
    let mut o = opts(&[]);
    o.record = Some(RecordSelection::parse("y"));
    o.input = Some(input);
    let mut sim = Simulation::prepare(&passthrough(), &o).unwrap();
    let mut rec = Results::new();
    sim.run(&mut rec, None).unwrap();
    // y = gain * u + offset with the defaults 1 and 0, u(t) = 10 t set before each step
    // (without the input u stays 0): 9 from the last step's start, or 10 at its end.
    let last = &rec.data[rec.data.len() - 2..];
    assert!((last[0] - 1.0).abs() < 1e-12, "{last:?}");
    assert!(last[1] == 9.0 || last[1] == 10.0, "{last:?}");
}
