//! Invalid parameters are rejected in initialize with a message naming the parameter.

mod common;
use common::Sim;
use fmu_framework::{Postprocessing15, Postprocessing4, Preprocessing4, MODES};

fn post4(setup: impl Fn(&mut Sim<Postprocessing4>)) -> Result<(), String> {
    let mut s = Sim::<Postprocessing4>::new();
    setup(&mut s);
    s.init().map_err(|e| e.message)
}

#[track_caller]
fn rejected(r: Result<(), String>, name: &str) -> String {
    let msg = r.expect_err(&format!("{name} should be rejected"));
    assert!(msg.contains(name), "message does not name {name}: {msg}");
    msg
}

#[test]
fn every_mode_accepts_its_defaults() {
    for mode in MODES {
        post4(|s| {
            s.set_str("mode", mode);
        })
        .unwrap_or_else(|e| panic!("{mode}: {e}"));
    }
    for mode in ["identity", "fixed", "external", "schedule"] {
        let mut s = Sim::<Postprocessing15>::new();
        s.set_str("mode", mode);
        s.init().unwrap();
    }
}

#[test]
fn invalid_post_parameters_are_rejected() {
    for (name, x) in [
        ("p0", 0.0),
        ("p0", -1.0),
        ("p_open", 0.0),
        ("p_open", -0.4),
        ("p_brake", 0.0),
        ("exploration0", 1.5),
        ("exploration0", -0.1),
        ("beta0", 1.1),
        ("beta0", -0.01),
        ("gamma", 1.0),
        ("gamma", -0.1),
        ("decision_interval", 0.0),
        ("decision_interval", -0.2),
        ("ramp_time", -1.0),
        ("brake_penalty", -0.3),
        ("stall_threshold", -0.1),
        ("turn_ratio", 1.0),
    ] {
        rejected(
            post4(|s| {
                s.set_str("mode", "qlearning").set(name, x);
            }),
            name,
        );
    }
    // The borders themselves are valid.
    for (name, x) in [
        ("exploration0", 1.0),
        ("exploration0", 0.0),
        ("beta0", 1.0),
        ("gamma", 0.0),
        ("ramp_time", 0.0),
    ] {
        post4(|s| {
            s.set_str("mode", "qlearning").set(name, x);
        })
        .unwrap_or_else(|e| panic!("{name} = {x}: {e}"));
    }
}

#[test]
fn unknown_mode_lists_the_valid_ones() {
    let msg = rejected(
        post4(|s| {
            s.set_str("mode", "qlearn");
        }),
        "mode",
    );
    for m in MODES {
        assert!(msg.contains(m), "{msg}");
    }
}

#[test]
fn schedule_times_must_be_in_order() {
    rejected(
        post4(|s| {
            s.set_str("mode", "qlearning").set("t_passive_end", 300.0);
        }),
        "t_passive_end",
    );
    rejected(
        post4(|s| {
            s.set_str("mode", "qlearning").set("t_decay_start", 400.0);
        }),
        "t_learn_end",
    );
    // Equal times are allowed (no decay: a step to greedy).
    post4(|s| {
        s.set_str("mode", "qlearning")
            .set("t_passive_end", 100.0)
            .set("t_decay_start", 100.0)
            .set("t_learn_end", 100.0);
    })
    .unwrap();
}

#[test]
fn qlearning_modes_need_four_channels() {
    for mode in ["qlearning", "qlearning_primitives", "qlearning_motor"] {
        let mut s = Sim::<Postprocessing15>::new();
        s.set_str("mode", mode);
        let msg = rejected(s.init().map_err(|e| e.message), "mode");
        assert!(msg.contains("k = 4"), "{msg}");
    }
}

#[test]
fn invalid_pre_parameters_and_inputs_are_rejected() {
    let mut s = Sim::<Preprocessing4>::new();
    s.set("eps_b", -0.01);
    rejected(s.init().map_err(|e| e.message), "eps_b");
    // A non-positive p is accepted at initialization, where masters that cut the Pre/Post
    // loop feed 0 (it counts as its start value 1), and rejected by the first step.
    let mut s = Sim::<Preprocessing4>::new();
    s.set("p[2]", 0.0).set("xR[2]", 0.5).set("q[2]", 0.25);
    s.init().unwrap();
    assert_eq!(s.r("xC[2]"), (0.5 - 0.25) / 1.0);
    let e = s.step(0.1).unwrap_err();
    assert!(e.message.contains("p[2]"), "{}", e.message);
    let mut s = Sim::<Preprocessing4>::new();
    s.init().unwrap();
    s.set("p[4]", -0.5);
    let e = s.step(0.1).unwrap_err();
    assert!(e.message.contains("p[4]"), "{}", e.message);
}
