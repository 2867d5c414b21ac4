//! Through the `fmi2::Model` interface: determinism, FMU state round trips (clone and bincode),
//! parameter rejection in initialize, the variable names of the contract.

use fmi2::{Context, Log, Model, Values};
use fmu_plant::hand::N_JOINTS;
use fmu_plant::hand_fmi::{vars, Hand};

struct NoLog;
impl Log for NoLog {
    fn log(&self, _: &str, _: &str) {}
    fn warning(&self, _: &str) {}
}

fn ctx() -> Context<'static> {
    Context {
        instance_name: "hand",
        resource_dir: None,
        log: &NoLog,
    }
}

/// A hand with drops from t = 1 s every 1 s after the previous ball left, seed `seed`.
fn setup(seed: i32) -> (Hand, Values) {
    let v = vars();
    let mut values = Values::from_spec(Hand::spec());
    values.set_int(v.params.seed, seed);
    values.set_real(v.params.drop_start, 1.0);
    values.set_real(v.params.drop_delay, 1.0);
    values.set_real(v.params.hold_time, 3.0);
    let mut m = Hand::instantiate(&values, &ctx()).unwrap();
    m.initialize(0.0, &mut values, &ctx()).unwrap();
    (m, values)
}

/// Moving motor pattern: every joint swings with its own period.
fn motors(t: f64, values: &mut Values) {
    let v = vars();
    for i in 0..N_JOINTS {
        values.set_real(
            v.inputs.motor[i],
            (t * (0.5 + 0.13 * i as f64) + i as f64).sin(),
        );
    }
}

/// Runs `n` steps of 0.1 s from step index `k0`; returns every output value bit pattern.
fn run(m: &mut Hand, values: &mut Values, k0: usize, n: usize) -> Vec<u64> {
    let v = vars();
    let mut out = Vec::new();
    for k in k0..k0 + n {
        let t = k as f64 * 0.1;
        motors(t, values);
        m.do_step(t, 0.1, values, &ctx()).unwrap();
        out.extend(v.outputs.angle.iter().map(|&a| values.real(a).to_bits()));
        out.push(values.bool(v.outputs.object_present) as u64);
        out.push(values.int(v.outputs.objects_dropped) as u64);
        out.push(values.int(v.outputs.objects_placed) as u64);
        if let Some(c) = m.sim().unwrap().ball_position() {
            out.extend(c.map(f64::to_bits));
        }
    }
    out
}

#[test]
fn contract_names_exist() {
    let s = Hand::spec();
    assert_eq!(s.model_identifier, "Hand");
    for i in 1..=N_JOINTS {
        assert!(s.by_name(&format!("motor[{i}]")).is_some());
        assert!(s.by_name(&format!("angle[{i}]")).is_some());
    }
    for n in [
        "object_present",
        "objects_dropped",
        "objects_placed",
        "seed",
        "noise",
        "drop_start",
        "drops_enabled",
        "drop_delay",
        "objects_per_trial",
        "hold_time",
        "place_window",
        "ball_radius",
        "ball_mass",
        "drop_height",
        "drop_offset",
    ] {
        assert!(s.by_name(n).is_some(), "{n}");
    }
    let e = s.default_experiment;
    assert_eq!((e.start_time, e.stop_time, e.step_size), (0.0, 600.0, 0.1));
}

#[test]
fn same_seed_same_bits_other_seed_differs() {
    let (mut a, mut va) = setup(3);
    let (mut b, mut vb) = setup(3);
    let (mut c, mut vc) = setup(4);
    let ra = run(&mut a, &mut va, 0, 120);
    let rb = run(&mut b, &mut vb, 0, 120);
    let rc = run(&mut c, &mut vc, 0, 120);
    assert_eq!(ra, rb);
    assert_ne!(ra, rc);
    // Balls were in play during the run (the comparison covers contacts, not only the servos).
    assert!(a.sim().unwrap().objects_dropped() >= 2);
}

#[test]
fn restored_state_continues_bit_identically_clone_and_bincode() {
    let (mut m, mut values) = setup(11);
    // Snapshot while a ball is in the hand among the moving fingers: contacts are live.
    let mut k = 0;
    while !values.bool(vars().outputs.object_present) {
        run(&mut m, &mut values, k, 1);
        k += 1;
        assert!(k < 300, "no ball reached the hand");
    }
    run(&mut m, &mut values, k, 3);
    k += 3;
    assert!(
        m.sim().unwrap().ball_position().is_some(),
        "want a ball in play at the snapshot"
    );
    let (mut cm, mut cv) = (m.clone(), values.clone());
    let bytes = bincode::serialize(&(&m, &values)).unwrap();
    let reference = run(&mut m, &mut values, k, 100);
    let cloned = run(&mut cm, &mut cv, k, 100);
    assert_eq!(reference, cloned, "clone diverged");
    let (mut bm, mut bv): (Hand, Values) = bincode::deserialize(&bytes).unwrap();
    let restored = run(&mut bm, &mut bv, k, 100);
    assert_eq!(reference, restored, "bincode round trip diverged");
    // The continuation had something to get right: drops and motion.
    assert!(m.sim().unwrap().objects_dropped() >= 2);
}

#[test]
fn initialize_rejects_bad_parameters_naming_them() {
    let v = vars();
    for (name, set) in [
        (
            "objects_per_trial",
            Box::new(|x: &mut Values| x.set_int(v.params.objects_per_trial, -1))
                as Box<dyn Fn(&mut Values)>,
        ),
        (
            "drop_delay",
            Box::new(|x: &mut Values| x.set_real(v.params.drop_delay, -3.0)),
        ),
        (
            "hold_time",
            Box::new(|x: &mut Values| x.set_real(v.params.hold_time, -1.0)),
        ),
        (
            "drop_start",
            Box::new(|x: &mut Values| x.set_real(v.params.drop_start, -1.0)),
        ),
    ] {
        let mut values = Values::from_spec(Hand::spec());
        set(&mut values);
        let mut m = Hand::instantiate(&values, &ctx()).unwrap();
        let e = m.initialize(0.0, &mut values, &ctx()).unwrap_err();
        assert!(e.message.contains(name), "{name}: {}", e.message);
    }
}

#[test]
fn do_step_rejects_fractional_physics_steps_and_stays_usable() {
    let (mut m, mut values) = setup(1);
    let before = m.sim().unwrap().steps();
    let e = m.do_step(0.0, 0.015, &mut values, &ctx()).unwrap_err();
    assert!(e.message.contains("physics_step"), "{}", e.message);
    assert_eq!(m.sim().unwrap().steps(), before);
    m.do_step(0.0, 0.02, &mut values, &ctx()).unwrap();
    assert_eq!(m.sim().unwrap().steps(), before + 2);
}

#[test]
fn outputs_carry_noise_and_track_the_joints() {
    // With noise 0.05 the sensor differs from the true angle, but only by the colored noise's
    // bounded amplitude (|m| <= sigma / sqrt(tau) = 0.158).
    let (mut m, mut values) = setup(5);
    let v = vars();
    let mut max_dev: f64 = 0.0;
    let mut any_dev = false;
    for k in 0..30 {
        let t = k as f64 * 0.1;
        motors(t, &mut values);
        m.do_step(t, 0.1, &mut values, &ctx()).unwrap();
        let truth = m.sim().unwrap().normalized_angles();
        for (&a, &x) in v.outputs.angle.iter().zip(&truth) {
            let d = (values.real(a) - x).abs();
            max_dev = max_dev.max(d);
            any_dev |= d > 1e-6;
        }
    }
    assert!(any_dev);
    assert!(max_dev <= 0.05 / 0.1f64.sqrt() + 1e-9, "{max_dev}");
}

/// A state from elsewhere (`Model::adopt_foreign`): the hand's world is rebuilt from the joint
/// angles and velocities and the ball's motion. Taken while the ball is falling (no contact
/// in progress), the continuation through the impact, the bounce, the next drop must be the
/// same (measured: bit for bit; asserted to 1e-6). Taken during an impact, the rebuilt world
/// lacks the contact impulses to warm-start from, so that contact resolves differently: the
/// run goes on with consistent bookkeeping, but the ball's path is not the original's.
#[test]
fn rebuilt_world_continues_the_same_motion() {
    let v = vars();
    let (mut m, mut values) = setup(3);
    run(&mut m, &mut values, 0, 11);
    assert!(
        m.sim().unwrap().ball_position().is_some(),
        "no ball in play"
    );
    let (mut r, mut rv) = (m.clone(), values.clone());
    r.check_restored(&rv).unwrap();
    let note = r.adopt_foreign(&rv).unwrap();
    assert!(note.unwrap().contains("not bit-identical"));
    let (mut max_angle, mut max_ball, mut balls) = (0.0f64, 0.0f64, 0);
    let (mut mid, mut mid_v) = (None, None);
    for k in 11..40 {
        run(&mut m, &mut values, k, 1);
        run(&mut r, &mut rv, k, 1);
        if k == 13 {
            // In contact with the curled fingers now.
            mid = Some(m.clone());
            mid_v = Some(values.clone());
        }
        for a in &v.outputs.angle {
            max_angle = max_angle.max((values.real(*a) - rv.real(*a)).abs());
        }
        let (a, b) = (m.sim().unwrap(), r.sim().unwrap());
        assert_eq!(a.objects_dropped(), b.objects_dropped(), "step {k}");
        assert_eq!(a.objects_placed(), b.objects_placed(), "step {k}");
        assert_eq!(a.ball_position().is_some(), b.ball_position().is_some());
        if let (Some(p), Some(q)) = (a.ball_position(), b.ball_position()) {
            let d = (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt();
            max_ball = max_ball.max(d);
            balls += 1;
        }
    }
    eprintln!(
        "rebuilt in flight vs original over 2.9 s: angles {max_angle:.2e} rad, ball {max_ball:.2e}"
    );
    assert!(balls > 10 && m.sim().unwrap().objects_dropped() == 2);
    assert!(max_angle < 1e-6, "joint angles differ by {max_angle} rad");
    assert!(max_ball < 1e-6, "ball differs by {max_ball}");

    // Mid-impact: valid, consistent, different.
    let (mut m, mut values) = (mid.unwrap(), mid_v.unwrap());
    let (mut r, mut rv) = (m.clone(), values.clone());
    r.adopt_foreign(&rv).unwrap();
    let dropped = m.sim().unwrap().objects_dropped();
    run(&mut m, &mut values, 14, 20);
    run(&mut r, &mut rv, 14, 20);
    let b = r.sim().unwrap();
    assert_eq!(b.objects_dropped(), dropped.max(b.objects_dropped()));
    assert!(v.outputs.angle.iter().all(|a| rv.real(*a).is_finite()));
}

/// Parameters beyond their declared ranges are rejected with a message naming them, and the
/// modelDescription declares the same ranges.
#[test]
fn absurd_parameters_are_rejected_and_declared() {
    use fmu_plant::hand::{HandParams, HandSim};
    let ok = HandParams::default();
    ok.validate().unwrap();
    let cases: [(&str, HandParams); 5] = [
        (
            "physics_step",
            HandParams {
                physics_step: 1e-9,
                ..ok.clone()
            },
        ),
        (
            "servo_gain",
            HandParams {
                servo_gain: 1e30,
                ..ok.clone()
            },
        ),
        (
            "segment_density",
            HandParams {
                segment_density: 0.0,
                ..ok.clone()
            },
        ),
        (
            "ball_mass",
            HandParams {
                ball_mass: 1e20,
                ..ok.clone()
            },
        ),
        (
            "noise",
            HandParams {
                noise: 1e9,
                ..ok.clone()
            },
        ),
    ];
    for (name, p) in cases {
        let e = p.validate().expect_err(name);
        assert!(e.contains(name), "{name}: {e}");
        assert!(HandSim::new(p, 0.0).is_err());
    }
    let mass = Hand::spec().by_name("ball_mass").unwrap();
    assert_eq!((mass.min, mass.max), (Some(1e-6), Some(1e3)));
}
