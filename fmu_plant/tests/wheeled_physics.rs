//! Locomotion of the wheeled plant against the ODE calibration table (docs/design.md §5.6), walls,
//! defects and obstacles. Margins: ±25 %, as §5.6 asks.

// Per-wheel parallel arrays read clearer indexed.
#![allow(clippy::needless_range_loop)]

use fmu_plant::wheeled::{DefectMode, WheeledOutputs, WheeledParams, WheeledSim};

fn quiet() -> WheeledParams {
    WheeledParams {
        noise: 0.0,
        ..Default::default()
    }
}

/// Runs `settle` seconds, then averages the outputs over `avg` seconds (steps of 0.1 s).
fn steady(sim: &mut WheeledSim, cmd: [f64; 4], settle: f64, avg: f64) -> WheeledOutputs {
    sim.set_motors(cmd).unwrap();
    sim.step(settle).unwrap();
    let n = (avg / 0.1).round() as usize;
    let mut m = WheeledOutputs::default();
    for _ in 0..n {
        sim.step(0.1).unwrap();
        let o = sim.outputs();
        let k = 1.0 / n as f64;
        m.forward_speed += o.forward_speed * k;
        m.speed += o.speed * k;
        m.yaw_rate += o.yaw_rate * k;
        for i in 0..4 {
            m.wheel_velocity[i] += o.wheel_velocity_true[i] * k;
            m.wheel_load[i] += o.wheel_load[i] * k;
        }
    }
    m
}

fn within(x: f64, target: f64, rel: f64) -> bool {
    (x - target).abs() <= rel * target.abs()
}

fn load_spread(l: &[f64; 4]) -> f64 {
    let mean = l.iter().sum::<f64>() / 4.0;
    let max = l.iter().cloned().fold(f64::MIN, f64::max);
    let min = l.iter().cloned().fold(f64::MAX, f64::min);
    (max - min) / mean
}

#[test]
fn straight_drive_at_ideal_speed_with_even_loads() {
    let mut sim = WheeledSim::new(quiet()).unwrap();
    let o = steady(&mut sim, [1.0; 4], 3.0, 3.0);
    assert!(
        within(o.forward_speed, 2.5, 0.25),
        "speed {}",
        o.forward_speed
    );
    assert!(o.yaw_rate.abs() < 1.0, "yaw {}", o.yaw_rate);
    assert!(load_spread(&o.wheel_load) < 0.2, "loads {:?}", o.wheel_load);
    // The loads carry the robot's weight (12 kg).
    let total: f64 = o.wheel_load.iter().sum();
    assert!(within(total, 12.0 * 9.81, 0.05), "total load {total}");
    let end = sim.outputs();
    assert!(
        end.x > 6.0 && end.y.abs() < 0.3,
        "drove to ({}, {})",
        end.x,
        end.y
    );
}

#[test]
fn arcs_turn_towards_the_slower_side_at_calibrated_rates() {
    // (left, right, ODE yaw °/s towards the slower side, ODE speed)
    for (l, r, yaw, speed) in [(0.9, 1.0, 16.5, 2.38), (0.5, 1.0, 76.0, 1.82)] {
        let mut sim = WheeledSim::new(quiet()).unwrap();
        let left = steady(&mut sim, [l, r, l, r], 3.0, 3.0);
        // Left slower → turns left → positive (counter-clockwise) yaw.
        assert!(
            within(left.yaw_rate, yaw, 0.25),
            "{l}/{r}: yaw {} vs {yaw}",
            left.yaw_rate
        );
        assert!(
            within(left.forward_speed, speed, 0.25),
            "{l}/{r}: speed {}",
            left.forward_speed
        );
        let mut sim = WheeledSim::new(quiet()).unwrap();
        let right = steady(&mut sim, [r, l, r, l], 3.0, 3.0);
        assert!(
            within(right.yaw_rate, -yaw, 0.25),
            "{r}/{l}: yaw {} vs {}",
            right.yaw_rate,
            -yaw
        );
        if l == 0.9 {
            assert!(
                load_spread(&left.wheel_load) < 0.2,
                "loads in a gentle arc {:?}",
                left.wheel_load
            );
        } else {
            // In a tight arc only the centrifugal shift: m·v·ω at the centre-of-mass height
            // (0.256) over the track (0.6), half per wheel; inner side lighter.
            let w = left.yaw_rate.to_radians();
            let shift = 12.0 * left.forward_speed * w * 0.256 / 0.6 / 2.0;
            let inner = (left.wheel_load[0] + left.wheel_load[2]) / 2.0;
            let outer = (left.wheel_load[1] + left.wheel_load[3]) / 2.0;
            assert!(
                within((outer - inner) / 2.0, shift, 0.25),
                "shift {} vs {shift}",
                (outer - inner) / 2.0
            );
        }
    }
}

#[test]
fn turning_in_place_at_calibrated_rate() {
    for (cmd, yaw, sensor) in [(1.0, 77.0, 0.23), (0.5, 77.0, 0.23), (0.1, 33.0, 0.10)] {
        let mut sim = WheeledSim::new(quiet()).unwrap();
        let o = steady(&mut sim, [-cmd, cmd, -cmd, cmd], 2.0, 3.0);
        assert!(
            within(o.yaw_rate, yaw, 0.25),
            "±{cmd}: yaw {} vs {yaw}",
            o.yaw_rate
        );
        assert!(o.speed < 0.1, "±{cmd}: speed {}", o.speed);
        assert!(
            within(o.wheel_velocity[1], sensor, 0.25),
            "sensor {:?}",
            o.wheel_velocity
        );
        assert!(
            within(o.wheel_velocity[0], -sensor, 0.25),
            "sensor {:?}",
            o.wheel_velocity
        );
        assert!(
            load_spread(&o.wheel_load) < 0.2,
            "loads while spinning {:?}",
            o.wheel_load
        );
    }
}

#[test]
fn lateral_creep_is_force_dependent_slip() {
    let mut sim = WheeledSim::new(quiet()).unwrap();
    sim.step(0.5).unwrap();
    sim.set_lateral_push(20.0);
    sim.step(1.0).unwrap();
    let (x0, y0) = (sim.outputs().x, sim.outputs().y);
    sim.step(2.0).unwrap();
    let o = sim.outputs();
    let v = ((o.x - x0).powi(2) + (o.y - y0).powi(2)).sqrt() / 2.0;
    // ODE: 0.0025 m/s per N, no static threshold.
    assert!(within(v, 0.05, 0.25), "creep at 20 N: {v}");
    // The push is to the robot's right (−y at heading 0).
    assert!(o.y < y0);
}

#[test]
fn wall_push_leaves_robot_upright_and_able_to_back_away() {
    let p = WheeledParams {
        start_x: 13.0,
        ..quiet()
    };
    let mut sim = WheeledSim::new(p).unwrap();
    sim.set_motors([1.0; 4]).unwrap();
    let mut touched = false;
    for _ in 0..100 {
        sim.step(0.1).unwrap();
        touched |= sim.outputs().collision;
        let o = sim.outputs();
        assert!(o.x.is_finite() && o.y.is_finite() && o.uprightness.is_finite());
    }
    let o = sim.outputs().clone();
    assert!(
        touched && o.collision,
        "pressing into the wall must report collision"
    );
    assert!(o.uprightness > 0.95, "tipped: up.y = {}", o.uprightness);
    assert!(o.x < 16.0 && o.x > 15.0, "x {}", o.x);
    // At the wall the front is unloaded and the rear stalls (docs/design.md §5.6, §9.1).
    let rear = (o.wheel_load[2] + o.wheel_load[3]) / 2.0;
    let front = (o.wheel_load[0] + o.wheel_load[1]) / 2.0;
    assert!(rear > 2.0 * front, "loads at the wall {:?}", o.wheel_load);
    sim.set_motors([-1.0; 4]).unwrap();
    sim.step(3.0).unwrap();
    let b = sim.outputs();
    assert!(b.x < o.x - 4.0, "backed away only to {}", b.x);
    assert!(b.collision, "the 3 s step began at the wall");
    sim.step(0.1).unwrap();
    assert!(!sim.outputs().collision, "{:?}", sim.outputs());
}

#[test]
fn reversed_wheel_needs_the_opposite_command() {
    for k in 1..=4u32 {
        let p = WheeledParams {
            defect_wheel: k,
            ..quiet()
        };
        let mut sim = WheeledSim::new(p).unwrap();
        let o = steady(&mut sim, [1.0; 4], 2.0, 2.0);
        let i = k as usize - 1;
        // Three wheels forward, one backward: not straight at full speed.
        assert!(
            o.yaw_rate.abs() > 10.0 || o.forward_speed < 1.5,
            "wheel {k}: yaw {} speed {}",
            o.yaw_rate,
            o.forward_speed
        );
        // The reversed wheel is dragged forward by the others against its motor: its sensor
        // (which sees the reversed sense) reads negative; the others positive.
        assert!(
            o.wheel_velocity[i] < 0.0,
            "wheel {k} sensor {:?}",
            o.wheel_velocity
        );
        for j in (0..4).filter(|&j| j != i) {
            assert!(
                o.wheel_velocity[j] > 0.0,
                "wheel {} sensor {:?}",
                j + 1,
                o.wheel_velocity
            );
        }
        // With that wheel's command negated the robot drives straight and all sensors read +1.
        let mut cmd = [1.0; 4];
        cmd[i] = -1.0;
        let mut sim = WheeledSim::new(WheeledParams {
            defect_wheel: k,
            ..quiet()
        })
        .unwrap();
        let o = steady(&mut sim, cmd, 2.0, 2.0);
        assert!(
            within(o.forward_speed, 2.5, 0.1),
            "wheel {k} corrected: speed {}",
            o.forward_speed
        );
        assert!(
            o.yaw_rate.abs() < 2.0,
            "wheel {k} corrected: yaw {}",
            o.yaw_rate
        );
        for j in 0..4 {
            // Each sensor agrees with its own command (the reversed one reads −1 at command −1).
            assert!(
                within(o.wheel_velocity[j] * cmd[j], 1.0, 0.05),
                "sensors {:?}",
                o.wheel_velocity
            );
        }
    }
}

#[test]
fn motor_only_defect_flips_the_command_but_not_the_sensor() {
    let p = WheeledParams {
        defect_wheel: 2,
        defect_mode: DefectMode::MotorOnly,
        ..quiet()
    };
    let mut sim = WheeledSim::new(p).unwrap();
    let o = steady(&mut sim, [1.0, -1.0, 1.0, 1.0], 2.0, 2.0);
    // Negating the command undoes the defect; the sensor shows the true (forward) rotation.
    assert!(
        within(o.forward_speed, 2.5, 0.1),
        "speed {}",
        o.forward_speed
    );
    assert!(
        within(o.wheel_velocity[1], 1.0, 0.05),
        "sensors {:?}",
        o.wheel_velocity
    );
}

#[test]
fn defect_switched_during_a_run_updates_the_world() {
    let mut sim = WheeledSim::new(quiet()).unwrap();
    let o = steady(&mut sim, [1.0; 4], 1.0, 0.5);
    assert!(o.yaw_rate.abs() < 1.0);
    sim.set_defect(3, DefectMode::ReversedWheel).unwrap();
    let o = steady(&mut sim, [1.0; 4], 1.5, 0.5);
    assert!(
        o.wheel_velocity[2] < 0.0 && o.yaw_rate.abs() > 10.0,
        "{o:?}"
    );
    sim.set_defect(0, DefectMode::ReversedWheel).unwrap();
    let o = steady(&mut sim, [1.0; 4], 1.5, 0.5);
    assert!(
        within(o.forward_speed, 2.5, 0.1) && o.yaw_rate.abs() < 1.0,
        "repaired: {o:?}"
    );
    assert!(sim.set_defect(5, DefectMode::ReversedWheel).is_err());
}

/// The boxes the robot collides with are where the plant's variables say (what the experiments
/// read and draw: `obstacle_x/y[i]`, `obstacle_size_x/y[i]`, computed by `WheeledParams::arena`),
/// for other sizes, offsets and goal squares than the defaults too.
#[test]
fn the_obstacle_colliders_are_where_the_plants_variables_say() {
    for (size, offset, square) in [(2.0, 0.0, 16.0), (1.0, 1.0, 16.0), (3.0, 2.5, 20.0)] {
        let p = WheeledParams {
            obstacles: true,
            obstacle_size: size,
            obstacle_offset: offset,
            goal_square: square,
            ..quiet()
        };
        let arena = p.arena();
        let sim = WheeledSim::new(p).unwrap();
        let boxes = sim.obstacle_colliders();
        for (i, (centre, side, enabled)) in boxes.into_iter().enumerate() {
            let case = format!("size {size}, offset {offset}, square {square}, box {i}");
            assert!(enabled, "{case}: collider disabled");
            // The world is f32: within its rounding of the f64 variables.
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-5 * b.abs().max(1.0);
            assert!(
                close(centre[0], arena.obstacle_x[i]) && close(centre[1], arena.obstacle_y[i]),
                "{case}: collider at {centre:?}, variables ({}, {})",
                arena.obstacle_x[i],
                arena.obstacle_y[i]
            );
            assert!(
                close(side[0], arena.obstacle_size_x[i])
                    && close(side[1], arena.obstacle_size_y[i]),
                "{case}: collider sides {side:?}, variables ({}, {})",
                arena.obstacle_size_x[i],
                arena.obstacle_size_y[i]
            );
        }
        // Not vacuous: the boxes sit on the four sides of the goal square, moved inwards.
        let r = square / 2.0 - offset;
        assert!(boxes.iter().all(|b| close_to_side(b.0, r)), "{boxes:?}");
    }
}

/// True if `c` lies on a side of the square of half-width `r` around the origin, at its middle.
fn close_to_side(c: [f64; 2], r: f64) -> bool {
    let (a, b) = (c[0].abs(), c[1].abs());
    ((a - r).abs() < 1e-5 && b < 1e-5) || ((b - r).abs() < 1e-5 && a < 1e-5)
}

#[test]
fn obstacles_switched_on_block_the_path() {
    // On the path from goal 1 (−8, 8) to goal 0 (8, 8) lies obstacle 0 at (0, 8).
    let run = |switch_on: bool| {
        let p = WheeledParams {
            start_x: -6.0,
            start_y: 8.0,
            ..quiet()
        };
        let mut sim = WheeledSim::new(p).unwrap();
        sim.set_motors([1.0; 4]).unwrap();
        sim.step(1.0).unwrap();
        assert!(!sim.outputs().collision);
        sim.set_obstacles(switch_on);
        let mut hit = false;
        for _ in 0..40 {
            sim.step(0.1).unwrap();
            hit |= sim.outputs().collision;
        }
        (hit, sim.outputs().x)
    };
    let (hit, x) = run(true);
    assert!(hit, "no collision with the box");
    assert!(x < -1.0, "drove through the box: x {x}");
    let (hit, x) = run(false);
    assert!(!hit && x > 2.0, "without obstacles: hit {hit}, x {x}");
}

#[test]
fn offset_obstacles_leave_the_straight_path_free() {
    // obstacle_offset 2 moves obstacle 0 from (0, 8) to (0, 6): a robot driving along y = 8
    // passes, one driving along y = 6 hits it.
    let run = |y: f64, offset: f64| {
        let p = WheeledParams {
            start_x: -6.0,
            start_y: y,
            obstacles: true,
            obstacle_offset: offset,
            ..quiet()
        };
        assert_eq!(p.obstacle_centre(0), [0.0, 8.0 - offset]);
        let mut sim = WheeledSim::new(p).unwrap();
        sim.set_motors([1.0; 4]).unwrap();
        let mut hit = false;
        for _ in 0..50 {
            sim.step(0.1).unwrap();
            hit |= sim.outputs().collision;
        }
        (hit, sim.outputs().x)
    };
    let (hit, x) = run(8.0, 2.0);
    assert!(
        !hit && x > 2.0,
        "path y = 8 with offset 2: hit {hit}, x {x}"
    );
    let (hit, x) = run(6.0, 2.0);
    assert!(
        hit && x < -1.0,
        "path y = 6 with offset 2: hit {hit}, x {x}"
    );
    let far = WheeledParams {
        obstacle_offset: -8.0,
        ..quiet()
    };
    let e = WheeledSim::new(far).err().expect("outside the arena");
    assert!(e.to_string().contains("obstacle_offset"), "{e}");
}
