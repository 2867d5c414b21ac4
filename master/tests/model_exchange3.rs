//! FMI 3.0 Model Exchange import: the FMI 3.0 faces of the C test models (tests/test_fmu_me_c
//! fmume3.c, `cargo xtask fmus-me-c` → target/fmu3-me-test), each checking every call against
//! the FMI 3.0 ME state machine (FMI 3.0 section 3.2: a call in a wrong state is fmi3Error with
//! a log line naming it). The model code is that of the FMI 2.0 faces and the integrator is
//! one: the rows are those of the FMI 2.0 faces.

mod common;
use common::*;
use master::{
    Error, Fmu, LogLevel, MeOptions, Results, RunEnd, SimulateOptions, Simulation, Solver,
    SystemBuilder,
};
use std::path::{Path, PathBuf};

fn fmu_in(dir: &str, id: &str) -> PathBuf {
    let p = workspace().join(format!("target/{dir}/{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus-me-c`",
        p.display()
    );
    p
}

fn me3(id: &str) -> PathBuf {
    fmu_in("fmu3-me-test", &format!("{id}3"))
}

fn run(path: &Path, solver: Solver, starts: &[&str]) -> (Results, Result<RunEnd, Error>) {
    let o = SimulateOptions {
        model_exchange: MeOptions {
            solver,
            record_events: true,
            ..Default::default()
        },
        start_values: starts.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    let mut sim = Simulation::prepare(path, &o).unwrap();
    let mut r = Results::new();
    let end = sim.run(&mut r, None);
    (r, end)
}

#[test]
fn the_model_structure_gives_states_derivatives_and_event_indicators() {
    // FMI 3.0 section 2.4.8: <ContinuousStateDerivative> in the order of the state vector, each
    // derivative's `derivative` naming its state; <EventIndicator> one per indicator.
    let fmu = Fmu::load(&me3("BouncingBall")).unwrap();
    let md = &fmu.md;
    assert!(!md.has_co_simulation);
    let me = md.model_exchange.as_ref().unwrap();
    assert_eq!(me.model_identifier, "BouncingBall3");
    // needsCompletedIntegratorStep is false by default in FMI 3.0 (section 3.3).
    assert!(!me.needs_completed_integrator_step);
    let names = |idx: &[usize]| -> Vec<String> {
        idx.iter().map(|&i| md.variables[i].name.clone()).collect()
    };
    assert_eq!(names(&md.derivatives), ["der(h)", "der(v)"]);
    assert_eq!(names(&md.states), ["h", "v"]);
    assert_eq!(md.number_of_event_indicators, 1);
}

#[test]
fn the_fmi3_faces_give_the_fmi2_faces_rows_bit_for_bit() {
    // VanDerPol: the BDF's Jacobian from fmi3GetDirectionalDerivative as from
    // fmi2GetDirectionalDerivative (FMI 3.0 section 3.2.2), or the rows would differ.
    for id in ["Decay", "BouncingBall", "Sampled", "VanDerPol"] {
        for solver in [Solver::Euler, Solver::Bdf] {
            let (a, end_a) = run(&fmu_in("fmu-me-test", id), solver, &[]);
            let (b, end_b) = run(&me3(id), solver, &[]);
            assert_eq!(end_a.unwrap(), RunEnd::Completed);
            assert_eq!(end_b.unwrap(), RunEnd::Completed);
            let (ra, rb): (Vec<_>, Vec<_>) = (a.rows().collect(), b.rows().collect());
            assert!(ra.len() > 100, "{id}");
            assert_eq!(ra, rb, "{id} {solver:?}");
        }
    }
}

#[test]
fn a_call_in_the_wrong_state_fails_with_its_fmi3_name() {
    let fmu = Fmu::load(&me3("Decay")).unwrap();
    let mut inst = fmu
        .instantiate_me("decay", LogLevel::Quiet, MeOptions::default())
        .unwrap();
    assert!(inst.is_model_exchange());
    let e = inst.do_step(0.0, 0.1).unwrap_err().to_string();
    assert!(
        e.contains("fmi3GetContinuousStates") && e.contains("not allowed in Instantiated"),
        "{e}"
    );
}

#[test]
fn errors_name_the_fmi3_calls() {
    let (r, end) = run(&me3("Decay"), Solver::Euler, &["nan_at=0.5"]);
    let e = end.unwrap_err().to_string();
    assert!(
        e.contains("der(x) = NaN at t = 0.51 (fmi3GetContinuousStateDerivatives)"),
        "{e}"
    );
    assert_eq!(*r.times().last().unwrap(), 0.51);
    let e = Fmu::load(&me3("Decay"))
        .unwrap()
        .instantiate("cs", LogLevel::Quiet)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no <CoSimulation> element"), "{e}");
}

/// A run with `solver` and event rows, every instance in a child process.
fn isolated(solver: Solver) -> SimulateOptions {
    SimulateOptions {
        model_exchange: MeOptions {
            solver,
            record_events: true,
            ..Default::default()
        },
        isolate: isolate_all(),
        ..Default::default()
    }
}

/// terminateSimulation of fmi3UpdateDiscreteStates ends the run normally at the event; an event
/// iteration that never converges is a named error with the rows before; both as the FMI 2.0
/// faces, in process and isolated.
#[test]
fn terminate_and_a_non_converging_event_iteration_name_fmi3_update_discrete_states() {
    for solver in [Solver::Euler, Solver::Bdf] {
        let (r, end) = run(&me3("TerminateME"), solver, &[]);
        match end.unwrap() {
            RunEnd::Terminated(m) => assert!(
                m.contains("t = 0.5") && m.contains("fmi3UpdateDiscreteStates"),
                "{m}"
            ),
            e => panic!("{e:?}"),
        }
        assert_eq!(*r.times().last().unwrap(), 0.5);
        let (r, end) = run(&me3("NoConverge"), solver, &[]);
        let e = end.unwrap_err().to_string();
        assert!(
            e.contains("NoConverge")
                && e.contains("t = 0.3")
                && e.contains("fmi3UpdateDiscreteStates")
                && e.contains("did not converge"),
            "{e}"
        );
        assert!((r.times().last().unwrap() - 0.3).abs() < 1e-12);
        for id in ["TerminateME", "NoConverge"] {
            let o = isolated(solver);
            let (_, here) = run(&me3(id), solver, &[]);
            let mut sim = Simulation::prepare(&me3(id), &o).unwrap();
            let there = sim.run(&mut Results::new(), None);
            assert_eq!(
                here.map_err(|e| e.to_string()),
                there.map_err(|e| e.to_string()),
                "{id} {solver:?}"
            );
        }
    }
}

/// A snapshot (FMU state and the integrator's mark, also through serialized bytes) restores
/// the integration: the steps after a restore repeat those after the save.
#[test]
fn snapshots_restore_the_integration() {
    for (id, solver) in [
        ("BouncingBall", Solver::Bdf),
        ("Sampled", Solver::Bdf),
        ("Sampled", Solver::Euler),
    ] {
        assert_steps_repeat_after_restore(&me3(id), solver, &format!("{id} {solver:?}"));
    }
}

/// The FMU's directional derivatives are the BDF's Jacobian (the model counts them).
#[test]
fn the_bdf_takes_its_jacobian_from_fmi3_get_directional_derivative() {
    let mut b = SystemBuilder::single_fmu(Fmu::load(&me3("VanDerPol")).unwrap());
    b.model_exchange(MeOptions::default())
        .set_text("mu=1000")
        .unwrap();
    let mut sys = b.build().unwrap();
    sys.run_steps(100).unwrap();
    let r = sys.var("jacobians").unwrap();
    let j = sys.get(r).unwrap();
    assert!(matches!(j, master::Value::Real(x) if x > 0.0), "{j:?}");
}

/// `--isolate`: the FMI 3.0 ME instance and its integrator in the child give the in-process
/// rows bit for bit.
#[test]
fn an_isolated_fmi3_model_exchange_instance_gives_the_in_process_rows() {
    for id in ["BouncingBall", "Sampled"] {
        for solver in [Solver::Euler, Solver::Bdf] {
            let (here, _) = run(&me3(id), solver, &[]);
            let o = isolated(solver);
            let mut sim = Simulation::prepare(&me3(id), &o).unwrap();
            let mut there = Results::new();
            assert_eq!(sim.run(&mut there, None).unwrap(), RunEnd::Completed);
            let (a, b): (Vec<_>, Vec<_>) = (here.rows().collect(), there.rows().collect());
            assert_eq!(a, b, "{id} {solver:?}");
        }
    }
}
