//! The analytic updates of the learning rule against finite differences of the Time-Loop Error.

use fmu_controller::{learning_deltas, time_loop_error, Homeokinetic, HomeokineticParams};
use nalgebra::{DMatrix, DVector};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

struct Case {
    c: DMatrix<f64>,
    a: DMatrix<f64>,
    h: DVector<f64>,
    xp: DVector<f64>,
    yp: DVector<f64>,
    x: DVector<f64>,
}

/// Random state: C and A around ±identity-scaled diagonals (so L is far from singular and the
/// exact LU path is taken), off-diagonals and vectors uniform.
fn case(n: usize, seed: u64) -> Case {
    let mut r = Pcg64::seed_from_u64(seed);
    let mut u = |lo: f64, hi: f64| r.random_range(lo..hi);
    let mat = |u: &mut dyn FnMut(f64, f64) -> f64| {
        DMatrix::from_fn(n, n, |i, j| if i == j { u(0.8, 1.6) } else { u(-0.3, 0.3) })
    };
    let c = mat(&mut u);
    let a = mat(&mut u);
    let h = DVector::from_fn(n, |_, _| u(-0.5, 0.5));
    let xp = DVector::from_fn(n, |_, _| u(-0.9, 0.9));
    let yp = DVector::from_fn(n, |_, _| u(-0.9, 0.9));
    let x = DVector::from_fn(n, |_, _| u(-0.9, 0.9));
    Case { c, a, h, xp, yp, x }
}

fn params(eps: f64) -> HomeokineticParams {
    HomeokineticParams {
        eps,
        factor_a: 0.7,
        ..Default::default()
    }
}

/// Central differences of E with respect to every C[i,j] and h[i].
fn fd(k: &Case, ridge: f64) -> (DMatrix<f64>, DVector<f64>) {
    let n = k.h.len();
    let e =
        |c: &DMatrix<f64>, h: &DVector<f64>| time_loop_error(c, &k.a, h, &k.xp, &k.yp, &k.x, ridge);
    let mut gc = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let d = 1e-6 * k.c[(i, j)].abs().max(1.0);
            let (mut cp, mut cm) = (k.c.clone(), k.c.clone());
            cp[(i, j)] += d;
            cm[(i, j)] -= d;
            gc[(i, j)] = (e(&cp, &k.h) - e(&cm, &k.h)) / (2.0 * d);
        }
    }
    let mut gh = DVector::zeros(n);
    for i in 0..n {
        let d = 1e-6;
        let (mut hp, mut hm) = (k.h.clone(), k.h.clone());
        hp[i] += d;
        hm[i] -= d;
        gh[i] = (e(&k.c, &hp) - e(&k.c, &hm)) / (2.0 * d);
    }
    (gc, gh)
}

/// |a − b| ≤ tol·(|b| + 1e-3·max|b|) element-wise.
fn assert_close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(scale > 1e-8, "{what}: degenerate reference");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= tol * (y.abs() + 1e-3 * scale),
            "{what}[{i}]: analytic {x} vs finite differences {y}"
        );
    }
}

#[test]
fn analytic_updates_are_minus_eps_times_the_gradient() {
    let eps = 0.1;
    for n in [1usize, 3, 5] {
        for seed in 0..6 {
            let k = case(n, 100 * n as u64 + seed);
            let p = params(eps);
            let d = learning_deltas(&k.c, &k.a, &k.h, &k.xp, &k.yp, &k.x, &p);
            assert!(
                !d.ridge_used,
                "n {n} seed {seed}: L unexpectedly near singular"
            );
            assert!(d.e > 1e-4, "E too small to test: {}", d.e);
            let (gc, gh) = fd(&k, p.ridge);
            let want_c = gc * (-eps);
            let want_h = gh * (-eps);
            assert_close(
                &format!("n{n} s{seed} dC"),
                d.d_c.as_slice(),
                want_c.as_slice(),
                1e-5,
            );
            assert_close(
                &format!("n{n} s{seed} dh"),
                d.d_h.as_slice(),
                want_h.as_slice(),
                1e-5,
            );
            // ΔA = ε·factor_a·ξ y'ᵀ with ξ = x − A y'.
            let xi = &k.x - &k.a * &k.yp;
            let want_a = &xi * k.yp.transpose() * (eps * p.factor_a);
            assert!((&d.d_a - want_a).amax() < 1e-14);
            // E = vᵀv with v = L⁻¹ξ, L = A diag(g') C: an independent nalgebra computation.
            let z = &k.c * &k.xp + &k.h;
            let g = DMatrix::from_diagonal(&z.map(|z| 1.0 - z.tanh().powi(2)));
            let l = &k.a * g * &k.c;
            let v = l.lu().solve(&xi).unwrap();
            assert!((d.e - v.norm_squared()).abs() <= 1e-10 * d.e);
        }
    }
}

#[test]
fn learn_bias_off_leaves_h_and_keeps_the_c_gradient() {
    let k = case(3, 7);
    let on = learning_deltas(&k.c, &k.a, &k.h, &k.xp, &k.yp, &k.x, &params(0.1));
    let off = learning_deltas(
        &k.c,
        &k.a,
        &k.h,
        &k.xp,
        &k.yp,
        &k.x,
        &HomeokineticParams {
            learn_bias: false,
            ..params(0.1)
        },
    );
    assert!(off.d_h.iter().all(|&v| v == 0.0));
    assert!(on.d_h.amax() > 0.0);
    assert_eq!(on.d_c, off.d_c);
}

#[test]
fn one_dimensional_closed_form_matches() {
    let eps = 0.1;
    let mut r = Pcg64::seed_from_u64(42);
    for _ in 0..50 {
        let c = r.random_range(0.3..2.0) * if r.random_bool(0.5) { 1.0 } else { -1.0 };
        let a = r.random_range(0.3..2.0);
        let h = r.random_range(-0.5..0.5);
        let (xp, yp, x) = (
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
            r.random_range(-1.0..1.0),
        );
        let m = |v: f64| DMatrix::from_element(1, 1, v);
        let s = |v: f64| DVector::from_element(1, v);
        let d = learning_deltas(&m(c), &m(a), &s(h), &s(xp), &s(yp), &s(x), &params(eps));
        let u = (c * xp + h).tanh();
        let xi = x - a * yp;
        let e = (xi / (a * (1.0 - u * u) * c)).powi(2);
        let tol = |want: f64| 1e-10 * want.abs().max(1e-12);
        assert!((d.e - e).abs() <= tol(e), "E {} vs {e}", d.e);
        let dc = 2.0 * eps * e * (1.0 / c - 2.0 * xp * u);
        let dh = -4.0 * eps * e * u;
        let da = eps * 0.7 * xi * yp;
        assert!(
            (d.d_c[0] - dc).abs() <= tol(dc) + 1e-14,
            "dc {} vs {dc}",
            d.d_c[0]
        );
        assert!(
            (d.d_h[0] - dh).abs() <= tol(dh) + 1e-14,
            "dh {} vs {dh}",
            d.d_h[0]
        );
        assert!((d.d_a[0] - da).abs() <= 1e-15);
    }
}

#[test]
fn near_singular_loop_uses_the_ridge_pseudo_inverse() {
    // A = 1e-9·I: L ≈ 1e-9, far below 10·√ridge. v = Lξ/(L² + λ) stays small and finite.
    let k = case(3, 3);
    let a = DMatrix::identity(3, 3) * 1e-9;
    let d = learning_deltas(&k.c, &a, &k.h, &k.xp, &k.yp, &k.x, &params(0.1));
    assert!(d.ridge_used);
    assert!(d.e.is_finite() && d.e < 1.0, "E {}", d.e);
    // Reference: v = (LᵀL + λI)⁻¹Lᵀξ computed independently.
    let z = &k.c * &k.xp + &k.h;
    let g = DMatrix::from_diagonal(&z.map(|z| 1.0 - z.tanh().powi(2)));
    let l = &a * g * &k.c;
    let xi = &k.x - &a * &k.yp;
    let m = l.transpose() * &l + DMatrix::identity(3, 3) * 1e-6;
    let v = m.lu().solve(&(l.transpose() * xi)).unwrap();
    assert!((d.e - v.norm_squared()).abs() <= 1e-9 * v.norm_squared().max(1e-30));
    // Exactly singular (C = 0): E = 0, updates finite.
    let d0 = learning_deltas(
        &DMatrix::zeros(3, 3),
        &k.a,
        &k.h,
        &k.xp,
        &k.yp,
        &k.x,
        &params(0.1),
    );
    assert!(d0.ridge_used && d0.e == 0.0);
    assert!(d0.d_c.iter().chain(d0.d_a.iter()).all(|v| v.is_finite()));
}

/// The controller applies exactly the clipped learning deltas of its own state.
#[test]
fn step_applies_the_clipped_deltas() {
    for (n, clip) in [(1usize, 1e9), (3, 1e9), (3, 1e-3)] {
        let p = HomeokineticParams {
            warmup_steps: 2,
            update_clip: clip,
            ..params(0.1)
        };
        let mut ctrl = Homeokinetic::new(n, p.clone()).unwrap();
        let mut r = Pcg64::seed_from_u64(n as u64);
        let mut y = vec![0.0; n];
        let mut prev: Option<(Vec<f64>, Vec<f64>)> = None;
        for t in 0..20 {
            let x: Vec<f64> = (0..n).map(|_| r.random_range(-0.8..0.8)).collect();
            let (c0, a0, h0) = (ctrl.c().clone(), ctrl.a().clone(), ctrl.h().clone());
            ctrl.step(&x, &mut y);
            // Control used C, h before the update: y = tanh(C x + h) with s4avg = 1.
            let want_y = (&c0 * DVector::from_column_slice(&x) + &h0).map(f64::tanh);
            assert!((DVector::from_column_slice(&y) - want_y).amax() < 1e-14);
            if let Some((xp, yp)) = &prev {
                let d = learning_deltas(
                    &c0,
                    &a0,
                    &h0,
                    &DVector::from_column_slice(xp),
                    &DVector::from_column_slice(yp),
                    &DVector::from_column_slice(&x),
                    &p,
                );
                assert_eq!(ctrl.error(), d.e);
                let cl = |m: f64| m.clamp(-clip, clip);
                if t > 2 {
                    assert!((ctrl.c() - (&c0 + d.d_c.map(cl))).amax() < 1e-15, "t {t} C");
                    assert!((ctrl.h() - (&h0 + d.d_h.map(cl))).amax() < 1e-15, "t {t} h");
                    assert!((ctrl.a() - (&a0 + d.d_a.map(cl))).amax() < 1e-15, "t {t} A");
                    if clip < 1.0 {
                        assert!((ctrl.c() - &c0).amax() <= clip * (1.0 + 1e-12));
                    }
                } else {
                    assert_eq!(ctrl.c(), &c0, "no learning during warmup");
                    assert_eq!(ctrl.a(), &a0);
                }
            }
            prev = Some((x, y.clone()));
        }
    }
}
