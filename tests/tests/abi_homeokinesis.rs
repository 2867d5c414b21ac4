//! The shipped controller FMUs through the real C ABI: the checks every FMU must pass
//! (XML = binary, start values, state machine, FMU states, threads, bad arguments).

use fmi2::abi::Fmi2Status;
use system_tests::{checks, Fmu};

const IDS: &[&str] = &["Homeokinesis1", "Homeokinesis15", "Primitives4"];

#[test]
fn xml_equals_binary_and_every_variable_reads_its_start() {
    for id in IDS {
        let f = Fmu::load(id);
        checks::xml_matches_binary(&f);
        checks::all_variables_readable(&f);
    }
}

#[test]
fn state_machine_table() {
    for id in IDS {
        let f = Fmu::load(id);
        let states = [
            "instantiated",
            "initializationMode",
            "stepComplete",
            "terminated",
            "error",
        ];
        let n = checks::state_machine_table(&f, &states, &|s| (checks::reach(&f, s), 0.0));
        assert_eq!(n, states.len() * checks::CALLS.len());
    }
}

#[test]
fn fmu_state_round_trip_is_bit_identical() {
    for id in ["Homeokinesis1", "Primitives4"] {
        checks::state_round_trip(&Fmu::load(id), 0.1);
    }
}

#[test]
fn four_threads_match_sequential() {
    checks::threads_match_sequential(&Fmu::load("Homeokinesis1"), 0.1, 300);
}

#[test]
fn bad_inputs_and_steps_are_errors() {
    let f = Fmu::load("Homeokinesis1");
    let x = f.md.vr("x[1]");
    let y = f.md.vr("y[1]");
    let mut i = f.instantiate("nan");
    i.init(0.0);
    assert_eq!(i.set_real(&[x], &[f64::NAN]), Fmi2Status::Error);
    assert!(i.logged(Fmi2Status::Error, "'x[1]'"), "{:?}", i.log());
    let mut i = f.instantiate("out");
    i.init(0.0);
    assert_eq!(i.set_real(&[y], &[0.5]), Fmi2Status::Error);
    assert!(i.logged(Fmi2Status::Error, "'y[1]'"));
    let mut i = f.instantiate("h");
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.0), Fmi2Status::Error);
    let mut i = f.instantiate("t");
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    assert_eq!(
        i.do_step(0.0, 0.1),
        Fmi2Status::Error,
        "repeated communication point"
    );
    let mut i = f.instantiate("vr");
    i.init(0.0);
    let n = f.md.vars.iter().filter(|v| v.ty == "Real").count() as u32;
    assert_eq!(i.get_real(&[n]).0, Fmi2Status::Error);
    // Fixed parameters can not change after initialization.
    let fixed =
        f.md.vars
            .iter()
            .find(|v| v.causality == "parameter" && v.variability == "fixed" && v.ty == "Real")
            .expect("a fixed Real parameter");
    let mut i = f.instantiate("fixed");
    i.init(0.0);
    let start: f64 = fixed.start.as_deref().unwrap().parse().unwrap();
    assert_eq!(i.set_real(&[fixed.vr], &[start]), Fmi2Status::Error);
    assert!(i.logged(Fmi2Status::Error, &format!("'{}'", fixed.name)));
}

#[test]
fn wrong_guid_is_null_and_logged() {
    let f = Fmu::load("Homeokinesis1");
    let e = f
        .try_instantiate("g", fmi2::abi::FMI2_CO_SIMULATION, "{nope}", true)
        .err()
        .expect("accepted");
    assert!(
        e.iter()
            .any(|m| m.message.contains("{nope}") && m.message.contains(&f.md.guid)),
        "{e:?}"
    );
}
