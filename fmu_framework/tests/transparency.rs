//! Transparency (paper Sec. 3): with a learned model G the controller sees the same x^C with
//! any p, q as with the identity framework.

#![allow(clippy::needless_range_loop)]

mod common;
use common::Sim;
use fmu_framework::pre::{postprocess, preprocess_general, preprocess_simplified, ModelG};
use fmu_framework::{Postprocessing, Preprocessing};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

const K: usize = 4;

/// The closed loop Pre → (open-loop controller yC) → Post → linear plant, with Post in
/// `external` mode. `pq(step)` gives p_in, q_in; `plant(yR)` gives the next xR.
/// Returns x^C for every step.
fn run_loop(
    general: bool,
    eps_b: f64,
    steps: usize,
    y_c: &[[f64; K]],
    pq: &dyn Fn(usize) -> ([f64; K], [f64; K]),
    plant: &dyn Fn(&[f64]) -> Vec<f64>,
) -> Vec<[f64; K]> {
    let mut pre = Sim::<Preprocessing<K>>::new();
    pre.set_bool("general", general).set("eps_b", eps_b);
    let mut post = Sim::<Postprocessing<K>>::new();
    post.set_str("mode", "external");
    pre.init().unwrap();
    post.init().unwrap();
    let mut x_r = vec![0.0; K];
    let mut out = Vec::with_capacity(steps);
    for n in 0..steps {
        // Pre sees x^R(t) and what Post applied over the last step.
        let (y_r, p, q) = (post.rs("yR", K), post.rs("p", K), post.rs("q", K));
        pre.set_rs("xR", &x_r)
            .set_rs("yR", &y_r)
            .set_rs("p", &p)
            .set_rs("q", &q);
        pre.step(0.1).unwrap();
        let xc = pre.rs("xC", K);
        out.push([xc[0], xc[1], xc[2], xc[3]]);
        let (pn, qn) = pq(n);
        post.set_rs("yC", &y_c[n])
            .set_rs("p_in", &pn)
            .set_rs("q_in", &qn);
        post.step(0.1).unwrap();
        x_r = plant(&post.rs("yR", K));
    }
    out
}

fn commands(steps: usize, seed: u64) -> Vec<[f64; K]> {
    let mut rng = Pcg64::seed_from_u64(seed);
    (0..steps)
        .map(|_| std::array::from_fn(|_| rng.random_range(-1.0..1.0)))
        .collect()
}

/// p ∈ {0.5, 1} and q ∈ [−0.4, 0] per channel, redrawn every 37 steps.
fn framework_pq(seed: u64) -> impl Fn(usize) -> ([f64; K], [f64; K]) {
    move |n| {
        let mut rng = Pcg64::seed_from_u64(seed.wrapping_add((n / 37) as u64));
        let p = std::array::from_fn(|_| if rng.random_bool(0.5) { 0.5 } else { 1.0 });
        let q = std::array::from_fn(|_| rng.random_range(-0.4..=0.0));
        (p, q)
    }
}

fn identity_pq(_: usize) -> ([f64; K], [f64; K]) {
    ([1.0; K], [0.0; K])
}

#[test]
fn simplified_wiring_is_transparent_once_b_has_converged() {
    let b_true = [0.7, 1.3, 0.9, 1.15];
    let plant = move |y: &[f64]| (0..K).map(|i| b_true[i] * y[i]).collect::<Vec<_>>();
    let steps = 60_000;
    let y_c = commands(steps, 7);
    let ident = run_loop(false, 0.01, steps, &y_c, &identity_pq, &plant);
    let framed = run_loop(false, 0.01, steps, &y_c, &framework_pq(99), &plant);

    // With the identity framework the controller sees b_true · y^C(t−1) exactly.
    for n in 1..steps {
        for i in 0..K {
            assert!((ident[n][i] - b_true[i] * y_c[n - 1][i]).abs() < 1e-12);
        }
    }
    // Early on (b still near 1) the framework is visibly not transparent ...
    let early = (1..200)
        .flat_map(|n| (0..K).map(move |i| (n, i)))
        .map(|(n, i)| (framed[n][i] - ident[n][i]).abs())
        .fold(0.0, f64::max);
    assert!(early > 1e-2, "early max difference {early}");
    // ... and once model G has converged it is, to 1e-9.
    let late = (steps - 5_000..steps)
        .flat_map(|n| (0..K).map(move |i| (n, i)))
        .map(|(n, i)| (framed[n][i] - ident[n][i]).abs())
        .fold(0.0, f64::max);
    assert!(late < 1e-9, "late max difference {late}");
}

#[test]
fn general_wiring_is_transparent_with_cross_coupled_sensors() {
    // Every sensor responds to every motor (Eq. 2's case).
    let b_true = [
        [0.8, 0.9, 0.0, -0.2],
        [0.1, 1.1, 0.3, 0.0],
        [-0.3, 0.0, 0.9, 0.2],
        [0.0, 0.25, -0.1, 1.2],
    ];
    let plant = move |y: &[f64]| {
        (0..K)
            .map(|i| (0..K).map(|j| b_true[i][j] * y[j]).sum::<f64>())
            .collect::<Vec<_>>()
    };
    let steps = 30_000;
    let y_c = commands(steps, 11);
    let ident = run_loop(true, 0.05, steps, &y_c, &identity_pq, &plant);
    let framed = run_loop(true, 0.05, steps, &y_c, &framework_pq(5), &plant);
    let diff = |range: std::ops::Range<usize>| {
        range
            .flat_map(|n| (0..K).map(move |i| (n, i)))
            .map(|(n, i)| (framed[n][i] - ident[n][i]).abs())
            .fold(0.0, f64::max)
    };
    assert!(diff(2..200) > 1e-2);
    let late = diff(steps - 3_000..steps);
    assert!(late < 1e-9, "late max difference {late}");
    // What the controller sees is B y^C(t−1), the identity framework's view.
    for n in steps - 10..steps {
        for i in 0..K {
            let expect: f64 = (0..K).map(|j| b_true[i][j] * y_c[n - 1][j]).sum();
            assert!((framed[n][i] - expect).abs() < 1e-9);
        }
    }
}

#[test]
fn papers_worked_eq2_example() {
    // x^R_0 = 0.8 y^R_0 + 0.9 y^R_1 and b_00 = 0.8, b_01 = 0.9 give x^C_0 = b00 y^C_0 + b01 y^C_1.
    let mut g = ModelG::full(2, 1.0);
    g.set_b_ij(0, 0, 0.8);
    g.set_b_ij(0, 1, 0.9);
    g.set_b_ij(1, 0, 0.35);
    g.set_b_ij(1, 1, 1.1);
    let mut rng = Pcg64::seed_from_u64(3);
    for _ in 0..1000 {
        let y_c = [rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)];
        let p = [rng.random_range(0.2..1.5), rng.random_range(0.2..1.5)];
        let q = [rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5)];
        let y_r = [
            postprocess(y_c[0], p[0], q[0]),
            postprocess(y_c[1], p[1], q[1]),
        ];
        let x_r0 = 0.8 * y_r[0] + 0.9 * y_r[1];
        let r = preprocess_general(0, x_r0, g.row(0), &p, &q, &y_c);
        let den: f64 = y_c[0] * p[0] * 0.8 + y_c[1] * p[1] * 0.9;
        if den.abs() < 1e-3 {
            continue; // ill-conditioned draws test the guard below instead
        }
        assert!(!r.fell_back);
        let expect = 0.8 * y_c[0] + 0.9 * y_c[1];
        assert!(
            (r.x_c - expect).abs() < 1e-9 * (1.0 + 1.0 / den.abs()),
            "{} vs {expect}",
            r.x_c
        );
    }
}

#[test]
fn eq2_guard_falls_back_to_eq3() {
    let mut g = ModelG::full(2, 1.0);
    g.set_b_ij(0, 0, 0.8);
    g.set_b_ij(0, 1, 0.8);
    let (p, q) = ([0.5, 1.0], [-0.2, -0.1]);
    // All commands zero, and commands whose contributions cancel exactly.
    for y_c in [[0.0, 0.0], [1.0, -0.5]] {
        let r = preprocess_general(0, 0.3, g.row(0), &p, &q, &y_c);
        assert!(r.fell_back, "{y_c:?}");
        assert_eq!(r.x_c, preprocess_simplified(0.3, 0.8, 0.5, -0.2));
        assert!(r.x_c.is_finite());
    }
    let r = preprocess_general(0, 0.3, g.row(0), &p, &q, &[1.0, 0.0]);
    assert!(!r.fell_back);
}

#[test]
fn general_mode_with_diagonal_plant_matches_eq3() {
    // With a diagonal B both forms coincide: same x^C from the two FMU variants.
    let b_true = [0.7, 1.3, 0.9, 1.15];
    let plant = move |y: &[f64]| (0..K).map(|i| b_true[i] * y[i]).collect::<Vec<_>>();
    let steps = 400;
    let y_c = commands(steps, 2);
    // Same p on all channels: Eq. 2's weights then sum to 1/p and the two forms agree while
    // the off-diagonal B entries stay ~0.
    let pq = |_n: usize| ([0.5; K], [-0.3; K]);
    let a = run_loop(false, 0.0, steps, &y_c, &pq, &plant);
    let b = run_loop(true, 0.0, steps, &y_c, &pq, &plant);
    for n in 0..steps {
        for i in 0..K {
            assert!(
                (a[n][i] - b[n][i]).abs() < 1e-12,
                "step {n} ch {i}: {} vs {}",
                a[n][i],
                b[n][i]
            );
        }
    }
}
