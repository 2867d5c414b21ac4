//! Determinism and FMU state of the wheeled plant, through the plain type and the Model hooks.

use fmi2::model::{Context, Log, Model, Values};
use fmu_plant::wheeled::{WheeledOutputs, WheeledParams, WheeledSim};
use fmu_plant::wheeled_fmi::{vars, WheeledRobot};

struct NullLog;
impl Log for NullLog {
    fn log(&self, _: &str, _: &str) {}
    fn warning(&self, _: &str) {}
}

fn ctx() -> Context<'static> {
    Context {
        instance_name: "test",
        resource_dir: None,
        log: &NullLog,
    }
}

/// A scripted motor pattern that drives, turns, brakes and hits walls.
fn pattern(t: f64) -> [f64; 4] {
    let phase = (t / 7.0).floor() as i64 % 5;
    match phase {
        0 => [1.0, 1.0, 1.0, 1.0],
        1 => [0.5, 1.0, 0.5, 1.0],
        2 => [-1.0, 1.0, -1.0, 1.0],
        3 => [(0.7 * t).sin(), (0.5 * t).cos(), 0.3, -0.8],
        _ => [1.0, 0.2, 1.0, 0.2],
    }
}

/// Every output as bits, for exact comparison.
fn bits(o: &WheeledOutputs) -> Vec<u64> {
    let mut v: Vec<u64> = o
        .wheel_velocity
        .iter()
        .chain(&o.wheel_load)
        .map(|x| x.to_bits())
        .collect();
    for x in [
        o.goal_angle,
        o.x,
        o.y,
        o.heading,
        o.speed,
        o.forward_speed,
        o.yaw_rate,
    ] {
        v.push(x.to_bits());
    }
    v.extend([
        o.goal_index as u64,
        o.goals_reached as u64,
        o.collision as u64,
    ]);
    v
}

fn run(params: WheeledParams, seconds: f64) -> (WheeledSim, Vec<Vec<u64>>) {
    let mut sim = WheeledSim::new(params).unwrap();
    let mut trace = Vec::new();
    let n = (seconds / 0.1).round() as usize;
    for k in 0..n {
        sim.set_motors(pattern(k as f64 * 0.1)).unwrap();
        sim.step(0.1).unwrap();
        trace.push(bits(sim.outputs()));
    }
    (sim, trace)
}

#[test]
fn ten_minutes_bit_identical_and_seed_changes_noise() {
    let p = WheeledParams {
        goal_timeout: 50.0,
        ..Default::default()
    };
    let (a, ta) = run(p.clone(), 600.0);
    let (_, tb) = run(p.clone(), 600.0);
    assert_eq!(ta.len(), 6000);
    assert!(ta == tb, "two runs with the same parameters differ");
    // The run actually moved around and touched walls (the comparison is not vacuous).
    let o = a.outputs();
    assert!(o.x.abs() > 0.5 || o.y.abs() > 0.5);
    assert!(
        ta.iter().any(|t| t[t.len() - 1] == 1),
        "never touched a wall"
    );
    // Another seed: same physics path is not required, but the noise must differ at once.
    let mut other = WheeledSim::new(WheeledParams {
        seed: 2,
        ..p.clone()
    })
    .unwrap();
    let mut same = WheeledSim::new(p).unwrap();
    other.set_motors([0.5; 4]).unwrap();
    same.set_motors([0.5; 4]).unwrap();
    other.step(0.1).unwrap();
    same.step(0.1).unwrap();
    assert_eq!(
        other.outputs().wheel_velocity_true,
        same.outputs().wheel_velocity_true
    );
    assert_ne!(
        other.outputs().wheel_velocity,
        same.outputs().wheel_velocity
    );
}

#[test]
fn clone_and_bincode_round_trip_continue_bit_identically() {
    let p = WheeledParams {
        obstacles: true,
        ..Default::default()
    };
    let (mut sim, _) = run(p, 40.0);
    let snapshot = sim.clone();
    let bytes = bincode::serialize(&sim).unwrap();
    let mut restored: WheeledSim = bincode::deserialize(&bytes).unwrap();
    let mut cloned = snapshot;
    for k in 400..1000 {
        let m = pattern(k as f64 * 0.1);
        // Change tunables on the way so their state is exercised too.
        if k == 600 {
            for s in [&mut sim, &mut cloned, &mut restored] {
                s.set_obstacles(false);
                s.set_defect(2, fmu_plant::wheeled::DefectMode::ReversedWheel)
                    .unwrap();
            }
        }
        for s in [&mut sim, &mut cloned, &mut restored] {
            s.set_motors(m).unwrap();
            s.step(0.1).unwrap();
        }
        let b = bits(sim.outputs());
        assert!(b == bits(cloned.outputs()), "clone diverged at step {k}");
        assert!(
            b == bits(restored.outputs()),
            "bincode restore diverged at step {k}"
        );
    }
}

fn init_model(values: &mut Values) -> WheeledRobot {
    let c = ctx();
    let mut m = WheeledRobot::instantiate(values, &c).unwrap();
    m.initialize(0.0, values, &c).unwrap();
    m
}

#[test]
fn model_hooks_state_round_trip_and_tunables() {
    let v = vars();
    let mut values = Values::from_spec(WheeledRobot::spec());
    values.set_real(v.params.noise, 0.05);
    let mut model = init_model(&mut values);
    let c = ctx();
    let mut t = 0.0;
    for k in 0..200 {
        for (i, x) in pattern(k as f64 * 0.1).iter().enumerate() {
            values.set_real(v.inputs.motor[i], *x);
        }
        model.do_step(t, 0.1, &mut values, &c).unwrap();
        t += 0.1;
    }
    // FMU state = model + values, cloned and serialized.
    let (mut m2, mut v2) = (model.clone(), values.clone());
    let bytes = bincode::serialize(&(&model, &values)).unwrap();
    let (mut m3, mut v3): (WheeledRobot, Values) = bincode::deserialize(&bytes).unwrap();
    let t0 = t;
    for k in 200..400 {
        let tk = t0 + (k - 200) as f64 * 0.1;
        for (m, vals) in [
            (&mut model, &mut values),
            (&mut m2, &mut v2),
            (&mut m3, &mut v3),
        ] {
            for (i, x) in pattern(k as f64 * 0.1).iter().enumerate() {
                vals.set_real(v.inputs.motor[i], *x);
            }
            if k == 300 {
                vals.set_bool(v.params.obstacles, true);
                vals.set_int(v.params.defect_wheel, 1);
            }
            m.do_step(tk, 0.1, vals, &c).unwrap();
        }
        assert!(
            values == v2 && values == v3,
            "state restore diverged at step {k}"
        );
    }
    assert_eq!(model.sim().unwrap().params().defect_wheel, 1);
    assert!(model.sim().unwrap().params().obstacles);
}

#[test]
fn model_hooks_reject_bad_steps_inputs_and_parameters() {
    let v = vars();
    let c = ctx();
    let mut values = Values::from_spec(WheeledRobot::spec());
    let mut model = init_model(&mut values);
    // Outputs at the start: at the arena centre, goal 0 at (8, 8) 45° to the left.
    assert!((values.real(v.outputs.goal_angle) + 45.0).abs() < 0.5);
    assert_eq!(values.int(v.outputs.goal_index), 0);
    // h must be a whole multiple of physics_step.
    let e = model.do_step(0.0, 0.105, &mut values, &c).unwrap_err();
    assert!(e.message.contains("physics_step"), "{}", e.message);
    model.do_step(0.0, 0.3, &mut values, &c).unwrap();
    model.do_step(0.3, 0.1 + 1e-13, &mut values, &c).unwrap();
    assert_eq!(model.sim().unwrap().physics_steps(), 40);
    // NaN input named.
    values.set_real(v.inputs.motor[2], f64::NAN);
    let e = model.do_step(0.4, 0.1, &mut values, &c).unwrap_err();
    assert!(e.message.contains("motor[3]"), "{}", e.message);
    values.set_real(v.inputs.motor[2], 0.0);
    // Bad tunable string.
    values.set_str(v.params.defect_mode, "broken");
    let e = model.do_step(0.4, 0.1, &mut values, &c).unwrap_err();
    assert!(e.message.contains("defect_mode"), "{}", e.message);
    values.set_str(v.params.defect_mode, "motor_only");
    model.do_step(0.4, 0.1, &mut values, &c).unwrap();
    // Bad fixed parameter at initialization.
    let mut values = Values::from_spec(WheeledRobot::spec());
    values.set_real(v.params.start_x, 40.0);
    let e = WheeledRobot::instantiate(&values, &c)
        .unwrap()
        .initialize(0.0, &mut values, &c)
        .unwrap_err();
    assert!(e.message.contains("start_x"), "{}", e.message);
}

#[test]
fn spec_has_the_contract_names() {
    let s = WheeledRobot::spec();
    assert_eq!(s.model_identifier, "WheeledRobot");
    for name in [
        "motor[1]",
        "motor[4]",
        "wheel_velocity[1]",
        "wheel_velocity[4]",
        "goal_angle",
        "x",
        "y",
        "heading",
        "speed",
        "yaw_rate",
        "goal_index",
        "goals_reached",
        "collision",
        "wheel_load[1]",
        "wheel_load[4]",
        "goal_timeout",
        "obstacles",
        "defect_wheel",
        "defect_mode",
        "noise",
        "seed",
        "start_x",
        "start_y",
        "start_heading",
        "physics_step",
        "mu",
        "slip",
        "motor_torque",
        "max_wheel_speed",
        "goal_square",
        "goal_radius",
    ] {
        assert!(s.by_name(name).is_some(), "missing {name}");
    }
    assert_eq!(s.default_experiment.stop_time, 600.0);
    assert_eq!(s.default_experiment.step_size, 0.1);
}

/// A state from elsewhere (`Model::adopt_foreign`): the world is rebuilt from the checked body
/// motion. The continuation is not bit-identical (contact impulses start from zero) but must
/// be the same motion: over 5 s of driving, turning and a wall contact, positions within
/// 5 mm, heading within 0.5°, the same goal bookkeeping. And a rebuilt world rebuilds to
/// the same bits (the rebuild depends only on the checked quantities).
#[test]
fn rebuilt_world_continues_the_same_motion() {
    let p = WheeledParams {
        obstacles: true,
        defect_wheel: 3,
        ..Default::default()
    };
    let (mut sim, _) = run(p, 40.0);
    let mut rebuilt = sim.clone();
    rebuilt.check_restored().unwrap();
    rebuilt.rebuild_world().unwrap();
    let mut twice = rebuilt.clone();
    twice.rebuild_world().unwrap();
    let (mut max_dx, mut max_dh) = (0.0f64, 0.0f64);
    for k in 400..450 {
        let m = pattern(k as f64 * 0.1);
        for s in [&mut sim, &mut rebuilt, &mut twice] {
            s.set_motors(m).unwrap();
            s.step(0.1).unwrap();
        }
        let (a, b) = (sim.outputs(), rebuilt.outputs());
        max_dx = max_dx.max((a.x - b.x).hypot(a.y - b.y));
        max_dh = max_dh.max(fmu_plant::wheeled::wrap_deg(a.heading - b.heading).abs());
        assert_eq!(a.goal_index, b.goal_index, "step {k}");
        assert_eq!(a.goals_reached, b.goals_reached, "step {k}");
        assert!(
            bits(b) == bits(twice.outputs()),
            "rebuilding twice differs at step {k}"
        );
    }
    eprintln!("rebuilt vs original over 5 s: position {max_dx:.2e} m, heading {max_dh:.2e}°");
    assert!(max_dx < 5e-3, "position differs by {max_dx} m");
    assert!(max_dh < 0.5, "heading differs by {max_dh}°");
    // The robot did move in those 5 s (the comparison is not vacuous).
    assert!(sim.outputs().speed > 0.1);
}

/// Parameters beyond what f32 physics and a bounded step cost allow are rejected with a
/// message naming them (found by fuzzing: a 5.9e20 m arena made parry's EPA panic), and the
/// modelDescription declares the same ranges.
#[test]
fn absurd_parameters_are_rejected_and_declared() {
    let ok = WheeledParams::default();
    ok.validate().unwrap();
    let cases: [(&str, WheeledParams); 6] = [
        (
            "arena_size",
            WheeledParams {
                arena_size: 5.9e20,
                ..ok.clone()
            },
        ),
        (
            "physics_step",
            WheeledParams {
                physics_step: 1e-9,
                ..ok.clone()
            },
        ),
        (
            "motor_factor",
            WheeledParams {
                motor_factor: 1e30,
                ..ok.clone()
            },
        ),
        (
            "contact_frequency",
            WheeledParams {
                contact_frequency: f64::MAX,
                ..ok.clone()
            },
        ),
        (
            "obstacle_size",
            WheeledParams {
                obstacle_size: 9.0,
                ..ok.clone()
            },
        ),
        (
            "noise",
            WheeledParams {
                noise: 1e9,
                ..ok.clone()
            },
        ),
    ];
    for (name, p) in cases {
        let e = p.validate().expect_err(name);
        assert!(e.contains(name), "{name}: {e}");
        assert!(WheeledSim::new(p).is_err());
    }
    let spec = WheeledRobot::spec();
    let arena = spec.by_name("arena_size").unwrap();
    assert_eq!((arena.min, arena.max), (Some(2.0), Some(1e3)));
}
