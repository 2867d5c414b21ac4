//! Model G learns the response strengths online.

#![allow(clippy::needless_range_loop)]

mod common;
use common::Sim;
use fmu_framework::pre::ModelG;
use fmu_framework::Preprocessing4;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

#[test]
fn fmu_model_g_converges_to_true_strengths_under_noise() {
    let b_true = [0.8, 1.2, -0.5, 2.0];
    let mut pre = Sim::<Preprocessing4>::new();
    pre.init().unwrap();
    assert_eq!(pre.rs("b", 4), vec![1.0; 4], "b starts at b_init = 1");
    let mut rng = Pcg64::seed_from_u64(42);
    let mut y_prev = [0.0; 4];
    for _ in 0..30_000 {
        // x^R(t+1) = b y^R(t) + uniform noise of ±0.1 (std 0.058).
        let x: Vec<f64> = (0..4)
            .map(|i| b_true[i] * y_prev[i] + rng.random_range(-0.1..0.1))
            .collect();
        pre.set_rs("xR", &x).set_rs("yR", &y_prev);
        pre.step(0.1).unwrap();
        y_prev = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
    }
    let b = pre.rs("b", 4);
    for i in 0..4 {
        // Stationary LMS spread here is ~0.003; 0.02 is a wide margin, 20× below the start error.
        assert!(
            (b[i] - b_true[i]).abs() < 0.02,
            "b[{}] = {} vs {}",
            i + 1,
            b[i],
            b_true[i]
        );
        assert_eq!(pre.r(&format!("B[{0},{0}]", i + 1)), b[i]);
    }
    assert_eq!(pre.r("B[1,2]"), 0.0);
}

#[test]
fn learning_can_be_switched_off_and_on() {
    let mut pre = Sim::<Preprocessing4>::new();
    pre.set_bool("learn_b", false).set("b_init", 0.5);
    pre.init().unwrap();
    for _ in 0..100 {
        pre.set_rs("xR", &[0.9; 4]).set_rs("yR", &[0.5; 4]);
        pre.step(0.1).unwrap();
    }
    assert_eq!(pre.rs("b", 4), vec![0.5; 4]);
    pre.set_bool("learn_b", true); // tunable
    for _ in 0..3000 {
        pre.set_rs("xR", &[0.9; 4]).set_rs("yR", &[0.5; 4]);
        pre.step(0.1).unwrap();
    }
    for b in pre.rs("b", 4) {
        assert!((b - 1.8).abs() < 1e-3, "{b}");
    }
}

#[test]
fn full_model_g_converges_to_the_true_matrix_under_noise() {
    let b_true = [[0.8, 0.9, 0.0], [0.0, 1.1, -0.4], [0.3, 0.0, 0.7]];
    let mut g = ModelG::full(3, 1.0);
    let mut rng = Pcg64::seed_from_u64(9);
    for _ in 0..60_000 {
        let y: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let x: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| b_true[i][j] * y[j]).sum::<f64>() + rng.random_range(-0.1..0.1))
            .collect();
        g.learn(&x, &y, 0.01);
    }
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (g.b_ij(i, j) - b_true[i][j]).abs() < 0.02,
                "B[{i}][{j}] = {}",
                g.b_ij(i, j)
            );
        }
    }
}

#[test]
fn pre_applies_eq3_with_the_given_p_q() {
    let mut pre = Sim::<Preprocessing4>::new();
    pre.set_bool("learn_b", false).set("b_init", 0.8);
    pre.init().unwrap();
    pre.set_rs("xR", &[0.1, -0.2, 0.3, 0.5])
        .set_rs("p", &[0.5, 1.0, 0.4, 2.0])
        .set_rs("q", &[-0.4, 0.0, 0.2, 0.1]);
    pre.step(0.1).unwrap();
    let xc = pre.rs("xC", 4);
    let expect = [
        (0.1 + 0.8 * 0.4) / 0.5,
        -0.2,
        (0.3 - 0.16) / 0.4,
        (0.5 - 0.08) / 2.0,
    ];
    for i in 0..4 {
        assert!((xc[i] - expect[i]).abs() < 1e-12, "{xc:?}");
    }
}
