//! FMI 2.0 Model Exchange import: the C test FMUs of tests/test_fmu_me_c (`cargo xtask
//! fmus-me-c` → target/fmu-me-test), each with an exact solution or known event times, and
//! each checking every call against the ME state machine (FMI 2.0 section 3.2.3: a call in a
//! wrong state is fmi2Error with a log line naming it).

mod common;
use common::*;
use master::{
    Error, Fmu, InterfaceType, LogLevel, MeOptions, Results, RunEnd, SimulateOptions, Simulation,
    Solver, SystemBuilder,
};
use std::path::PathBuf;

fn me_fmu(id: &str) -> PathBuf {
    let p = workspace().join(format!("target/fmu-me-test/{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus-me-c`",
        p.display()
    );
    p
}

fn opts(solver: Solver, starts: &[&str]) -> SimulateOptions {
    SimulateOptions {
        model_exchange: MeOptions {
            solver,
            ..Default::default()
        },
        start_values: starts.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    }
}

/// Runs `id` to its stop time: the rows, and the end (or the error).
fn run(id: &str, o: &SimulateOptions) -> (Results, Result<RunEnd, Error>) {
    let mut sim = Simulation::prepare(&me_fmu(id), o).unwrap();
    let mut r = Results::new();
    let end = sim.run(&mut r, None);
    (r, end)
}

fn col(r: &Results, name: &str) -> Vec<f64> {
    r.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

#[test]
fn decay_with_bdf_is_within_the_tolerance_of_the_exact_solution() {
    let mut o = opts(Solver::Bdf, &[]);
    o.tolerance = Some(1e-8);
    let (r, end) = run("Decay", &o);
    assert_eq!(end.unwrap(), RunEnd::Completed);
    let (t, x) = (r.times(), col(&r, "x"));
    assert_eq!(t.len(), 201);
    for (t, x) in t.iter().zip(&x) {
        assert!((x - (-t).exp()).abs() < 1e-6, "x({t}) = {x}");
    }
}

#[test]
fn euler_is_one_explicit_euler_step_per_communication_step() {
    let (r, end) = run("Decay", &opts(Solver::Euler, &[]));
    assert_eq!(end.unwrap(), RunEnd::Completed);
    // x += dt * (-k x) with dt the difference of the communication points, bit for bit
    // (fmpy's ForwardEuler: x += dt * dx, dt = tNext - t).
    let t = r.times();
    let mut x = 1.0f64;
    for (i, got) in col(&r, "x").iter().enumerate() {
        assert_eq!(*got, x, "row {i}");
        if i + 1 < t.len() {
            x += (t[i + 1] - t[i]) * -x;
        }
    }
}

/// State events: each bounce located by root finding. After the first impact at
/// t1 = sqrt(2 h0 / g) the velocity is exactly e g t1 - g (t - t1) until the second one.
#[test]
fn bouncing_ball_impact_is_found_within_1e_6() {
    let mut o = opts(Solver::Bdf, &[]);
    o.tolerance = Some(1e-8);
    let (r, end) = run("BouncingBall", &o);
    assert_eq!(end.unwrap(), RunEnd::Completed);
    let (g, e) = (9.81f64, 0.7f64);
    let t1 = (2.0 / g).sqrt();
    let t2 = t1 + 2.0 * e * g * t1 / g;
    let (t, v) = (r.times(), col(&r, "v"));
    let mut checked = 0;
    for (t, v) in t.iter().zip(&v) {
        if *t > t1 + 0.01 && *t < t2 - 0.01 {
            let impact = (v / g + t) / (1.0 + e);
            assert!(
                (impact - t1).abs() < 1e-6,
                "impact from v({t}) = {v}: {impact}"
            );
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked} rows between the first two impacts");
    // The ball never falls through the ground by more than the tolerance.
    assert!(col(&r, "h").iter().all(|h| *h > -1e-6));
}

/// Time events (nextEventTime): x(n T) = (1 - k T)^n for both solvers.
#[test]
fn sampled_system_takes_its_samples_at_the_time_events() {
    for solver in [Solver::Euler, Solver::Bdf] {
        let (r, end) = run("Sampled", &opts(solver, &[]));
        assert_eq!(end.unwrap(), RunEnd::Completed);
        let (t, x) = (r.times(), col(&r, "x"));
        for (t, x) in t.iter().zip(&x) {
            let n = (t / 0.1).round();
            if (t - n * 0.1).abs() < 1e-12 {
                let exact = 0.9f64.powi(n as i32);
                assert!(
                    (x - exact).abs() < 1e-9,
                    "{solver:?}: x({t}) = {x}, not {exact}"
                );
            }
        }
    }
}

/// fmpy's record_events: a row just before and one just after each event, at its time. The
/// samples of Sampled at n T = 0.1 n fall inside the steps of 0.03: u before is -k x((n-1) T),
/// after -k x(n T); with an output interval the event rows are kept and so is the row just
/// after an event at a communication point that the interval skips.
#[test]
fn event_rows_are_recorded_before_and_after_each_event() {
    for (solver, h, every) in [
        (Solver::Bdf, 0.03, None),
        (Solver::Euler, 0.03, None),
        (Solver::Euler, 0.02, Some(0.06)),
    ] {
        let mut o = opts(solver, &[]);
        o.step_size = Some(h);
        o.output_interval = every;
        o.model_exchange.record_events = true;
        let (r, end) = run("Sampled", &o);
        assert_eq!(end.unwrap(), RunEnd::Completed);
        let (t, x, u) = (r.times(), col(&r, "x"), col(&r, "u"));
        let events: Vec<f64> = (1..=10).map(|n| n as f64 * 0.1).collect();
        for (n, &tn) in (1..).zip(&events) {
            // At a communication point the event takes the point's time (fmpy's isclose).
            let rows: Vec<usize> = (0..t.len())
                .filter(|&i| (t[i] - tn).abs() < 1e-12)
                .collect();
            assert_eq!(rows.len(), 2, "{solver:?} h {h}: rows at {tn}: {t:?}");
            let (b, a) = (rows[0], rows[1]);
            assert_eq!(a, b + 1);
            assert_eq!(x[a], x[b], "{solver:?}: x is continuous at {tn}");
            assert!(
                (x[a] - 0.9f64.powi(n)).abs() < 1e-9,
                "{solver:?}: x({tn}) = {}",
                x[a]
            );
            assert!(
                (u[b] + 0.9f64.powi(n - 1)).abs() < 1e-9,
                "{solver:?}: u before {tn}"
            );
            assert!(
                (u[a] + 0.9f64.powi(n)).abs() < 1e-9,
                "{solver:?}: u after {tn}"
            );
        }
        // Besides them, one row at each output point.
        let grid = every.unwrap_or(h);
        let mut distinct = t.clone();
        distinct.dedup();
        for t in &distinct {
            let on_grid = ((t / grid).round() * grid - t).abs() < 1e-9;
            let event = events.iter().any(|e| (e - t).abs() < 1e-12);
            assert!(on_grid || event, "{solver:?} h {h}: a row at {t}");
        }
        assert_eq!(t.len(), distinct.len() + events.len(), "{t:?}");
    }
}

#[test]
fn robertson_with_bdf_conserves_mass_and_stays_positive() {
    let mut o = opts(Solver::Bdf, &[]);
    o.tolerance = Some(1e-6);
    let (r, end) = run("Robertson", &o);
    assert_eq!(end.unwrap(), RunEnd::Completed);
    let (y1, y2, y3) = (col(&r, "y1"), col(&r, "y2"), col(&r, "y3"));
    for i in 0..y1.len() {
        assert!((y1[i] + y2[i] + y3[i] - 1.0).abs() < 1e-6, "row {i}");
        assert!(y2[i] > -1e-8, "row {i}: y2 = {}", y2[i]);
    }
    // The classic reference value y1(10) = 0.8413... (tolerance-limited).
    assert!((y1.last().unwrap() - 0.841_3).abs() < 1e-3);
}

/// FMI 2.0 section 3.2.2: terminateSimulation in the event iteration ends the run normally,
/// the row at that time kept.
#[test]
fn terminate_simulation_ends_the_run_at_the_event() {
    for solver in [Solver::Euler, Solver::Bdf] {
        let (r, end) = run("TerminateME", &opts(solver, &[]));
        match end.unwrap() {
            RunEnd::Terminated(m) => assert!(
                m.contains("t = 0.5") && m.contains("fmi2NewDiscreteStates"),
                "{m}"
            ),
            e => panic!("{e:?}"),
        }
        assert_eq!(*r.times().last().unwrap(), 0.5);
    }
}

#[test]
fn an_event_iteration_that_never_converges_is_a_named_error_with_the_rows_before() {
    let (r, end) = run("NoConverge", &opts(Solver::Bdf, &[]));
    let e = end.unwrap_err().to_string();
    assert!(
        e.contains("NoConverge")
            && e.contains("t = 0.3")
            && e.contains("fmi2NewDiscreteStates")
            && e.contains("did not converge"),
        "{e}"
    );
    assert!((r.times().last().unwrap() - 0.29).abs() < 1e-12);
}

/// x' = x^2 from x(0) = 1 blows up at t = 1: the BDF's step size falls below its minimum there,
/// a named error with the time; the rows before (x = 1 / (1 - t)) are kept.
#[test]
fn a_step_size_below_the_minimum_is_a_named_error_with_the_rows_before() {
    let mut o = opts(Solver::Bdf, &["k=0", "q=1"]);
    o.tolerance = Some(1e-8);
    let (r, end) = run("Decay", &o);
    let e = end.unwrap_err().to_string();
    assert!(
        e.starts_with("Decay: solver BDF (diffsol): the step size fell below the minimum")
            && e.contains("at t = 0.99")
            && e.contains("(integrating from t = 0.99 to 1)"),
        "{e}"
    );
    let t = r.times();
    assert_eq!(t.len(), 100);
    assert!((t.last().unwrap() - 0.99).abs() < 1e-12);
    for (t, x) in t.iter().zip(col(&r, "x")) {
        let exact = 1.0 / (1.0 - t);
        assert!(
            (x - exact).abs() < 1e-4 * exact,
            "x({t}) = {x}, not {exact}"
        );
    }
}

#[test]
fn a_nan_derivative_is_a_named_error_for_both_solvers() {
    for (solver, name) in [(Solver::Euler, "Euler"), (Solver::Bdf, "BDF")] {
        let (r, end) = run("Decay", &opts(solver, &["nan_at=0.5"]));
        let e = end.unwrap_err().to_string();
        assert!(
            e.contains("Decay") && e.contains(name) && e.contains("der(x) = NaN"),
            "{e}"
        );
        // The time where the solver met the NaN: Euler at its step, the BDF wherever its
        // step reached past t = 0.5 (it steps past communication points).
        let at: f64 = e
            .split("at t = ")
            .nth(1)
            .and_then(|s| s.split(' ').next())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("no time in {e}"));
        assert!((0.5..1.0).contains(&at), "{e}");
        assert!(*r.times().last().unwrap() >= 0.49);
        assert!(
            *r.times().last().unwrap() <= at,
            "{name}: rows to {:?}, {e}",
            r.times().last()
        );
    }
}

/// FMI 2.0 section 3.2.3: the test FMU refuses a call in the wrong state with fmi2Error, and
/// the master's error names the call (integrating before initialization here).
#[test]
fn a_call_in_the_wrong_state_fails_with_its_name() {
    let fmu = Fmu::load(&me_fmu("Decay")).unwrap();
    let mut inst = fmu
        .instantiate_me("decay", LogLevel::Quiet, MeOptions::default())
        .unwrap();
    assert!(inst.is_model_exchange());
    let e = inst.do_step(0.0, 0.1).unwrap_err().to_string();
    assert!(
        e.contains("fmi2GetContinuousStates") && e.contains("not allowed in Instantiated"),
        "{e}"
    );
}

#[test]
fn interfaces_are_chosen_by_name_or_refused_by_name() {
    // A Co-Simulation only FMU asked for Model Exchange.
    let mut o = opts(Solver::Bdf, &[]);
    o.interface_type = Some(InterfaceType::ModelExchange);
    let e = Simulation::prepare(&passthrough(), &o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not a Model Exchange FMU"), "{e}");
    // A Model Exchange only FMU asked for Co-Simulation.
    o.interface_type = Some(InterfaceType::CoSimulation);
    let e = Simulation::prepare(&me_fmu("Decay"), &o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no <CoSimulation> element"), "{e}");
}

/// A snapshot restores the FMU and the integrator (the next time event included): the steps
/// after a restore repeat those after the save, value for value.
#[test]
fn snapshots_restore_the_integration() {
    for (id, solver) in [
        ("BouncingBall", Solver::Bdf),
        ("Sampled", Solver::Bdf),
        ("Sampled", Solver::Euler),
        // No inputs, no events: the BDF steps past the communication points (its history is
        // ahead of the FMU's time).
        ("VanDerPol", Solver::Bdf),
    ] {
        assert_steps_repeat_after_restore(&me_fmu(id), solver, &format!("{id} {solver:?}"));
    }
}

/// A value set between steps takes effect at once, also where the BDF had stepped past the
/// communication point (Van der Pol: no inputs, no events): after mu := 3 at t = 5 the run is
/// within the tolerance of a fresh run from the states at t = 5 with mu = 3.
#[test]
fn a_value_set_between_steps_takes_effect_where_the_bdf_stepped_ahead() {
    let build = |starts: &[(&str, f64)], t0: f64| {
        let mut b = SystemBuilder::single_fmu(Fmu::load(&me_fmu("VanDerPol")).unwrap());
        b.model_exchange(MeOptions::default())
            .define_stop_time(true)
            .tolerance(1e-8)
            .start_time(t0)
            .stop_time(6.0)
            .step_size(0.01);
        for (n, v) in starts {
            b.set_text(&format!("{n}={v:?}")).unwrap();
        }
        b.build().unwrap()
    };
    let mut a = build(&[], 0.0);
    a.run_steps(500).unwrap();
    let x = |s: &mut master::System| [s.real("x0").unwrap(), s.real("x1").unwrap()];
    let at5 = x(&mut a);
    a.set_value("mu", master::Value::Real(3.0)).unwrap();
    a.run_steps(100).unwrap();
    assert_eq!(a.time(), 6.0);
    let mut b = build(&[("mu", 3.0), ("x0", at5[0]), ("x1", at5[1])], 5.0);
    b.run_steps(100).unwrap();
    let (xa, xb) = (x(&mut a), x(&mut b));
    for k in 0..2 {
        assert!(
            (xa[k] - xb[k]).abs() < 1e-5,
            "x{k}(6): {} against {}",
            xa[k],
            xb[k]
        );
    }
}

/// SSP 1.0 section 5.3.2: a component with implementation="ModelExchange" is integrated by
/// the master between communication points, next to a Co-Simulation one.
#[test]
fn an_ssp_component_runs_as_model_exchange() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(me_fmu("Sampled"), dir.path().join("Sampled.fmu")).unwrap();
    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="mixed">
  <ssd:System name="sys">
    <ssd:Elements>
      <ssd:Component name="s" source="Sampled.fmu" implementation="ModelExchange">
        <ssd:Connectors><ssd:Connector name="x" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="p" source="Passthrough.fmu" implementation="CoSimulation">
        <ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="s" startConnector="x" endElement="p" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#;
    let path = dir.path().join("mixed.ssd");
    std::fs::write(&path, ssd).unwrap();
    let mut o = opts(Solver::Bdf, &[]);
    o.step_size = Some(0.1);
    o.record = Some(master::RecordSelection::parse("s.x,p.u"));
    // A system's rows are its communication points: no event rows of its components.
    o.model_exchange.record_events = true;
    let mut sim = Simulation::prepare(&path, &o).unwrap();
    let mut r = Results::new();
    assert_eq!(sim.run(&mut r, None).unwrap(), RunEnd::Completed);
    assert_eq!(r.times().len(), 11);
    let x = col(&r, "s.x");
    for (n, x) in x.iter().enumerate() {
        assert!((x - 0.9f64.powi(n as i32)).abs() < 1e-9, "s.x row {n}: {x}");
    }
    // The Co-Simulation component got the Model Exchange one's output (Jacobi: a step late).
    let u = col(&r, "p.u");
    assert_eq!(u[5], x[4]);
}

/// `--isolate`: a Model Exchange instance runs in the child with its integrator, so the rows
/// (event rows too) are the in-process ones bit for bit, for both solvers, and so are the
/// errors (a step size below the minimum, a non-converging event iteration).
#[test]
fn an_isolated_model_exchange_instance_gives_the_in_process_rows_and_errors() {
    let cases: [(&str, &[&str]); 4] = [
        ("BouncingBall", &[]),
        ("Sampled", &[]),
        ("Decay", &["k=0", "q=1"]),
        ("NoConverge", &[]),
    ];
    for (id, starts) in cases {
        for solver in [Solver::Euler, Solver::Bdf] {
            let mut o = opts(solver, starts);
            o.model_exchange.record_events = true;
            let (here, end_here) = run(id, &o);
            o.isolate = isolate_all();
            let (there, end_there) = run(id, &o);
            let what = format!("{id} {solver:?}");
            assert_eq!(
                end_here.map_err(|e| e.to_string()),
                end_there.map_err(|e| e.to_string()),
                "{what}"
            );
            assert_eq!(here.times(), there.times(), "{what}");
            for c in ["h", "v", "x", "u"] {
                if let Some(a) = here.column(c) {
                    let b = col(&there, c);
                    let same = a.iter().zip(&b).all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same && a.len() == b.len(), "{what}: column {c}");
                }
            }
        }
    }
}

/// An `fmi2Error` of the FMU in the child is named as in-process: instance, call, time and
/// the FMU's log line (here a call in a wrong state of FMI 2.0 section 3.2.3).
#[test]
fn an_fmu_error_in_an_isolated_model_exchange_instance_is_named_as_in_process() {
    let fmu = Fmu::load(&me_fmu("Decay")).unwrap();
    let mut here = fmu
        .instantiate_me("decay", LogLevel::Quiet, MeOptions::default())
        .unwrap();
    let mut there = fmu
        .instantiate_isolated_as(
            "decay",
            LogLevel::Quiet,
            &isolate_all(),
            None,
            Some(MeOptions::default()),
        )
        .unwrap();
    assert!(there.is_model_exchange() && there.is_isolated());
    let a = here.do_step(0.0, 0.1).unwrap_err().to_string();
    let b = there.do_step(0.0, 0.1).unwrap_err().to_string();
    assert!(
        a.contains("fmi2GetContinuousStates") && a.contains("not allowed in Instantiated"),
        "{a}"
    );
    assert_eq!(a, b);
}

/// `master validate`'s checks (FMI 2.0 sections 2.2 and 3): a Model Exchange only FMU
/// exports the common and the ME functions, not the Co-Simulation ones, and has no problem.
#[test]
fn model_exchange_only_fmus_validate_without_problems() {
    for id in ["Decay", "BouncingBall", "NoConverge"] {
        let p = master::validate::validate(&me_fmu(id)).problems;
        assert!(p.is_empty(), "{id}: {p:?}");
    }
}

/// FMI 2.0 section 3.2.2: the BDF takes its Jacobian from fmi2GetDirectionalDerivative when
/// the FMU provides it (VanDerPol counts the Jacobians it was asked for); Euler needs none.
#[test]
fn the_bdf_uses_the_fmus_directional_derivatives() {
    // (Explicit Euler at 0.01 s diverges for the stiff mu = 1000.)
    for (solver, mu, used) in [
        (Solver::Bdf, "mu=1000", true),
        (Solver::Euler, "mu=1", false),
    ] {
        let mut o = opts(solver, &[mu]);
        o.record = Some(master::RecordSelection::parse("x0,jacobians"));
        let (r, end) = run("VanDerPol", &o);
        assert_eq!(end.unwrap(), RunEnd::Completed);
        let n = *col(&r, "jacobians").last().unwrap();
        assert_eq!(n > 0.0, used, "{solver:?}: {n} Jacobians");
    }
}
