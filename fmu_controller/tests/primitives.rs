//! Primitives4: drives straight, reverses when its wheel readings collapse, and only then.
#![allow(clippy::needless_range_loop)]

mod common;

use common::Inst;
use fmu_controller::{Primitives, Primitives4, PrimitivesParams};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Readings of a robot that drives freely at its command (every wheel ≈ command) or pushes
/// into a wall (front pair spins at the command, rear pair held at 0.07 of it,
/// docs/design.md §5.6), plus colored-ish noise of the plant's size.
fn readings(cmd: f64, wall: bool, rng: &mut Pcg64) -> [f64; 4] {
    let mut x = [cmd; 4];
    if wall {
        x[2] *= 0.07;
        x[3] *= 0.07;
    }
    for v in &mut x {
        *v += rng.random_range(-0.05..0.05);
    }
    x
}

#[test]
fn drives_straight_and_reverses_only_at_a_wall() {
    let vars = Primitives4::vars();
    let mut inst = Inst::<Primitives4>::new(|_| {}).unwrap();
    let mut rng = Pcg64::seed_from_u64(3);
    let y = |inst: &Inst<Primitives4>| -> [f64; 4] {
        std::array::from_fn(|i| inst.values.real(vars.outputs.y[i]))
    };
    // At rest at the start (readings 0): the start hold keeps it from reversing at once.
    for _ in 0..10 {
        for i in 0..4 {
            inst.values.set_real(vars.inputs.x[i], 0.0);
        }
        inst.step(0.1);
        assert_eq!(y(&inst), [1.0; 4]);
    }
    // Free driving for 60 s: never reverses.
    for _ in 0..600 {
        let x = readings(y(&inst)[0], false, &mut rng);
        for i in 0..4 {
            inst.values.set_real(vars.inputs.x[i], x[i]);
        }
        inst.step(0.1);
    }
    assert_eq!(y(&inst), [1.0; 4]);
    assert_eq!(inst.values.int(vars.locals.reversals), 0);
    // Hits a wall: reverses within stall_time (0.3 s = 3 steps), all four outputs at once.
    let mut steps_to_reverse = None;
    for k in 0..20 {
        let x = readings(1.0, true, &mut rng);
        for i in 0..4 {
            inst.values.set_real(vars.inputs.x[i], x[i]);
        }
        inst.step(0.1);
        if y(&inst) == [-1.0; 4] {
            steps_to_reverse = Some(k + 1);
            break;
        }
        assert_eq!(y(&inst), [1.0; 4]);
    }
    assert_eq!(steps_to_reverse, Some(3));
    assert_eq!(inst.values.int(vars.locals.direction), -1);
    assert_eq!(inst.values.int(vars.locals.reversals), 1);
    // Decelerating and driving back: readings pass through zero during the hold, no flip-flop.
    for k in 0..15 {
        let r = 1.0 - 2.0 * (k as f64 / 8.0).min(1.0);
        for i in 0..4 {
            inst.values.set_real(vars.inputs.x[i], r);
        }
        inst.step(0.1);
        assert_eq!(y(&inst), [-1.0; 4], "k {k}");
    }
    for _ in 0..300 {
        let x = readings(-1.0, false, &mut rng);
        for i in 0..4 {
            inst.values.set_real(vars.inputs.x[i], x[i]);
        }
        inst.step(0.1);
    }
    assert_eq!(inst.values.int(vars.locals.reversals), 1);
    assert_eq!(y(&inst), [-1.0; 4]);
}

#[test]
fn a_short_dip_does_not_reverse() {
    let p = PrimitivesParams {
        reverse_hold: 0.0,
        ..Default::default()
    };
    let mut c = Primitives::new(p);
    let mut y = [0.0; 4];
    for k in 0..100 {
        // Two-step dips (0.2 s < stall_time) every 10 steps.
        let x = if k % 10 < 2 {
            [1.0, 1.0, 0.07, 0.07]
        } else {
            [1.0; 4]
        };
        c.step(0.1, &x, &mut y);
    }
    assert_eq!(c.reversals(), 0);
    // Stuck with all wheels stopped reverses too, and keeps reversing while stuck.
    for _ in 0..30 {
        c.step(0.1, &[0.0; 4], &mut y);
    }
    assert!(c.reversals() >= 2, "reversals {}", c.reversals());
}

#[test]
fn cannot_compensate_a_reversed_wheel() {
    // The defect: wheel 2 turns against its command. The primitives keep commanding the same
    // sign on all four wheels whatever they read — no adaptation.
    let mut c = Primitives::new(PrimitivesParams::default());
    let mut y = [0.0; 4];
    for _ in 0..200 {
        let x = [y[0] * 0.6, -y[1] * 0.6, y[2] * 0.6, y[3] * 0.6];
        c.step(0.1, &x, &mut y);
        assert!(y.iter().all(|&v| v == y[0]), "outputs differ: {y:?}");
    }
    // With three wheels at 0.6 and one at −0.6 the mean is 0.3: it takes this for a wall and
    // reverses over and over.
    assert!(c.reversals() > 5);
}

#[test]
fn speed_scales_commands_and_threshold() {
    let p = PrimitivesParams {
        speed: 0.5,
        reverse_hold: 0.0,
        ..Default::default()
    };
    let mut c = Primitives::new(p);
    let mut y = [0.0; 4];
    for _ in 0..50 {
        c.step(0.1, &[0.5; 4], &mut y);
    }
    assert_eq!((y, c.reversals()), ([0.5; 4], 0));
    for _ in 0..3 {
        c.step(0.1, &[0.5, 0.5, 0.035, 0.035], &mut y);
    }
    assert_eq!((y, c.reversals()), ([-0.5; 4], 1));
}
