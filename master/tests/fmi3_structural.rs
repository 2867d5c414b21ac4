//! A structural parameter set as a start value resizes the arrays it sizes (FMI 3.0 section
//! 2.4.7.1: `<Dimension valueReference>` names a structural parameter; section 2.3.3: it is
//! changed in Configuration Mode). The C test FMU `AllTypes3` (tests/test_fmu3_c, `cargo xtask
//! fmus3-c`) has `n_dyn` (UInt64, fixed, start 4, min 1, max 1000) sizing `y_dyn`, with
//! `y_dyn[i] = i*time` (1-based). Its state machine refuses a structural parameter outside
//! Configuration Mode (section 2.3.2) and a get whose nValues is not the array's size, so a run
//! with seven elements shows that the master configured the FMU before initialization.

mod common;
use common::*;
use master::{SystemBuilder, Value};

fn dyn_columns(columns: &[String], prefix: &str) -> Vec<String> {
    columns
        .iter()
        .filter(|c| c.starts_with(prefix))
        .cloned()
        .collect()
}

fn single(n_dyn: &str, isolate: bool) -> SystemBuilder {
    let mut b = SystemBuilder::single_fmu(all_types3());
    b.stop_time(1.0).step_size(0.125);
    b.set_text(&format!("n_dyn={n_dyn}")).unwrap();
    if isolate {
        b.isolate(isolate_all());
    }
    b
}

/// The scalar view, the recorded columns and every value follow n_dyn = 7, in process and
/// isolated (the child configures its instance from the same values).
fn check_resized(isolate: bool) {
    let mut sys = single("7", isolate).build().unwrap();
    let want: Vec<String> = (1..=7).map(|i| format!("y_dyn[{i}]")).collect();
    assert_eq!(dyn_columns(sys.columns(), "y_dyn"), want);
    let r = run_recorded(&mut sys, 4);
    for i in 1..=7 {
        let col = r.column(&format!("y_dyn[{i}]")).unwrap();
        let t = [0.125, 0.25, 0.375, 0.5];
        let expect: Vec<f64> = t.iter().map(|t| i as f64 * t).collect();
        assert_eq!(col, expect.as_slice(), "y_dyn[{i}] = {i}*time");
    }
    // A get of one element reads the whole array with nValues = 7 (FMI 3.0 section 2.2.6.2).
    assert_eq!(sys.real("y_dyn[7]").unwrap(), 3.5);
    assert!(sys.real("y_dyn[8]").is_err());
    assert_eq!(sys.value("n_dyn").unwrap(), Value::Integer(7));
}

#[test]
fn a_structural_parameter_resizes_the_array_in_process() {
    check_resized(false);
}

#[test]
fn a_structural_parameter_resizes_the_array_isolate_all() {
    check_resized(true);
}

#[test]
fn the_start_value_keeps_the_description_size() {
    let mut sys = SystemBuilder::single_fmu(all_types3()).build().unwrap();
    assert_eq!(dyn_columns(sys.columns(), "y_dyn").len(), 4);
    assert_eq!(sys.value("n_dyn").unwrap(), Value::Integer(4));
}

/// A value that does not fit n_dyn (UInt64, min 1, max 1000) is one error naming the FMU,
/// the variable and the value; nothing is instantiated.
#[test]
fn a_value_that_does_not_fit_is_one_named_error() {
    for (value, why) in [
        ("0", "below its minimum 1"),
        ("1001", "above its maximum 1000"),
        ("-3", "outside the range of UInt64"),
        ("2.5", "not an integer"),
    ] {
        let e = single(value, false).build().unwrap_err().to_string();
        assert!(
            e.contains("AllTypes3.fmu")
                && e.contains(&format!("n_dyn = {value}"))
                && e.contains(why),
            "{value}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{e}");
    }
}

/// After initialization a fixed structural parameter cannot change (FMI 3.0 section 2.4.7.4:
/// only in Configuration or Reconfiguration Mode): one error naming FMU, variable and value;
/// its own value again changes nothing.
#[test]
fn a_structural_parameter_set_after_initialization_is_refused() {
    let mut sys = single("7", false).build().unwrap();
    sys.step().unwrap();
    let e = sys
        .set_value("n_dyn", Value::Integer(9))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("AllTypes3.fmu") && e.contains("n_dyn = 9") && e.contains("Configuration Mode"),
        "{e}"
    );
    sys.set_value("n_dyn", Value::Integer(7)).unwrap();
    sys.step().unwrap();
    assert_eq!(sys.real("y_dyn[7]").unwrap(), 7.0 * 0.25);
}

/// Snapshots hold the resized arrays (the FMU state has them, FMI 3.0 section 2.3.8); a
/// snapshot of n_dyn = 7 does not restore into a system with n_dyn = 4.
fn check_snapshot(isolate: bool) {
    let mut sys = single("7", isolate).build().unwrap();
    sys.run_steps(2).unwrap();
    let snap = sys.save_state().unwrap();
    let first = run_recorded(&mut sys, 3);
    sys.restore_state(&snap).unwrap();
    let second = run_recorded(&mut sys, 3);
    assert_eq!(first, second);
    assert_eq!(
        first.column("y_dyn[7]").unwrap(),
        &[7.0 * 0.375, 3.5, 7.0 * 0.625]
    );
    let mut other = single("4", isolate).build().unwrap();
    let e = other.restore_state(&snap).unwrap_err().to_string();
    assert!(e.contains("structural parameters"), "{e}");
}

#[test]
fn a_snapshot_restores_the_resized_arrays_in_process() {
    check_snapshot(false);
}

#[test]
fn a_snapshot_restores_the_resized_arrays_isolate_all() {
    check_snapshot(true);
}

/// In a system each component has its own sizes: a's seventh element feeds b's input, and a
/// connection to an element that b's n_dyn = 2 leaves out is an error naming the file, the
/// component and the variable.
#[test]
fn components_are_connected_by_the_elements_they_have() {
    let fmu = all_types3();
    let mut b = SystemBuilder::new();
    b.component("a", fmu.clone()).component("b", fmu.clone());
    b.set("a", "n_dyn", Value::Integer(7))
        .set("b", "n_dyn", Value::Integer(2));
    b.connect("a", "y_dyn[7]", "b", "u_Float64");
    b.stop_time(1.0).step_size(0.125);
    let mut sys = b.build().unwrap();
    let cols = sys.columns().to_vec();
    assert_eq!(dyn_columns(&cols, "a.y_dyn").len(), 7);
    assert_eq!(dyn_columns(&cols, "b.y_dyn").len(), 2);
    let r = run_recorded(&mut sys, 3);
    // Jacobi: b's input is a's output of the step before: 7*t; y_Float64 = u + 0.1*n.
    let y = r.column("b.y_Float64").unwrap();
    for (k, t) in [0.0, 0.125, 0.25].iter().enumerate() {
        assert_eq!(y[k], 7.0 * t + 0.1 * (k + 1) as f64, "step {}", k + 1);
    }

    let mut bad = SystemBuilder::new();
    bad.component("a", fmu.clone()).component("b", fmu);
    bad.set("b", "n_dyn", Value::Integer(2));
    bad.connect("b", "y_dyn[4]", "a", "u_Float64");
    let e = bad.build().unwrap_err().to_string();
    assert!(
        e.contains("component b (FMU AllTypes3)")
            && e.contains("y_dyn[4]")
            && e.contains("n_dyn = 2"),
        "{e}"
    );
}

/// `fmi3Reset` gives every variable its start value, structural parameters too (FMI 3.0
/// section 2.3.1): the instance of a configured FMU is configured again, so the next run has
/// the same seven elements (AllTypes3 refuses a get of nValues 7 from a 4-element array).
#[test]
fn an_instance_is_configured_again_after_reset() {
    let fmu = all_types3().configured(&[(210, 7)]).unwrap();
    assert_eq!(fmu.structural_values(), &[(210, 7)]);
    let vr = fmu.md.variable("y_dyn[7]").unwrap().value_reference;
    let mut inst = fmu.instantiate("a", master::LogLevel::Quiet).unwrap();
    for run in 0..2 {
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        inst.do_step(0.0, 0.5).unwrap();
        let mut out = [0.0];
        inst.get_real(&[vr], &mut out).unwrap();
        assert_eq!(out[0], 3.5, "run {run}");
        inst.reset().unwrap();
    }
    // The unconfigured FMU keeps the description's size.
    assert!(all_types3().md.variable("y_dyn[7]").is_none());
}
