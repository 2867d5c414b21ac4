//! The export layer through the real C ABI, on the test FMU `Passthrough` (and `Counter`, the
//! second model of the same binary): state machine, argument checks, logging, FMU states,
//! fault injection, threads.

use fmi2::abi::*;
use std::ptr::{null, null_mut};
use system_tests::checks::{self, legal};
use system_tests::{status, Fmi2Functions, Fmu, Instance};

fn fmu() -> Fmu {
    Fmu::load("Passthrough")
}

/// A Passthrough instance with a fault injected (`fault_call`, `fault_status`, `fault_time`).
fn faulty<'a>(fmu: &'a Fmu, call: &str, st: &str, at: f64) -> Instance<'a> {
    let mut i = fmu.instantiate("faulty");
    let (c, s, t) = (i.vr("fault_call"), i.vr("fault_status"), i.vr("fault_time"));
    // fault_time first: a setReal fault must not fire on this set.
    assert_eq!(i.set_real(&[t], &[at]), Fmi2Status::Ok);
    assert_eq!(
        i.set_string(&[c, s], &[call, st]),
        Fmi2Status::Ok,
        "{:?}",
        i.log()
    );
    i
}

#[test]
fn xml_of_zip_equals_binary_and_variables_read_back_their_start() {
    let f = fmu();
    checks::xml_matches_binary(&f);
    checks::all_variables_readable(&f);
    let c = Fmu::load("Counter");
    checks::xml_matches_binary(&c);
    checks::all_variables_readable(&c);
    let d = Fmu::load("Decay");
    checks::xml_matches_binary(&d);
    checks::all_variables_readable(&d);
    let single = Fmu::load("Single");
    checks::xml_matches_binary(&single);
    checks::all_variables_readable(&single);
    assert!(single
        .xml
        .contains(r#"canBeInstantiatedOnlyOncePerProcess="true""#));
    // The binary holds the four models, in the order of export_fmus!.
    let xmls = f.binary_model_descriptions();
    assert_eq!(xmls.len(), 4);
    assert_eq!(xmls[0], f.xml);
    assert_eq!(xmls[1], c.xml);
    assert_eq!(xmls[2], d.xml);
    assert_eq!(xmls[3], single.xml);
    assert!(
        d.xml.contains(r#"stepSize="0.1" tolerance="1e-6"/>"#),
        "{}",
        d.xml
    );
    // The string start with XML special characters and a '%' survives XML and ABI.
    let mut i = f.instantiate("s");
    i.setup(0.0, None);
    i.enter_init();
    assert_eq!(i.get_string(&[i.vr("label")]).1[0], "50% <test> & \"x\"");
}

#[test]
fn types_platform_and_version() {
    let f = fmu();
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr((f.f.get_types_platform)())
                .to_str()
                .unwrap(),
            "default"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr((f.f.get_version)())
                .to_str()
                .unwrap(),
            "2.0"
        );
    }
    // All 34 functions are exported.
    for name in Fmi2Functions::ALL_NAMES {
        let sym = format!("{name}\0");
        assert!(
            unsafe { f.lib.get::<*const ()>(sym.as_bytes()) }.is_ok(),
            "{name} missing"
        );
    }
    assert_eq!(Fmi2Functions::ALL_NAMES.len(), 34);
}

#[test]
fn passthrough_computes_and_tunable_parameters_change_between_steps() {
    let f = fmu();
    let mut i = f.instantiate("calc");
    let (u, y, gain, offset, gain2, steps) = (
        i.vr("u"),
        i.vr("y"),
        i.vr("gain"),
        i.vr("offset"),
        i.vr("gain2"),
        i.vr("steps"),
    );
    i.set_real(&[gain], &[3.0]);
    i.init(1.5);
    assert_eq!(i.get_real(&[gain2]).1[0], 6.0, "calculated parameter");
    assert_eq!(i.set_real(&[u], &[2.0]), Fmi2Status::Ok);
    assert_eq!(i.do_step(1.5, 0.5), Fmi2Status::Ok);
    assert_eq!(i.get_real(&[y]).1[0], 6.0);
    assert_eq!(
        i.set_real(&[gain, offset], &[-1.0, 0.5]),
        Fmi2Status::Ok,
        "tunable in stepComplete: {:?}",
        i.log()
    );
    assert_eq!(i.do_step(2.0, 0.25), Fmi2Status::Ok);
    assert_eq!(i.get_real(&[y]).1[0], -1.5);
    assert_eq!(i.get_integer(&[steps]).1[0], 2);
    assert_eq!(i.get_real(&[i.vr("time")]).1[0], 2.25);
    // Booleans and integers pass through too.
    let (k, k_out, flag, flag_out) = (i.vr("k"), i.vr("k_out"), i.vr("flag"), i.vr("flag_out"));
    assert_eq!(i.set_integer(&[k], &[-4]), Fmi2Status::Ok);
    assert_eq!(i.set_boolean(&[flag], &[false]), Fmi2Status::Ok);
    assert_eq!(i.do_step(2.25, 0.25), Fmi2Status::Ok);
    assert_eq!(i.get_integer(&[k_out]).1, vec![-4]);
    assert_eq!(i.get_boolean(&[flag_out]).1, vec![true]);
    // Reset: back to instantiated and start values.
    assert_eq!(i.reset(), Fmi2Status::Ok);
    i.init(0.0);
    assert_eq!(i.get_real(&[gain]).1[0], 1.0);
    assert_eq!(i.get_integer(&[steps]).1[0], 0);
    assert_eq!(i.terminate(), Fmi2Status::Ok);
    assert_eq!(
        i.get_integer(&[steps]).1[0],
        0,
        "Get is legal in terminated"
    );
}

/// An instance in `state` and the communication point to step from. Faults reach stepFailed
/// (doStep discard), error (doStep error) and fatal (doStep fatal).
fn reach<'a>(f: &'a Fmu, state: &str) -> (Instance<'a>, f64) {
    let fault = |st: &str| {
        let mut i = faulty(f, "doStep", st, 0.0);
        i.init(0.0);
        let s = i.do_step(0.0, 0.1);
        i.clear_log();
        (i, s)
    };
    match state {
        "stepFailed" => {
            let (i, s) = fault("discard");
            assert_eq!(s, Fmi2Status::Discard);
            (i, 0.0)
        }
        "error" => {
            let (i, s) = fault("error");
            assert_eq!(s, Fmi2Status::Error);
            (i, 0.0)
        }
        "fatal" => {
            let (i, s) = fault("fatal");
            assert_eq!(s, Fmi2Status::Fatal);
            (i, 0.0)
        }
        s => (checks::reach(f, s), 0.0),
    }
}

#[test]
fn state_machine_every_illegal_call_is_an_error_with_a_log_line() {
    let f = fmu();
    let states = [
        "instantiated",
        "initializationMode",
        "stepComplete",
        "stepFailed",
        "terminated",
        "error",
        "fatal",
    ];
    let n = checks::state_machine_table(&f, &states, &|s| reach(&f, s));
    assert_eq!(n, states.len() * checks::CALLS.len());
    let illegal = states
        .iter()
        .flat_map(|s| checks::CALLS.iter().map(move |c| (s, c)))
        .filter(|(s, c)| !legal(s, c))
        .count();
    assert!(illegal > 40, "{illegal}");
}

#[test]
fn an_illegal_call_changes_nothing() {
    let f = fmu();
    let mut i = f.instantiate("x");
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Error);
    assert_eq!(i.exit_init(), Fmi2Status::Error);
    assert_eq!(i.get_real(&[0]).0, Fmi2Status::Error);
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    assert_eq!(i.setup(0.0, None), Fmi2Status::Error);
    assert_eq!(i.do_step(0.1, 0.1), Fmi2Status::Ok, "still in stepComplete");
}

/// Runs `bad` on a fresh initialized instance: fmi2Error, a log line containing `needle`, and
/// the instance is in state error afterwards (doStep illegal, Get legal).
fn expect_error(
    f: &Fmu,
    what: &str,
    needle: &str,
    init: bool,
    bad: impl FnOnce(&mut Instance) -> Fmi2Status,
) {
    let mut i = f.instantiate(what);
    if init {
        i.init(0.0);
    }
    let s = bad(&mut i);
    assert_eq!(s, Fmi2Status::Error, "{what}: {:?}", i.log());
    assert!(
        i.logged(Fmi2Status::Error, needle),
        "{what}: no error log with '{needle}': {:?}",
        i.log()
    );
    if init {
        assert_eq!(
            i.do_step(0.0, 0.1),
            Fmi2Status::Error,
            "{what}: not in state error"
        );
        assert!(i.logged(Fmi2Status::Error, "not allowed in state error"));
    }
    assert_eq!(
        i.get_real(&[0]).0,
        Fmi2Status::Ok,
        "{what}: Get must stay legal"
    );
}

#[test]
fn bad_arguments_are_errors_naming_the_variable_or_value() {
    let f = fmu();
    let md = &f.md;
    let (u, y, gain, gain2, time, fault_time) = (
        md.vr("u"),
        md.vr("y"),
        md.vr("gain"),
        md.vr("gain2"),
        md.vr("time"),
        md.vr("fault_time"),
    );
    let (k, steps, fault_call, flag_out) = (
        md.vr("k"),
        md.vr("steps"),
        md.vr("fault_call"),
        md.vr("flag_out"),
    );
    expect_error(&f, "unknown vr", "unknown value reference 99", true, |i| {
        i.get_real(&[99]).0
    });
    expect_error(
        &f,
        "unknown vr set",
        "unknown value reference 1000",
        true,
        |i| i.set_real(&[u, 1000], &[1.0, 1.0]),
    );
    // vr 5 is a Real ('time') but there are only 3 Integers.
    expect_error(&f, "wrong type", "unknown value reference 5", true, |i| {
        i.get_integer(&[5]).0
    });
    expect_error(&f, "NaN input", "'u'", true, |i| {
        i.set_real(&[u], &[f64::NAN])
    });
    expect_error(&f, "Inf input", "inf", true, |i| {
        i.set_real(&[u], &[f64::INFINITY])
    });
    expect_error(&f, "NaN parameter", "'gain'", false, |i| {
        i.set_real(&[gain], &[f64::NAN])
    });
    expect_error(&f, "h = 0", "communicationStepSize 0", true, |i| {
        i.do_step(0.0, 0.0)
    });
    expect_error(&f, "h < 0", "communicationStepSize -0.1", true, |i| {
        i.do_step(0.0, -0.1)
    });
    expect_error(&f, "h NaN", "communicationStepSize NaN", true, |i| {
        i.do_step(0.0, f64::NAN)
    });
    expect_error(
        &f,
        "wrong point",
        "currentCommunicationPoint 0.2",
        true,
        |i| {
            assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
            i.do_step(0.2, 0.1)
        },
    );
    expect_error(
        &f,
        "fixed parameter after init",
        "'fault_time'",
        true,
        |i| i.set_real(&[fault_time], &[1.0]),
    );
    expect_error(
        &f,
        "fixed string parameter after init",
        "fixed parameter",
        true,
        |i| i.set_string(&[fault_call], &["doStep"]),
    );
    expect_error(&f, "output", "'y' (vr 1) is an output", true, |i| {
        i.set_real(&[y], &[1.0])
    });
    expect_error(&f, "output before init", "is an output", false, |i| {
        i.set_integer(&[steps], &[1])
    });
    expect_error(&f, "bool output", "'flag_out'", false, |i| {
        i.set_boolean(&[flag_out], &[true])
    });
    expect_error(
        &f,
        "calculated parameter",
        "calculated parameter",
        false,
        |i| i.set_real(&[gain2], &[1.0]),
    );
    expect_error(&f, "local", "local variable", true, |i| {
        i.set_real(&[time], &[1.0])
    });
    expect_error(
        &f,
        "parameter out of range",
        "value 1000 of 'gain'",
        false,
        |i| i.set_real(&[gain], &[1000.0]),
    );
    expect_error(&f, "input out of range", "value 6 of 'k'", true, |i| {
        i.set_integer(&[k], &[6])
    });
    expect_error(&f, "null vr array", "vr is NULL", true, |i| {
        status(unsafe { (i.fmu.f.get_real)(i.c, null(), 2, [0.0; 2].as_mut_ptr()) })
    });
    expect_error(&f, "null value array", "value is NULL", true, |i| {
        status(unsafe { (i.fmu.f.set_real)(i.c, [0u32].as_ptr(), 1, null()) })
    });
    expect_error(&f, "null string", "is NULL", true, |i| {
        status(unsafe { (i.fmu.f.set_string)(i.c, [2u32].as_ptr(), 1, [null()].as_ptr()) })
    });
    expect_error(&f, "past stop time", "stopTime", false, |i| {
        i.setup(0.0, Some(1.0));
        i.enter_init();
        i.exit_init();
        assert_eq!(i.do_step(0.0, 0.9), Fmi2Status::Ok);
        i.do_step(0.9, 0.2)
    });
    // A failing set changes nothing, not even the valid elements before the bad one.
    let mut i = f.instantiate("atomic");
    i.init(0.0);
    assert_eq!(i.set_real(&[u, y], &[5.0, 1.0]), Fmi2Status::Error);
    assert_eq!(i.get_real(&[u]).1[0], 0.0);
    // Zero-length calls with NULL arrays are fine.
    let mut i = f.instantiate("empty");
    i.init(0.0);
    assert_eq!(
        status(unsafe { (i.fmu.f.get_real)(i.c, null(), 0, null_mut()) }),
        Fmi2Status::Ok
    );
    assert_eq!(
        status(unsafe { (i.fmu.f.set_real)(i.c, null(), 0, null()) }),
        Fmi2Status::Ok
    );
}

#[test]
fn null_and_garbage_components_are_errors_not_crashes() {
    let f = fmu();
    let garbage: Vec<u64> = vec![0x1234_5678; 64];
    for c in [null_mut(), garbage.as_ptr() as Fmi2Component] {
        let ff = &f.f;
        let mut x = [0.0f64; 1];
        let mut n = [0i32; 1];
        let mut s: Fmi2FmuState = null_mut();
        let mut size = 0usize;
        unsafe {
            let e = Fmi2Status::Error as i32;
            assert_eq!((ff.set_debug_logging)(c, 1, 0, null()), e);
            assert_eq!((ff.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), e);
            assert_eq!((ff.enter_initialization_mode)(c), e);
            assert_eq!((ff.exit_initialization_mode)(c), e);
            assert_eq!((ff.terminate)(c), e);
            assert_eq!((ff.reset)(c), e);
            assert_eq!((ff.get_real)(c, [0].as_ptr(), 1, x.as_mut_ptr()), e);
            assert_eq!((ff.get_integer)(c, [0].as_ptr(), 1, n.as_mut_ptr()), e);
            assert_eq!((ff.get_boolean)(c, [0].as_ptr(), 1, n.as_mut_ptr()), e);
            assert_eq!(
                (ff.get_string)(c, [0].as_ptr(), 1, [null()].as_mut_ptr()),
                e
            );
            assert_eq!((ff.set_real)(c, [0].as_ptr(), 1, x.as_ptr()), e);
            assert_eq!((ff.set_integer)(c, [0].as_ptr(), 1, n.as_ptr()), e);
            assert_eq!((ff.set_boolean)(c, [0].as_ptr(), 1, n.as_ptr()), e);
            assert_eq!(
                (ff.set_string)(c, [0].as_ptr(), 1, [c"a".as_ptr()].as_ptr()),
                e
            );
            assert_eq!((ff.do_step)(c, 0.0, 0.1, 1), e);
            assert_eq!((ff.get_fmu_state.unwrap())(c, &mut s), e);
            assert_eq!((ff.set_fmu_state.unwrap())(c, s), e);
            assert_eq!((ff.free_fmu_state.unwrap())(c, &mut s), e);
            assert_eq!((ff.serialized_fmu_state_size.unwrap())(c, s, &mut size), e);
            assert_eq!((ff.serialize_fmu_state.unwrap())(c, s, null_mut(), 0), e);
            assert_eq!(
                (ff.de_serialize_fmu_state.unwrap())(c, null(), 0, &mut s),
                e
            );
            assert_eq!(
                (ff.get_directional_derivative.unwrap())(
                    c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    null_mut()
                ),
                e
            );
            assert_eq!(
                (ff.set_real_input_derivatives.unwrap())(c, null(), 0, null(), null()),
                e
            );
            assert_eq!(
                (ff.get_real_output_derivatives.unwrap())(c, null(), 0, null(), null_mut()),
                e
            );
            assert_eq!((ff.cancel_step.unwrap())(c), e);
            assert_eq!((ff.get_status.unwrap())(c, 0, &mut n[0]), e);
            assert_eq!((ff.get_real_status.unwrap())(c, 2, &mut x[0]), e);
            assert_eq!((ff.get_integer_status.unwrap())(c, 0, &mut n[0]), e);
            assert_eq!((ff.get_boolean_status.unwrap())(c, 3, &mut n[0]), e);
            assert_eq!((ff.get_string_status.unwrap())(c, 1, &mut [null()][0]), e);
            (ff.free_instance)(c);
        }
    }
}

#[test]
fn wrong_guid_model_exchange_and_null_arguments_give_null_and_a_log() {
    let f = fmu();
    let e = f
        .try_instantiate(
            "g",
            FMI2_CO_SIMULATION,
            "{00000000-0000-0000-0000-000000000000}",
            true,
        )
        .err()
        .expect("wrong GUID accepted");
    let msg = &e
        .iter()
        .find(|m| m.status == Fmi2Status::Error as i32)
        .expect("no error logged")
        .message;
    assert!(
        msg.contains("{00000000-0000-0000-0000-000000000000}"),
        "{msg}"
    );
    assert!(
        msg.contains(&f.md.guid),
        "log must list the known GUIDs: {msg}"
    );
    assert!(msg.contains("Counter"), "{msg}");
    let e = f
        .try_instantiate("me", FMI2_MODEL_EXCHANGE, &f.md.guid, false)
        .err()
        .expect("ModelExchange accepted");
    assert!(
        e.iter()
            .any(|m| m.status == Fmi2Status::Error as i32 && m.message.contains("Co-Simulation")),
        "{e:?}"
    );
    // Counter's GUID from the Passthrough zip's binary: the same binary dispatches.
    let c = Fmu::load("Counter");
    let mut i = f
        .try_instantiate("counter", FMI2_CO_SIMULATION, &c.md.guid, true)
        .expect("Counter GUID rejected");
    let (n0, n) = (c.md.vr("n0"), c.md.vr("n"));
    assert_eq!(i.set_integer(&[n0], &[5]), Fmi2Status::Ok);
    i.init(0.0);
    i.do_step(0.0, 1.0);
    i.do_step(1.0, 1.0);
    assert_eq!(i.get_integer(&[n]).1, vec![7]);
    // NULL callbacks, name, GUID: NULL, no crash.
    let rec = system_tests::Recorder::new();
    let cb = rec.callbacks();
    let guid = std::ffi::CString::new(f.md.guid.clone()).unwrap();
    unsafe {
        assert!((f.f.instantiate)(c"a".as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0).is_null());
        assert!((f.f.instantiate)(null(), 1, guid.as_ptr(), null(), &cb, 0, 0).is_null());
        assert!((f.f.instantiate)(c"a".as_ptr(), 1, null(), null(), &cb, 0, 0).is_null());
        // No resource location and a NULL logger are fine.
        let no_logger = Fmi2CallbackFunctions { logger: None, ..cb };
        let c = (f.f.instantiate)(c"a".as_ptr(), 1, guid.as_ptr(), null(), &no_logger, 0, 1);
        assert!(!c.is_null());
        assert_eq!(
            (f.f.do_step)(c, 0.0, 0.1, 0),
            Fmi2Status::Error as i32,
            "illegal, logged to nobody"
        );
        (f.f.free_instance)(c);
        // A non-file URI is fine too.
        let c = (f.f.instantiate)(
            c"a".as_ptr(),
            1,
            guid.as_ptr(),
            c"http://x/y".as_ptr(),
            &cb,
            0,
            1,
        );
        assert!(!c.is_null());
        (f.f.free_instance)(c);
    }
    assert!(rec
        .messages()
        .iter()
        .any(|m| m.message.contains("instanceName is NULL")));
    assert!(rec
        .messages()
        .iter()
        .any(|m| m.message.contains("fmuGUID is NULL")));
}

#[test]
fn thousand_instantiate_free_cycles() {
    let f = fmu();
    let rss = || {
        std::fs::read_to_string("/proc/self/statm")
            .ok()
            .and_then(|s| s.split_whitespace().nth(1)?.parse::<u64>().ok())
            .unwrap_or(0)
            * 4096
    };
    let before = rss();
    for k in 0..1000 {
        let mut i = f.instantiate(&format!("cycle{k}"));
        i.init(0.0);
        assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
        let mut s = i.get_state();
        i.free_state(&mut s);
    }
    let grown = rss().saturating_sub(before);
    assert!(
        grown < 16 << 20,
        "RSS grew by {grown} bytes over 1000 cycles"
    );
}

#[test]
fn four_threads_match_sequential_runs() {
    let f = fmu();
    checks::threads_match_sequential(&f, 0.1, 200);
}

#[test]
fn fmu_state_round_trip_and_corrupted_buffers() {
    let f = fmu();
    checks::state_round_trip(&f, 0.1);
    // A Counter state is foreign to Passthrough.
    let c = Fmu::load("Counter");
    let mut ci = c.instantiate("c");
    let s = ci.get_state();
    let bytes = ci.serialize_state(s);
    let mut p = f.instantiate("p");
    assert_eq!(p.deserialize_state(&bytes).0, Fmi2Status::Error);
    assert!(p.logged(Fmi2Status::Error, &c.md.guid), "{:?}", p.log());
    // A state pointer of another model is rejected by fmi2SetFMUstate too.
    let mut p = f.instantiate("p2");
    assert_eq!(p.set_state(s), Fmi2Status::Error);
    // The state machine state is part of the FMU state: restoring a stepComplete state leaves
    // error; restoring an instantiated state leaves stepComplete.
    let mut i = f.instantiate("restore");
    let s0 = i.get_state();
    i.init(0.0);
    let s1 = i.get_state();
    assert_eq!(i.do_step(0.0, -1.0), Fmi2Status::Error);
    assert_eq!(i.set_state(s1), Fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok, "{:?}", i.log());
    assert_eq!(i.set_state(s0), Fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Error);
    assert_eq!(i.enter_init(), Fmi2Status::Ok);
    // Overwriting an existing state with fmi2GetFMUstate.
    let mut s = s1;
    let st = status(unsafe { (i.fmu.f.get_fmu_state.unwrap())(i.c, &mut s) });
    assert_eq!(st, Fmi2Status::Ok);
    assert_eq!(s, s1, "an existing state is overwritten in place");
    // Double free is detected (best effort: the pointer was set to NULL).
    let mut a = s0;
    assert_eq!(i.free_state(&mut a), Fmi2Status::Ok);
    assert!(a.is_null());
    assert_eq!(
        i.free_state(&mut a),
        Fmi2Status::Ok,
        "freeing NULL is a no-op"
    );
}

#[test]
fn panic_in_the_model_is_fatal_not_an_abort() {
    let f = fmu();
    for (call, init) in [
        ("doStep", true),
        ("getReal", true),
        ("setReal", false),
        ("exitInitializationMode", false),
        ("enterInitializationMode", false),
    ] {
        let mut i = faulty(&f, call, "panic", 0.0);
        let u = i.vr("u");
        let s = match call {
            "doStep" => {
                i.init(0.0);
                i.do_step(0.0, 0.1)
            }
            "getReal" => {
                i.init(0.0);
                i.get_real(&[u]).0
            }
            "setReal" => i.set_real(&[u], &[1.0]),
            "exitInitializationMode" => {
                i.setup(0.0, None);
                i.enter_init();
                i.exit_init()
            }
            _ => i.enter_init(),
        };
        let _ = init;
        assert_eq!(s, Fmi2Status::Fatal, "{call}: {:?}", i.log());
        assert!(
            i.logged(Fmi2Status::Fatal, "panic"),
            "{call}: {:?}",
            i.log()
        );
        assert!(i.logged(
            Fmi2Status::Fatal,
            &format!("injected fault in fmi2{}", &{
                let mut c = call.chars();
                c.next().unwrap().to_uppercase().collect::<String>() + c.as_str()
            })
        ));
        // Fatal: everything but FreeInstance fails.
        assert_eq!(i.get_real(&[u]).0, Fmi2Status::Error);
        assert_eq!(i.reset(), Fmi2Status::Error);
        assert_eq!(i.set_debug_logging(true, &[]), Fmi2Status::Error);
    }
}

#[test]
fn injected_warning_discard_error_fatal() {
    let f = fmu();
    // Warning at a later time: the first steps are OK, the step at t >= 0.25 warns, once.
    let mut i = faulty(&f, "doStep", "warning", 0.25);
    i.init(0.0);
    let mut got = Vec::new();
    for k in 0..6 {
        got.push(i.do_step(k as f64 * 0.1, 0.1));
    }
    use Fmi2Status::{Ok, Warning};
    assert_eq!(got, vec![Ok, Ok, Ok, Warning, Ok, Ok], "{:?}", i.log());
    assert!(i.log().iter().any(|m| m.status == 1
        && m.category == "logStatusWarning"
        && m.message.contains("t = 0.30")));

    // Warning from a getReal hook.
    let mut i = faulty(&f, "getReal", "warning", 0.0);
    i.init(0.0);
    assert_eq!(i.get_real(&[0]).0, Fmi2Status::Warning);
    assert_eq!(i.get_real(&[0]).0, Fmi2Status::Ok);

    // Discard: stepFailed; last successful time; terminated status; restore and go on.
    let mut i = faulty(&f, "doStep", "discard", 0.1);
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    let s = i.get_state();
    assert_eq!(i.do_step(0.1, 0.1), Fmi2Status::Discard);
    assert!(i.logged(Fmi2Status::Discard, "injected fault in fmi2DoStep"));
    let mut t = -1.0;
    assert_eq!(
        status(unsafe {
            (i.fmu.f.get_real_status.unwrap())(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        }),
        Fmi2Status::Ok
    );
    assert_eq!(t, 0.1);
    let mut b = -1;
    assert_eq!(
        status(unsafe { (i.fmu.f.get_boolean_status.unwrap())(i.c, FMI2_TERMINATED, &mut b) }),
        Fmi2Status::Ok
    );
    // A plain Discard asks for a retry with a smaller step (FMI 2.0, 4.2.3): not terminated.
    assert_eq!(b, FMI2_FALSE);
    let mut st = -1;
    assert_eq!(
        status(unsafe { (i.fmu.f.get_status.unwrap())(i.c, FMI2_DO_STEP_STATUS, &mut st) }),
        Fmi2Status::Discard
    );
    assert_eq!(
        i.do_step(0.1, 0.1),
        Fmi2Status::Error,
        "doStep is illegal in stepFailed"
    );
    assert_eq!(i.set_state(s), Fmi2Status::Ok);
    // The restored model has not fired yet: it fires again (the fault is part of the state).
    assert_eq!(i.do_step(0.1, 0.1), Fmi2Status::Discard);
    assert_eq!(i.terminate(), Fmi2Status::Ok);

    // Discard to end the simulation: fmi2Terminated true, at the last successful time.
    let mut i = faulty(&f, "doStep", "terminate", 0.2);
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    assert_eq!(i.do_step(0.1, 0.1), Fmi2Status::Ok);
    assert_eq!(i.do_step(0.2, 0.1), Fmi2Status::Discard);
    let mut b = -1;
    assert_eq!(
        status(unsafe { (i.fmu.f.get_boolean_status.unwrap())(i.c, FMI2_TERMINATED, &mut b) }),
        Fmi2Status::Ok
    );
    assert_eq!(b, FMI2_TRUE);
    let mut t = -1.0;
    assert_eq!(
        status(unsafe {
            (i.fmu.f.get_real_status.unwrap())(i.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        }),
        Fmi2Status::Ok
    );
    assert_eq!(t, 0.2);
    assert_eq!(i.terminate(), Fmi2Status::Ok);

    // Error at exitInitializationMode: state error; Reset recovers.
    let mut i = faulty(&f, "exitInitializationMode", "error", 0.0);
    i.setup(0.0, None);
    i.enter_init();
    assert_eq!(i.exit_init(), Fmi2Status::Error);
    assert!(i.logged(
        Fmi2Status::Error,
        "injected fault in fmi2ExitInitializationMode"
    ));
    assert_eq!(i.get_real(&[0]).0, Fmi2Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Error);
    assert_eq!(i.reset(), Fmi2Status::Ok);
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);

    // Error in setReal: the value is not written.
    let mut i = faulty(&f, "setReal", "error", 0.0);
    let u = i.vr("u");
    assert_eq!(i.set_real(&[u], &[3.0]), Fmi2Status::Error);
    i.enter_init();
    assert_eq!(i.get_real(&[u]).1[0], 0.0);

    // Fatal in doStep.
    let mut i = faulty(&f, "doStep", "fatal", 0.0);
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Fatal);
    assert!(i.logged(Fmi2Status::Fatal, "injected fault"));

    // A bad fault_status is rejected at initialization, naming the parameter.
    let mut i = faulty(&f, "doStep", "explode", 0.0);
    i.setup(0.0, None);
    i.enter_init();
    assert_eq!(i.exit_init(), Fmi2Status::Error);
    assert!(i.logged(Fmi2Status::Error, "fault_status"));
}

#[test]
fn debug_logging_categories() {
    let f = fmu();
    // Logging off at instantiation: the model's logPassthrough messages are not forwarded.
    let mut i = f
        .try_instantiate("quiet", FMI2_CO_SIMULATION, &f.md.guid, false)
        .unwrap();
    i.init(0.0);
    assert!(
        i.log().iter().all(|m| m.category != "logPassthrough"),
        "{:?}",
        i.log()
    );
    // Errors are forwarded even with logging off.
    assert_eq!(i.exit_init(), Fmi2Status::Error);
    assert!(i.logged(
        Fmi2Status::Error,
        "fmi2ExitInitializationMode is not allowed in state stepComplete"
    ));
    // 0 categories = all.
    let mut i = f
        .try_instantiate("all", FMI2_CO_SIMULATION, &f.md.guid, false)
        .unwrap();
    assert_eq!(i.set_debug_logging(true, &[]), Fmi2Status::Ok);
    i.init(0.0);
    assert!(
        i.log()
            .iter()
            .any(|m| m.category == "logPassthrough" && m.message == "initialized at t = 0"),
        "{:?}",
        i.log()
    );
    assert!(
        i.log().iter().any(|m| m.category == "logEvents"),
        "{:?}",
        i.log()
    );
    // Only one category.
    let mut i = f
        .try_instantiate("one", FMI2_CO_SIMULATION, &f.md.guid, false)
        .unwrap();
    assert_eq!(
        i.set_debug_logging(true, &["logPassthrough"]),
        Fmi2Status::Ok
    );
    i.init(0.0);
    assert!(i.log().iter().any(|m| m.category == "logPassthrough"));
    assert!(
        i.log().iter().all(|m| m.category != "logEvents"),
        "{:?}",
        i.log()
    );
    // Switched off again.
    assert_eq!(i.set_debug_logging(false, &[]), Fmi2Status::Ok);
    i.clear_log();
    assert_eq!(i.reset(), Fmi2Status::Ok);
    i.init(0.0);
    assert!(i.log().is_empty(), "{:?}", i.log());
    // Unknown category: an error naming it.
    let mut i = f.instantiate("unknown");
    assert_eq!(
        i.set_debug_logging(true, &["logAll", "logNonsense"]),
        Fmi2Status::Error
    );
    assert!(i.logged(Fmi2Status::Error, "'logNonsense'"));
    // A '%' in a message arrives verbatim (the logger is called with "%s").
    let i = f.instantiate("percent");
    assert!(
        i.log()
            .iter()
            .any(|m| m.message == "instantiated (100% fine)"),
        "{:?}",
        i.log()
    );
    assert!(i.log().iter().all(|m| m.instance == "percent"));
    // The categories of the XML are the standard ones plus the model's.
    for c in [
        "logEvents",
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
        "logAll",
        "logPassthrough",
    ] {
        assert!(f.md.log_categories.iter().any(|x| x == c), "{c}");
    }
}

#[test]
fn unsupported_functions_are_errors_with_a_log_line() {
    let f = fmu();
    let mut i = f.instantiate("u");
    i.init(0.0);
    let s = unsafe {
        (f.f.get_directional_derivative.unwrap())(i.c, null(), 0, null(), 0, null(), null_mut())
    };
    assert_eq!(status(s), Fmi2Status::Error);
    assert!(i.logged(
        Fmi2Status::Error,
        "fmi2GetDirectionalDerivative is not supported"
    ));
    let mut i = f.instantiate("c");
    i.init(0.0);
    assert_eq!(
        status(unsafe { (f.f.cancel_step.unwrap())(i.c) }),
        Fmi2Status::Error
    );
    assert!(i.logged(Fmi2Status::Error, "fmi2CancelStep is not supported"));
    let mut i = f.instantiate("s");
    i.init(0.0);
    let mut x = 0;
    assert_eq!(
        status(unsafe { (f.f.get_integer_status.unwrap())(i.c, FMI2_DO_STEP_STATUS, &mut x) }),
        Fmi2Status::Discard
    );
    assert_eq!(
        status(unsafe { (f.f.get_integer_status.unwrap())(i.c, 17, &mut x) }),
        Fmi2Status::Error
    );
}

#[test]
fn get_string_pointers_stay_valid_until_the_next_call() {
    let f = fmu();
    let mut i = f.instantiate("str");
    let (label, fc, fs) = (i.vr("label"), i.vr("fault_call"), i.vr("fault_status"));
    i.init(0.0);
    let mut out: [Fmi2String; 3] = [null(); 3];
    assert_eq!(
        status(unsafe { (f.f.get_string)(i.c, [label, fc, fs].as_ptr(), 3, out.as_mut_ptr()) }),
        Fmi2Status::Ok
    );
    // Other calls in between do not invalidate them.
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    let read: Vec<String> = out
        .iter()
        .map(|&p| {
            unsafe { std::ffi::CStr::from_ptr(p) }
                .to_str()
                .unwrap()
                .to_owned()
        })
        .collect();
    assert_eq!(read, vec!["50% <test> & \"x\"", "", "error"]);
    // A tunable string parameter can be set in stepComplete.
    assert_eq!(i.set_string(&[label], &["näme"]), Fmi2Status::Ok);
    assert_eq!(i.get_string(&[label]).1, vec!["näme".to_string()]);
    // Non-UTF-8 is rejected.
    let bad = [0xffu8, 0xfe, 0];
    let s = unsafe {
        (f.f.set_string)(
            i.c,
            [label].as_ptr(),
            1,
            [bad.as_ptr() as *const std::ffi::c_char].as_ptr(),
        )
    };
    assert_eq!(status(s), Fmi2Status::Error);
}
