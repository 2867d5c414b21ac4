//! The object-dropping environment: open hand catches, closed hand does not, trial length,
//! drop timing.

use fmu_plant::hand::{BallEvent, HandParams, HandSim, N_JOINTS};

/// Short trials: drops from t = 1, 0.5 s apart, balls held 4 s.
fn short(n: i32) -> HandParams {
    HandParams {
        noise: 0.0,
        drop_start: 1.0,
        drop_delay: 0.5,
        hold_time: 4.0,
        place_window: 3.0,
        objects_per_trial: n,
        ..HandParams::default()
    }
}

fn run(p: HandParams, motor: f64, seconds: f64) -> (HandSim, Vec<(f64, BallEvent)>) {
    let mut sim = HandSim::new(p, 0.0).unwrap();
    sim.set_motors(&[motor; N_JOINTS]);
    let mut events = Vec::new();
    for _ in 0..(seconds / 0.1).round() as usize {
        sim.advance(0.1).unwrap();
        events.extend(sim.take_events());
    }
    (sim, events)
}

#[test]
fn ball_dropped_onto_the_open_hand_is_placed() {
    let (sim, ev) = run(short(3), -1.0, 16.0);
    assert_eq!(sim.objects_dropped(), 3, "{ev:?}");
    assert_eq!(sim.objects_placed(), 3, "{ev:?}");
    // Each placed ball stays until hold_time (none falls off the open palm).
    assert!(!ev.iter().any(|e| e.1 == BallEvent::FellOff), "{ev:?}");
    assert_eq!(sim.objects_lost(), 0);
}

#[test]
fn ball_dropped_onto_the_closed_hand_is_not_placed() {
    let (sim, ev) = run(short(3), 1.0, 16.0);
    assert_eq!(sim.objects_dropped(), 3, "{ev:?}");
    assert_eq!(sim.objects_placed(), 0, "{ev:?}");
    // They were deflected by the curled fingers and fell off, well before hold_time.
    let falls = ev.iter().filter(|e| e.1 == BallEvent::FellOff).count();
    assert_eq!(falls, 3, "{ev:?}");
    assert_eq!(
        sim.objects_lost(),
        3,
        "the FMU's objects_lost counts the falls"
    );
}

#[test]
fn object_present_while_a_ball_lies_in_the_open_hand() {
    let mut sim = HandSim::new(short(1), 0.0).unwrap();
    sim.set_motors(&[-1.0; N_JOINTS]);
    sim.advance(1.0).unwrap(); // t = 1: the drop happens in the next physics step.
    assert!(!sim.object_present());
    sim.advance(0.1).unwrap();
    assert_eq!(sim.objects_dropped(), 1);
    // High above the palm: not yet in the hand.
    assert!(!sim.object_present(), "ball at {:?}", sim.ball_position());
    sim.advance(1.5).unwrap();
    assert!(sim.object_present(), "ball at {:?}", sim.ball_position());
    sim.advance(3.0).unwrap(); // t = 5.6 > drop + hold_time: removed.
    assert!(!sim.object_present());
    assert!(sim.ball_position().is_none());
}

#[test]
fn a_trial_drops_exactly_objects_per_trial_balls() {
    for n in [0, 1, 4] {
        // Balls fall off the closed hand quickly, so there would be room for many more drops.
        let (sim, ev) = run(short(n), 1.0, 20.0);
        assert_eq!(sim.objects_dropped(), n, "{ev:?}");
        let drops: Vec<i32> = ev
            .iter()
            .filter_map(|e| match e.1 {
                BallEvent::Dropped(k) => Some(k),
                _ => None,
            })
            .collect();
        assert_eq!(drops, (1..=n).collect::<Vec<_>>());
    }
}

#[test]
fn drops_begin_at_drop_start_and_wait_drop_delay_after_each_ball() {
    let p = HandParams {
        drop_start: 2.0,
        drop_delay: 1.0,
        ..short(3)
    };
    let (_, ev) = run(p, 1.0, 15.0);
    let mut last_end = None;
    let mut n = 0;
    for &(t, e) in &ev {
        match e {
            BallEvent::Dropped(_) => {
                n += 1;
                assert!(t >= 2.0 - 1e-9, "drop at {t} before drop_start");
                if let Some(end) = last_end {
                    let gap: f64 = t - end;
                    assert!(
                        (gap - 1.0).abs() < 0.011,
                        "drop {gap} s after the hand emptied"
                    );
                } else {
                    assert!((t - 2.0).abs() < 0.011, "first drop at {t}");
                }
            }
            BallEvent::FellOff | BallEvent::Removed => last_end = Some(t),
            BallEvent::Placed => {}
        }
    }
    assert_eq!(n, 3, "{ev:?}");
}

#[test]
fn no_drops_when_disabled_and_they_resume_when_enabled() {
    let mut sim = HandSim::new(short(2), 0.0).unwrap();
    sim.set_motors(&[-1.0; N_JOINTS]);
    sim.set_tunable(0.0, 1.0, false).unwrap();
    sim.advance(5.0).unwrap();
    assert_eq!(sim.objects_dropped(), 0);
    sim.set_tunable(0.0, 1.0, true).unwrap();
    sim.advance(0.1).unwrap();
    assert_eq!(sim.objects_dropped(), 1);
    assert!(sim
        .set_tunable(0.0, -1.0, true)
        .unwrap_err()
        .contains("drop_start"));
    assert!(sim
        .set_tunable(-0.1, 1.0, true)
        .unwrap_err()
        .contains("noise"));
}

#[test]
fn bad_parameters_are_rejected_naming_the_parameter() {
    let d = HandParams::default;
    let cases: Vec<(HandParams, &str)> = vec![
        (
            HandParams {
                objects_per_trial: -1,
                ..d()
            },
            "objects_per_trial",
        ),
        (
            HandParams {
                drop_delay: -1.0,
                ..d()
            },
            "drop_delay",
        ),
        (
            HandParams {
                drop_start: -5.0,
                ..d()
            },
            "drop_start",
        ),
        (
            HandParams {
                hold_time: -1.0,
                ..d()
            },
            "hold_time",
        ),
        (
            HandParams {
                place_window: 0.0,
                ..d()
            },
            "place_window",
        ),
        (
            HandParams {
                ball_radius: 0.0,
                ..d()
            },
            "ball_radius",
        ),
        (
            HandParams {
                ball_mass: -0.3,
                ..d()
            },
            "ball_mass",
        ),
        (
            HandParams {
                drop_height: 0.1,
                ..d()
            },
            "drop_height",
        ),
        (
            HandParams {
                drop_offset: f64::NAN,
                ..d()
            },
            "drop_offset",
        ),
        (
            HandParams {
                noise: -0.05,
                ..d()
            },
            "noise",
        ),
        (
            HandParams {
                physics_step: 0.0,
                ..d()
            },
            "physics_step",
        ),
        (
            HandParams {
                servo_torque: 0.0,
                ..d()
            },
            "servo_torque",
        ),
    ];
    for (p, name) in cases {
        let e = HandSim::new(p, 0.0).err().expect(name);
        assert!(e.contains(name), "{name}: {e}");
    }
    assert!(HandSim::new(d(), 0.0).is_ok());
}
