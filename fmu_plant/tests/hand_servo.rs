//! Position servos: targets are reached, commands saturate, h must be whole physics steps.

use fmu_plant::hand::{HandParams, HandSim, N_JOINTS};

fn quiet() -> HandParams {
    HandParams {
        noise: 0.0,
        drops_enabled: false,
        ..HandParams::default()
    }
}

/// Distinct targets across the range, including both ends.
fn targets() -> [f64; N_JOINTS] {
    std::array::from_fn(|i| -1.0 + 2.0 * ((i * 7) % N_JOINTS) as f64 / (N_JOINTS - 1) as f64)
}

#[test]
fn every_servo_reaches_its_target_within_one_second() {
    let mut sim = HandSim::new(quiet(), 0.0).unwrap();
    let target = targets();
    sim.set_motors(&target);
    // Within 0.5 s already (docs/design.md §9.4) to 0.1; within 1 s to 0.05.
    sim.advance(0.5).unwrap();
    let a = sim.normalized_angles();
    for i in 0..N_JOINTS {
        assert!(
            (a[i] - target[i]).abs() < 0.1,
            "joint {} at {:.4} after 0.5 s, target {:.4}",
            i + 1,
            a[i],
            target[i]
        );
    }
    sim.advance(0.5).unwrap();
    let a = sim.normalized_angles();
    for i in 0..N_JOINTS {
        assert!(
            (a[i] - target[i]).abs() < 0.05,
            "joint {} at {:.4}, target {:.4}",
            i + 1,
            a[i],
            target[i]
        );
    }
    // And it holds there (gravity does not make the chains sag away from the target).
    sim.advance(5.0).unwrap();
    let b = sim.normalized_angles();
    for i in 0..N_JOINTS {
        assert!(
            (b[i] - target[i]).abs() < 0.05,
            "joint {} drifted to {:.4}, target {:.4}",
            i + 1,
            b[i],
            target[i]
        );
    }
    // Then back to open: every joint straight again within a second.
    sim.set_motors(&[-1.0; N_JOINTS]);
    sim.advance(1.0).unwrap();
    for (i, &x) in sim.normalized_angles().iter().enumerate() {
        assert!(
            (x + 1.0).abs() < 0.05,
            "joint {} did not open: {x:.4}",
            i + 1
        );
    }
}

#[test]
fn servo_is_rate_limited_not_instant() {
    // 5 rad/s at most: a full 72 deg (1.257 rad) stroke needs at least 0.25 s.
    let mut sim = HandSim::new(quiet(), 0.0).unwrap();
    sim.set_motors(&[1.0; N_JOINTS]);
    sim.advance(0.1).unwrap();
    for (i, &a) in sim.joint_angles().iter().enumerate() {
        assert!(
            a <= 5.0 * 0.1 + 1e-3,
            "joint {} moved {a} rad in 0.1 s",
            i + 1
        );
    }
}

#[test]
fn motor_commands_saturate_to_the_unit_interval() {
    let mut a = HandSim::new(quiet(), 0.0).unwrap();
    let mut b = HandSim::new(quiet(), 0.0).unwrap();
    let big: [f64; N_JOINTS] = std::array::from_fn(|i| if i % 2 == 0 { 7.0 } else { -3.0 });
    let unit: [f64; N_JOINTS] = std::array::from_fn(|i| if i % 2 == 0 { 1.0 } else { -1.0 });
    a.set_motors(&big);
    b.set_motors(&unit);
    a.advance(1.0).unwrap();
    b.advance(1.0).unwrap();
    assert_eq!(a.normalized_angles(), b.normalized_angles());
    for (i, &x) in a.normalized_angles().iter().enumerate() {
        assert!((x - unit[i]).abs() < 0.05, "joint {} at {x}", i + 1);
        // The joint limits hold: never beyond the range by more than solver slack.
        assert!(x.abs() < 1.02, "joint {} beyond its limit: {x}", i + 1);
    }
}

#[test]
fn communication_step_must_be_whole_physics_steps() {
    let mut sim = HandSim::new(quiet(), 0.0).unwrap();
    assert_eq!(sim.steps_in(0.1).unwrap(), 10);
    assert_eq!(sim.steps_in(0.01).unwrap(), 1);
    assert_eq!(sim.steps_in(0.3).unwrap(), 30);
    for h in [0.015, 0.005, 0.1234] {
        let e = sim.advance(h).unwrap_err();
        assert!(e.contains("physics_step"), "{e}");
    }
    assert_eq!(sim.steps(), 0, "a rejected step must not advance");
    sim.advance(0.25).unwrap();
    assert_eq!(sim.steps(), 25);
    assert!((sim.time() - 0.25).abs() < 1e-12);
}
