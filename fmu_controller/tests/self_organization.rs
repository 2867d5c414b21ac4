//! Closed-loop behaviour of Homeokinesis1 on the world x_{t+1} = 0.8·y_t + noise.

mod common;

use common::{real_vr, Inst};
use fmi2::Values;
use fmu_controller::Homeokinesis1;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Noise amplitude of the world (uniform in ±NOISE). The learning rule's updates scale with
/// E = (ξ/L)², i.e. with the noise power: at ±0.01 C moves by ~1e-5 per step and nothing
/// happens in thousands of steps; at ±0.1 (the order of the plant's sensor noise plus its
/// unmodelled dynamics) C crosses the critical loop gain within ~500 steps.
const NOISE: f64 = 0.1;
/// Steps per run and the window at the end that is averaged.
const STEPS: usize = 3000;
const WINDOW: usize = 500;

struct Run {
    mean_abs_y: f64,
    mean_abs_x: f64,
    max_e: f64,
    c: f64,
    a: f64,
}

/// Runs `steps` steps of the closed loop x_{t+1} = 0.8·y_t + U(±NOISE).
fn run(seed: u64, steps: usize, setup: impl FnOnce(&mut Values)) -> Run {
    let mut inst = Inst::<Homeokinesis1>::new(setup).unwrap();
    let (xv, yv, ev) = (
        real_vr::<Homeokinesis1>("x[1]"),
        real_vr::<Homeokinesis1>("y[1]"),
        real_vr::<Homeokinesis1>("E"),
    );
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut x = 0.0;
    let (mut sy, mut sx, mut emax) = (0.0, 0.0, 0.0f64);
    for k in 0..steps {
        inst.values.set_real(xv, x);
        inst.step(0.1);
        let y = inst.values.real(yv);
        let e = inst.values.real(ev);
        assert!(y.is_finite() && e.is_finite(), "step {k}: y {y} E {e}");
        emax = emax.max(e);
        if k >= steps - WINDOW {
            sy += y.abs();
            sx += x.abs();
        }
        x = 0.8 * y + rng.random_range(-NOISE..NOISE);
    }
    let vars = Homeokinesis1::vars();
    Run {
        mean_abs_y: sy / WINDOW as f64,
        mean_abs_x: sx / WINDOW as f64,
        max_e: emax,
        c: inst.values.real(vars.locals.c[0]),
        a: inst.values.real(vars.locals.a[0]),
    }
}

#[test]
fn learning_drives_the_loop_away_from_zero() {
    for seed in 0..5 {
        let on = run(seed, STEPS, |_| {});
        let learning = Homeokinesis1::vars().params.learning;
        let off = run(seed, STEPS, |v| v.set_bool(learning, false));
        eprintln!(
            "seed {seed}: learning mean|y| {:.3} mean|x| {:.3} c {:.3} a {:.3} | off mean|y| {:.3}",
            on.mean_abs_y, on.mean_abs_x, on.c, on.a, off.mean_abs_y
        );
        // Self-organized: the loop gain 0.8·c exceeds 1, the loop leaves zero and stays active.
        assert!(on.c * 0.8 > 1.1, "seed {seed}: c {}", on.c);
        assert!(
            on.mean_abs_y > 0.4,
            "seed {seed}: mean |y| {}",
            on.mean_abs_y
        );
        assert!(
            on.mean_abs_x > 0.3,
            "seed {seed}: mean |x| {}",
            on.mean_abs_x
        );
        // The model learned the world's gain 0.8.
        assert!((on.a - 0.8).abs() < 0.06, "seed {seed}: a {}", on.a);
        // Without learning the same world stays at the noise level.
        assert!(
            off.mean_abs_y < 0.12,
            "seed {seed}: no learning, mean |y| {}",
            off.mean_abs_y
        );
        assert!(off.mean_abs_y * 3.0 < on.mean_abs_y);
    }
}

#[test]
fn without_learning_small_noise_stays_near_zero() {
    // The brief's literal setting: ±0.01 noise, learning off, 1000 steps.
    let learning = Homeokinesis1::vars().params.learning;
    for seed in 0..5 {
        let mut inst = Inst::<Homeokinesis1>::new(|v| v.set_bool(learning, false)).unwrap();
        let vars = Homeokinesis1::vars();
        let mut rng = Pcg64::seed_from_u64(seed);
        let (mut x, mut sy) = (0.0, 0.0);
        for k in 0..1000 {
            inst.values.set_real(vars.inputs.x[0], x);
            inst.step(0.1);
            let y = inst.values.real(vars.outputs.y[0]);
            if k >= 800 {
                sy += y.abs();
            }
            x = 0.8 * y + rng.random_range(-0.01..0.01);
        }
        assert!(sy / 200.0 < 0.1, "seed {seed}: mean |y| {}", sy / 200.0);
        assert_eq!(
            inst.values.real(vars.locals.c[0]),
            1.0,
            "C must stay frozen"
        );
    }
}

#[test]
fn error_stays_finite_when_the_loop_is_singular() {
    let vars = Homeokinesis1::vars();
    for (a, c) in [
        (0.0, 1.0),
        (1.0, 0.0),
        (0.0, 0.0),
        (1e-12, 1.0),
        (1.0, 1e-300),
        (1e-200, 1e-200),
    ] {
        let r = run(7, 500, |v| {
            v.set_real(vars.params.a_init, a);
            v.set_real(vars.params.c_init, c);
        });
        eprintln!(
            "a_init {a:e} c_init {c:e}: mean|y| {:.3} max E {:e} c {:.3} a {:.3}",
            r.mean_abs_y, r.max_e, r.c, r.a
        );
        assert!(r.max_e.is_finite() && r.max_e < 1e12, "max E {}", r.max_e);
        assert!(r.mean_abs_y.is_finite() && r.c.is_finite() && r.a.is_finite());
    }
}
