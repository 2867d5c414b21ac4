//! Closed-loop behaviour of Homeokinesis1 on the world x_{t+1} = 0.8·y_t + noise.

mod common;

use common::{real_vr, Inst};
use fmi2::Values;
use fmu_controller::Homeokinesis1;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Runs `steps` steps; returns (mean |y| over the last 200, mean |x| over the last 200, max E).
fn run(seed: u64, steps: usize, setup: impl FnOnce(&mut Values)) -> (f64, f64, f64) {
    let mut inst = Inst::<Homeokinesis1>::new(setup).unwrap();
    let (xv, yv, ev) = (real_vr::<Homeokinesis1>("x[1]"), real_vr::<Homeokinesis1>("y[1]"), real_vr::<Homeokinesis1>("E"));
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
        if k >= steps - 200 {
            sy += y.abs();
            sx += x.abs();
        }
        x = 0.8 * y + rng.random_range(-0.01..0.01);
    }
    (sy / 200.0, sx / 200.0, emax)
}

#[test]
fn learning_drives_the_loop_away_from_zero() {
    for seed in 0..5 {
        let (my, mx, _) = run(seed, 1000, |_| {});
        eprintln!("seed {seed}: mean|y| {my:.3} mean|x| {mx:.3}");
        assert!(my > 0.5, "seed {seed}: mean |y| {my}");
        assert!(mx > 0.4, "seed {seed}: mean |x| {mx}");
    }
}

#[test]
fn without_learning_the_loop_stays_near_zero() {
    let learning = fmi2::BoolVar(Homeokinesis1::vars().learning.0);
    for seed in 0..5 {
        let (my, mx, _) = run(seed, 1000, |v| v.set_bool(learning, false));
        eprintln!("seed {seed}: no learning mean|y| {my:.4} mean|x| {mx:.4}");
        assert!(my < 0.1, "seed {seed}: mean |y| {my}");
        assert!(mx < 0.1, "seed {seed}: mean |x| {mx}");
    }
}

#[test]
fn error_stays_finite_when_the_loop_is_singular() {
    let vars = Homeokinesis1::vars();
    for (a, c) in [(0.0, 1.0), (1.0, 0.0), (0.0, 0.0), (1e-12, 1.0), (1.0, 1e-300)] {
        let (my, _, emax) = run(7, 500, |v| {
            v.set_real(vars.a_init, a);
            v.set_real(vars.c_init, c);
        });
        eprintln!("a_init {a} c_init {c}: mean|y| {my} max E {emax}");
        assert!(emax.is_finite() && my.is_finite());
    }
}
