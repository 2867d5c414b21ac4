//! Goal geometry and bookkeeping of the wheeled plant: goal_angle sign for scripted poses,
//! sensors against commands, goals reached in order, goal timeout.

use fmu_plant::wheeled::{WheeledParams, WheeledSim};

fn quiet() -> WheeledParams {
    WheeledParams {
        noise: 0.0,
        ..Default::default()
    }
}

fn at(x: f64, y: f64, heading: f64) -> WheeledSim {
    WheeledSim::new(WheeledParams {
        start_x: x,
        start_y: y,
        start_heading: heading,
        ..quiet()
    })
    .unwrap()
}

#[test]
fn goal_angle_sign_for_scripted_poses() {
    // Goal 0 is at (8, 8); from the origin its bearing is 45°.
    let cases = [
        (45.0, 0.0),    // ahead
        (135.0, 90.0),  // facing (−1, 1): the goal is 90° clockwise, on the right
        (-45.0, -90.0), // facing (1, −1): on the left
        (0.0, -45.0),   // facing +x: the goal is 45° counter-clockwise, on the left
    ];
    for (heading, expect) in cases {
        let sim = at(0.0, 0.0, heading);
        let o = sim.outputs();
        assert!(
            (o.goal_angle - expect).abs() < 0.5,
            "heading {heading}: goal_angle {} vs {expect}",
            o.goal_angle
        );
        assert!(
            (o.heading - heading).abs() < 1e-3,
            "heading output {}",
            o.heading
        );
    }
    // Behind: ±180.
    let o = at(0.0, 0.0, -135.0).outputs().clone();
    assert!(o.goal_angle.abs() > 179.5, "behind: {}", o.goal_angle);
    assert!(o.goal_angle > -180.0 && o.goal_angle <= 180.0);
    // Positive = right also from another place and goal: at (8, 0) facing +x, goal 0 (8, 8) is
    // to the left (−90); facing −x it is on the right (+90).
    assert!((at(8.0, -2.0, 0.0).outputs().goal_angle + 90.0).abs() < 0.5);
    assert!((at(8.0, -2.0, 180.0).outputs().goal_angle - 90.0).abs() < 0.5);
}

#[test]
fn goal_angle_tracks_a_turn() {
    // Turning left (positive yaw) while the goal is ahead moves it to the right (positive angle).
    let mut sim = at(0.0, 0.0, 45.0);
    sim.set_motors([-0.5, 0.5, -0.5, 0.5]).unwrap();
    sim.step(0.5).unwrap();
    let o = sim.outputs();
    assert!(
        o.yaw_rate > 20.0 && o.goal_angle > 10.0,
        "yaw {} angle {}",
        o.yaw_rate,
        o.goal_angle
    );
}

#[test]
fn wheel_sensor_reads_the_command() {
    for y in [-0.8, -0.3, 0.2, 0.6, 1.0] {
        let mut sim = WheeledSim::new(quiet()).unwrap();
        sim.set_motors([y; 4]).unwrap();
        sim.step(1.0).unwrap();
        for _ in 0..5 {
            sim.step(0.1).unwrap();
            let o = sim.outputs();
            for i in 0..4 {
                assert!(
                    (o.wheel_velocity[i] - y).abs() < 0.03,
                    "command {y}: sensors {:?}",
                    o.wheel_velocity
                );
                // noise = 0: noisy output equals the true rotation.
                assert_eq!(o.wheel_velocity[i], o.wheel_velocity_true[i]);
            }
        }
    }
    // Saturation: commands beyond ±1 act as ±1.
    let mut sim = WheeledSim::new(quiet()).unwrap();
    sim.set_motors([3.0, 3.0, 3.0, 3.0]).unwrap();
    sim.step(1.0).unwrap();
    assert!((sim.outputs().wheel_velocity[0] - 1.0).abs() < 0.03);
    assert!(sim
        .set_motors([0.0, f64::NAN, 0.0, 0.0])
        .unwrap_err()
        .contains("motor[2]"));
}

#[test]
fn noise_is_colored_and_small() {
    let mut sim = WheeledSim::new(WheeledParams::default()).unwrap();
    sim.set_motors([0.5; 4]).unwrap();
    sim.step(1.0).unwrap();
    let mut dev = Vec::new();
    for _ in 0..200 {
        sim.step(0.1).unwrap();
        let o = sim.outputs();
        dev.push(o.wheel_velocity[0] - o.wheel_velocity_true[0]);
    }
    let rms = (dev.iter().map(|d| d * d).sum::<f64>() / dev.len() as f64).sqrt();
    // σ = 0.05, τ = 0.1: stationary rms ≈ 0.05·√(τ/3)/√(2τ−τ²) ≈ 0.021.
    assert!(rms > 0.01 && rms < 0.04, "rms {rms}");
    // Colored: successive samples are strongly correlated.
    let c: f64 = dev.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / (dev.len() - 1) as f64;
    assert!(
        c / (rms * rms) > 0.7,
        "lag-1 correlation {}",
        c / (rms * rms)
    );
}

#[test]
fn reaching_the_active_goal_advances_in_order() {
    // Goal 0 (8, 8) lies 3 units ahead.
    let mut sim = at(5.0, 8.0, 0.0);
    assert_eq!(sim.outputs().goal_index, 0);
    sim.set_motors([1.0; 4]).unwrap();
    let mut reached_at = None;
    for k in 0..30 {
        sim.step(0.1).unwrap();
        if sim.outputs().goals_reached == 1 && reached_at.is_none() {
            reached_at = Some(k);
            let o = sim.outputs();
            let d = ((o.x - 8.0).powi(2) + (o.y - 8.0).powi(2)).sqrt();
            assert!(d < 1.0 + 0.3, "reached at distance {d}");
        }
    }
    assert!(reached_at.is_some(), "goal not reached");
    let o = sim.outputs();
    assert_eq!(o.goals_reached, 1);
    assert_eq!(o.goal_index, 1);
    // Now goal 1 is (−8, 8), behind the robot (it faces +x).
    assert!(o.goal_angle.abs() > 170.0, "goal angle {}", o.goal_angle);
}

#[test]
fn a_goal_out_of_order_does_not_count() {
    // Drive over goal 3 (8, −8) while goal 0 is active.
    let mut sim = at(5.0, -8.0, 0.0);
    sim.set_motors([1.0; 4]).unwrap();
    sim.step(2.0).unwrap();
    let o = sim.outputs();
    assert!(o.x > 8.5, "x {}", o.x);
    assert_eq!((o.goals_reached, o.goal_index), (0, 0));
}

#[test]
fn goal_timeout_switches_the_goal() {
    let mut sim = WheeledSim::new(WheeledParams {
        goal_timeout: 2.0,
        ..quiet()
    })
    .unwrap();
    sim.step(1.9).unwrap();
    assert_eq!(sim.outputs().goal_index, 0);
    sim.step(0.2).unwrap();
    assert_eq!(
        (sim.outputs().goal_index, sim.outputs().goals_reached),
        (1, 0)
    );
    sim.step(2.0).unwrap();
    assert_eq!(sim.outputs().goal_index, 2);
    // Tunable: 0 = never.
    sim.set_goal_timeout(0.0).unwrap();
    sim.step(10.0).unwrap();
    assert_eq!(sim.outputs().goal_index, 2);
}
