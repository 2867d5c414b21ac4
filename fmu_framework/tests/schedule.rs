//! The hand's `schedule` mode and the plain modes of Post.

mod common;
use common::Sim;
use fmu_framework::{Postprocessing15, Postprocessing4};

const K: usize = 15;

#[test]
fn ramp_reaches_open_in_ramp_time_and_returns_on_trigger() {
    let mut post = Sim::<Postprocessing15>::new();
    post.set_str("mode", "schedule").set("ramp_time", 2.0);
    let y_c: Vec<f64> = (0..K).map(|i| -0.7 + 0.1 * i as f64).collect();
    post.set_rs("yC", &y_c).set_bool("trigger", false);
    post.init().unwrap();
    // At the start time the hand is not yet opened.
    assert_eq!(post.rs("p", K), vec![1.0; K]);
    assert_eq!(post.rs("q", K), vec![0.0; K]);
    let mut prev_p = 1.0;
    for n in 1..=25 {
        post.step(0.1).unwrap();
        let (p, q, y) = (post.rs("p", K), post.rs("q", K), post.rs("yR", K));
        for i in 0..K {
            assert_eq!(y[i], p[i] * y_c[i] + q[i]);
            assert_eq!(p[i], p[0]);
        }
        if n < 20 {
            // Still ramping, monotonically; strictly between the ends.
            assert!(p[0] < prev_p && p[0] > 0.4 + 1e-6, "step {n}: {}", p[0]);
            assert!(q[0] < 0.0 && q[0] > -0.4 + 1e-6);
        } else {
            // After ramp_time / h = 20 steps (the output at t = 2 s): exactly open.
            assert_eq!((p[0], q[0]), (0.4, -0.4), "step {n}");
        }
        prev_p = p[0];
    }
    // The ramp is smooth: the middle moves faster than the ends.
    // (S(λ) = 3λ² − 2λ³: at λ = 0.5 exactly halfway.)
    // An object arrives: back to 1, 0 in ramp_time.
    post.set_bool("trigger", true);
    for n in 1..=20 {
        post.step(0.1).unwrap();
        let p = post.r("p[1]");
        if n < 20 {
            assert!(p > 0.4 && p < 1.0, "step {n}: {p}");
        } else {
            assert_eq!((p, post.r("q[1]")), (1.0, 0.0));
            assert_eq!(post.rs("yR", K), y_c);
        }
    }
    // Reversal mid-ramp is continuous (no jump larger than one step's change).
    post.set_bool("trigger", false);
    for _ in 0..10 {
        post.step(0.1).unwrap();
    }
    let mid = post.r("p[1]");
    assert!(
        (mid - 0.7).abs() < 1e-12,
        "halfway (λ = 0.5, S = 0.5): {mid}"
    );
    post.set_bool("trigger", true);
    post.step(0.1).unwrap();
    assert!(post.r("p[1]") > mid && post.r("p[1]") - mid < 0.05);
}

#[test]
fn schedule_and_fixed_are_passive_before_active_from() {
    let mut post = Sim::<Postprocessing15>::new();
    post.set_str("mode", "schedule")
        .set("ramp_time", 1.0)
        .set("active_from", 5.0);
    post.set_bool("trigger", false).set_rs("yC", &[0.5; K]);
    post.init().unwrap();
    for n in 0..70 {
        post.step(0.1).unwrap();
        let p = post.r("p[3]");
        if n < 50 {
            assert_eq!(p, 1.0, "step {n}");
        } else if n >= 59 {
            assert_eq!(p, 0.4, "step {n}");
        } else {
            assert!(p < 1.0 && p > 0.4, "step {n}: {p}");
        }
    }

    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "fixed")
        .set("p0", 0.4)
        .set("q0", -0.4)
        .set("active_from", 180.0);
    post.set_rs("yC", &[0.5; 4]);
    post.init().unwrap();
    assert_eq!(post.rs("yR", 4), vec![0.5; 4]);
    for n in 0..2000 {
        post.step(0.1).unwrap();
        let want = if n < 1800 { 0.5 } else { 0.4 * 0.5 - 0.4 };
        assert_eq!(post.r("yR[2]"), want, "step {n}");
    }
}

#[test]
fn identity_fixed_and_external_modes() {
    let y_c = [0.5, -0.25, 1.0, -1.0];
    let mut post = Sim::<Postprocessing4>::new();
    post.set_rs("yC", &y_c);
    post.init().unwrap();
    post.step(0.1).unwrap();
    assert_eq!(
        post.rs("yR", 4),
        y_c.to_vec(),
        "identity is the default mode"
    );
    assert_eq!(post.i("state"), -1);
    assert_eq!(post.i("action"), -1);

    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "fixed")
        .set("p0", 0.5)
        .set("q0", 0.1)
        .set_rs("yC", &y_c);
    post.init().unwrap();
    assert_eq!(
        post.rs("yR", 4),
        y_c.iter().map(|y| 0.5 * y + 0.1).collect::<Vec<_>>()
    );

    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "external").set_rs("yC", &y_c);
    post.init().unwrap();
    post.set_rs("p_in", &[0.5, 1.0, 2.0, 0.1])
        .set_rs("q_in", &[0.0, -0.2, 0.3, 0.0]);
    post.step(0.1).unwrap();
    assert_eq!(post.rs("yR", 4), vec![0.25, -0.45, 2.3, -0.1]);
    assert_eq!(post.rs("p", 4), vec![0.5, 1.0, 2.0, 0.1]);
    assert_eq!(post.rs("q", 4), vec![0.0, -0.2, 0.3, 0.0]);
    // A non-positive p_in is an error naming the input.
    post.set("p_in[3]", 0.0);
    let e = post.step(0.1).unwrap_err();
    assert!(e.message.contains("p_in[3]"), "{}", e.message);
}
