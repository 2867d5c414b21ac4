//! The wheeled robot's Q-learner (paper Sec. 5.1, docs/design.md §4.5).

mod common;
use common::Sim;
use fmu_framework::post::{
    goal_reward, goal_state, goal_state7, motor_command, primitive_command, step_reward,
    LearningSchedule, QLearner, STATE_STALLED,
};
use fmu_framework::Postprocessing4;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// The paper's table, checked at and around every border. `fwd`/`bwd` = direction sums.
#[test]
fn state_function_reproduces_the_six_state_table() {
    let e = 1e-9;
    let (f, b) = (1.0, -1.0);
    let cases: &[(f64, f64, usize)] = &[
        (0.0, f, 1),
        (0.0, b, 2),
        (4.9, f, 1),
        (5.0 - e, f, 1),
        (5.0 - e, b, 2),
        (5.0, f, 3), // +5 belongs to "right"
        (5.0, b, 3),
        (5.0 + e, b, 3),
        (-5.0 + e, f, 1),
        (-5.0 + e, b, 2),
        (-5.0, f, 0), // −5 belongs to "left"
        (-5.0, b, 0),
        (-5.0 - e, f, 0),
        (90.0, b, 3),
        (-90.0, f, 0),
        (175.0 - e, f, 3),
        (175.0 - e, b, 3),
        (175.0, f, 4), // ±175 belong to "behind"
        (175.0, b, 5),
        (175.0 + e, f, 4),
        (180.0, f, 4),
        (180.0, b, 5),
        (-175.0 + e, f, 0),
        (-175.0 + e, b, 0),
        (-175.0, f, 4),
        (-175.0, b, 5),
        (-175.0 - e, b, 5),
        (-180.0, f, 4),
        (185.0, b, 5),  // wraps to −175
        (365.0, f, 3),  // wraps to 5
        (-365.0, f, 0), // wraps to −5
    ];
    for &(a, d, s) in cases {
        assert_eq!(goal_state(a, d), s, "alpha {a}, direction {d}");
    }
    // Direction: the sign of the sum of the wheel velocities; a sum of exactly 0 is forward.
    assert_eq!(goal_state(0.0, 0.0), 1);
    assert_eq!(goal_state(0.0, -1e-12), 2);
    assert_eq!(goal_state(180.0, 0.0), 4);
    assert_eq!(goal_state(180.0, -1e-12), 5);

    // Through the FMU: state from goal_angle and the sum of xR[i].
    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "qlearning");
    post.init().unwrap();
    for &(a, d, s) in cases {
        post.set("goal_angle", a)
            .set_rs("xR", &[d, 0.3 * d, -0.1 * d, 0.2 * d]);
        post.step(0.1).unwrap();
        assert_eq!(post.i("state"), s as i32, "FMU: alpha {a}, direction {d}");
    }
}

#[test]
fn seven_state_function_adds_stalled_with_precedence() {
    assert_eq!(
        goal_state7(0.0, &[0.05, -0.05, 0.05, 0.0], 0.1),
        STATE_STALLED
    );
    assert_eq!(goal_state7(90.0, &[0.0; 4], 0.1), STATE_STALLED);
    // Mean |x| exactly at the threshold is not stalled (strictly below is).
    assert_eq!(goal_state7(90.0, &[0.1, -0.1, 0.1, -0.1], 0.1), 3);
    assert_eq!(goal_state7(0.0, &[-0.5, -0.5, -0.5, -0.5], 0.1), 2);
}

#[test]
fn reward_reproduces_the_papers_rule() {
    // Goal left (α < −6°) moving further left: −1; coming back: 0.
    assert_eq!(goal_reward(-10.0, -8.0, false), -1.0);
    assert_eq!(goal_reward(-10.0, -12.0, false), 0.0);
    // Goal right (α > 6°) moving further right: −1; coming back: 0.
    assert_eq!(goal_reward(10.0, 8.0, false), -1.0);
    assert_eq!(goal_reward(10.0, 12.0, false), 0.0);
    // Inside ±6° (borders included): never penalized.
    assert_eq!(goal_reward(5.0, 3.0, false), 0.0);
    assert_eq!(goal_reward(-5.0, -3.0, false), 0.0);
    assert_eq!(goal_reward(6.0, 0.0, false), 0.0);
    assert_eq!(goal_reward(-6.0, 0.0, false), 0.0);
    assert_eq!(goal_reward(6.001, 6.0, false), -1.0);
    assert_eq!(goal_reward(-6.001, -6.0, false), -1.0);
    // Not moving: 0.
    assert_eq!(goal_reward(50.0, 50.0, false), 0.0);
    // A goal switch is ignored.
    assert_eq!(goal_reward(120.0, -3.0, true), 0.0);
    assert_eq!(goal_reward(120.0, -3.0, false), -1.0);
    // Brake penalty: −0.3 more in a step with a brake.
    assert!((step_reward(-10.0, -8.0, false, true, 0.3) + 1.3).abs() < 1e-15);
    assert!((step_reward(10.0, 12.0, false, true, 0.3) + 0.3).abs() < 1e-15);
    assert_eq!(step_reward(10.0, 12.0, false, false, 0.3), 0.0);
}

/// The FMU sums the step rewards since its last decision; checked against an independent
/// evaluation of the paper's literal rule on a scripted goal-angle trace.
#[test]
fn fmu_reward_is_the_sum_over_the_decisions_control_steps() {
    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "qlearning").set("t_passive_end", 1.0);
    post.set_int("seed", 3);
    post.set("goal_angle", 20.0).set_rs("xR", &[0.5; 4]);
    post.init().unwrap();
    let mut rng = Pcg64::seed_from_u64(1);
    let mut alpha: f64 = 20.0;
    let mut goal = 0;
    let mut prev_alpha = alpha;
    let mut prev_goal = goal;
    let mut prev_action = -1;
    let mut acc = 0.0;
    let mut checked = 0;
    let mut brake_seen = 0;
    for n in 0..400 {
        if n > 0 {
            alpha = (alpha + rng.random_range(-4.0f64..4.0)).clamp(-170.0, 170.0);
            if n % 53 == 0 {
                goal += 1;
                alpha = -alpha * 0.5 - 30.0;
            }
        }
        post.set("goal_angle", alpha).set_int("goal_index", goal);
        let decisions_before = post.i("decisions");
        post.step(0.1).unwrap();
        // The paper's rule for the control step that just ended (only once a decision is in force).
        if prev_action >= 0 {
            let moved = (alpha < -6.0 && alpha < prev_alpha) || (alpha > 6.0 && alpha > prev_alpha);
            let mut r = if moved && goal == prev_goal {
                -1.0
            } else {
                0.0
            };
            if prev_action != 0 {
                r -= 0.3;
                brake_seen += 1;
            }
            acc += r;
        }
        if post.i("decisions") > decisions_before {
            if prev_action >= 0 {
                assert!(
                    (post.r("reward") - acc).abs() < 1e-12,
                    "step {n}: {} vs {acc}",
                    post.r("reward")
                );
                checked += 1;
            }
            acc = 0.0;
        }
        prev_action = post.i("action");
        prev_alpha = alpha;
        prev_goal = goal;
    }
    assert!(checked > 150, "{checked}");
    assert!(brake_seen > 50, "{brake_seen}");
}

/// A deterministic chain: states 0..5, action 1 moves right, every other action moves left
/// (or stays at 0); leaving state 4 to the right pays +1 and restarts at 0. Optimal: action 1.
#[test]
fn learner_converges_to_the_optimal_policy_of_a_deterministic_task() {
    let (ns, na, gamma) = (5, 4, 0.9);
    let next = |s: usize, a: usize| -> (usize, f64) {
        if a == 1 {
            if s == ns - 1 {
                (0, 1.0)
            } else {
                (s + 1, 0.0)
            }
        } else {
            (s.saturating_sub(1), 0.0)
        }
    };
    // Q* by value iteration.
    let mut qs = vec![0.0f64; ns * na];
    for _ in 0..2000 {
        let old = qs.clone();
        for s in 0..ns {
            for a in 0..na {
                let (s2, r) = next(s, a);
                let m = (0..na).map(|b| old[s2 * na + b]).fold(f64::MIN, f64::max);
                qs[s * na + a] = r + gamma * m;
            }
        }
    }
    let mut l = QLearner::new(ns, na, 17);
    let mut s = 0;
    for _ in 0..200_000 {
        let a = l.select(s, 0.5);
        let (s2, r) = next(s, a);
        l.update(s, a, r, s2, 0.1, gamma);
        s = s2;
    }
    for s in 0..ns {
        for a in 0..na {
            assert!(
                (l.q(s, a) - qs[s * na + a]).abs() < 1e-6,
                "Q({s},{a}) {} vs {}",
                l.q(s, a),
                qs[s * na + a]
            );
        }
        // Greedy (exploration 0) picks the optimal action every time.
        for _ in 0..10 {
            assert_eq!(l.select(s, 0.0), 1);
        }
    }
    // decide() = update of the previous decision + selection; same result as the pieces.
    let mut a1 = QLearner::new(3, 2, 5);
    let mut a2 = a1.clone();
    let x = a1.decide(0, 0.0, 0.1, 0.9, 0.5, true);
    let y = a2.select(0, 0.5);
    assert_eq!(x, y);
    let x2 = a1.decide(2, -1.0, 0.1, 0.9, 0.5, true);
    a2.update(0, y, -1.0, 2, 0.1, 0.9);
    assert_eq!(x2, a2.select(2, 0.5));
    assert_eq!(a1.table(), a2.table());
}

#[test]
fn greedy_ties_are_broken_at_random_and_exploration_is_uniform() {
    let mut l = QLearner::new(1, 16, 8);
    let mut counts = [0usize; 16];
    for _ in 0..16_000 {
        counts[l.select(0, 0.0)] += 1;
    }
    // All-zero row: every action ~1000 times (binomial std ≈ 31).
    assert!(
        counts.iter().all(|&c| (800..1200).contains(&c)),
        "{counts:?}"
    );
    l.update(0, 5, 1.0, 0, 1.0, 0.0);
    assert!((0..100).all(|_| l.select(0, 0.0) == 5));
    let explored = (0..20_000).filter(|_| l.select(0, 0.5) != 5).count();
    // P(other) = 0.5 · 15/16 = 0.469 → 9375 ± 70.
    assert!((9000..9750).contains(&explored), "{explored}");
}

#[test]
fn beta_and_exploration_follow_the_schedule_exactly() {
    let sched = LearningSchedule {
        t_passive_end: 60.0,
        t_decay_start: 210.0,
        t_learn_end: 360.0,
        beta0: 0.1,
        exploration0: 0.5,
    };
    assert_eq!(sched.rates(59.0, 1e-7), (0.0, 0.0));
    assert_eq!(sched.rates(60.0, 1e-7), (0.1, 0.5));
    assert_eq!(sched.rates(210.0, 1e-7), (0.1, 0.5));
    let (b, e) = sched.rates(285.0, 1e-7);
    assert!((b - 0.05).abs() < 1e-15 && (e - 0.25).abs() < 1e-15);
    assert_eq!(sched.rates(360.0, 1e-7), (0.0, 0.0));
    // Linear in between, continuous at both ends.
    for tau in [210.001, 210.5, 250.0, 300.0, 359.9] {
        let (b, e) = sched.rates(tau, 1e-7);
        let f = (360.0 - tau) / 150.0;
        assert!(
            (b - 0.1 * f).abs() < 1e-12 && (e - 0.5 * f).abs() < 1e-12,
            "{tau}: {b} {e}"
        );
    }
    assert_eq!(sched.rates(360.0 - 1e-9, 1e-7), (0.0, 0.0));

    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "qlearning");
    post.set("goal_angle", 30.0)
        .set_rs("xR", &[0.5; 4])
        .set_rs("yC", &[0.8; 4]);
    post.init().unwrap();
    let mut rng = Pcg64::seed_from_u64(4);
    let mut seen = Vec::new();
    let mut q_at_learn_end = None;
    let mut q_at_decay = None;
    for n in 0..4000u64 {
        // Exactly 0.1 s steps from 0: communication point n · 0.1 (as the harness computes).
        post.set("goal_angle", rng.random_range(-180.0..180.0));
        post.step(0.1).unwrap();
        let t_step = (n as f64) * 0.1; // the communication point of the step just done
        let (beta, expl) = (post.r("beta"), post.r("exploration"));
        if n < 600 {
            assert_eq!((beta, expl), (0.0, 0.0), "passive at {t_step}");
            assert_eq!(post.i("decisions"), 0);
            assert_eq!(post.rs("p", 4), vec![1.0; 4]);
            assert_eq!(post.rs("yR", 4), vec![0.8; 4]);
        }
        for (t, b, e) in [
            (60.0, 0.1, 0.5),
            (210.0, 0.1, 0.5),
            (285.0, 0.05, 0.25),
            (360.0, 0.0, 0.0),
        ] {
            if n == (t * 10.0) as u64 {
                assert!(
                    (beta - b).abs() < 1e-12 && (expl - e).abs() < 1e-12,
                    "at {t}: {beta}/{expl}"
                );
                seen.push(t);
            }
        }
        if n == 2100 {
            q_at_decay = Some(post.rs_q());
        }
        if n == 3600 {
            q_at_learn_end = Some(post.rs_q());
        }
        if n > 3600 {
            assert_eq!((beta, expl), (0.0, 0.0));
        }
    }
    assert_eq!(seen, vec![60.0, 210.0, 285.0, 360.0]);
    // Learning changed the table between 210 and 360 s; after 360 s nothing changes.
    assert_ne!(q_at_decay.unwrap(), q_at_learn_end.clone().unwrap());
    assert_eq!(post.rs_q(), q_at_learn_end.unwrap());
    assert_eq!(post.i("decisions"), (4000 - 600) / 2);
}

trait QRead {
    fn rs_q(&self) -> Vec<f64>;
}
impl QRead for Sim<Postprocessing4> {
    fn rs_q(&self) -> Vec<f64> {
        let mut v = Vec::new();
        for s in 1..=6 {
            for a in 1..=16 {
                v.push(self.r(&format!("Q[{s},{a}]")));
            }
        }
        v
    }
}

#[test]
fn decisions_happen_every_0_2_s() {
    for (h, steps) in [(0.1, 100), (0.05, 200), (0.2, 50)] {
        let mut post = Sim::<Postprocessing4>::new();
        post.set_str("mode", "qlearning").set("t_passive_end", 0.0);
        post.init().unwrap();
        let mut decided_at = Vec::new();
        for n in 0..steps {
            let before = post.i("decisions");
            // Accumulated communication points (0.1 + 0.1 + ... drifts in the last bits).
            post.step_accumulating(h).unwrap();
            if post.i("decisions") > before {
                decided_at.push(n);
            }
        }
        assert_eq!(decided_at.len(), 50, "h = {h}");
        let every = (0.2 / h).round() as usize;
        assert!(
            decided_at.iter().enumerate().all(|(i, &n)| n == i * every),
            "h = {h}: {decided_at:?}"
        );
    }
}

#[test]
fn learning_enabled_freezes_the_table() {
    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "qlearning").set("t_passive_end", 0.0);
    post.set("goal_angle", 30.0).set_rs("xR", &[0.5; 4]);
    post.init().unwrap();
    let mut rng = Pcg64::seed_from_u64(4);
    let mut drive = |post: &mut Sim<Postprocessing4>, n: usize| {
        for _ in 0..n {
            post.set("goal_angle", rng.random_range(-180.0..180.0));
            post.step(0.1).unwrap();
        }
    };
    drive(&mut post, 300);
    let q1 = post.rs_q();
    assert!(q1.iter().any(|&x| x != 0.0));
    post.set_bool("learning_enabled", false);
    drive(&mut post, 300);
    assert_eq!(post.rs_q(), q1);
    assert_eq!((post.r("beta"), post.r("exploration")), (0.0, 0.0));
    post.set_bool("learning_enabled", true);
    drive(&mut post, 300);
    assert_ne!(post.rs_q(), q1);
}

#[test]
fn brake_actions_scale_p_per_wheel() {
    let mut post = Sim::<Postprocessing4>::new();
    post.set_str("mode", "qlearning")
        .set("t_passive_end", 0.0)
        .set("p_brake", 0.5);
    post.set_rs("yC", &[0.6, -0.4, 0.2, 1.0])
        .set("goal_angle", 40.0)
        .set_rs("xR", &[0.3; 4]);
    post.init().unwrap();
    let mut seen = [false; 16];
    for _ in 0..2000 {
        post.step(0.1).unwrap();
        let a = post.i("action");
        assert!((0..16).contains(&a));
        seen[a as usize] = true;
        let (p, q, y) = (post.rs("p", 4), post.rs("q", 4), post.rs("yR", 4));
        for i in 0..4 {
            let braked = a >> i & 1 == 1;
            assert_eq!(p[i], if braked { 0.5 } else { 1.0 });
            assert_eq!(q[i], 0.0);
            assert_eq!(y[i], p[i] * [0.6, -0.4, 0.2, 1.0][i]);
        }
    }
    assert!(seen.iter().all(|&s| s), "every action explored");
}

#[test]
fn thought_experiment_modes_replace_the_command() {
    // Primitive and motor tables.
    assert_eq!(primitive_command(0, 0.2), [1.0; 4]);
    assert_eq!(primitive_command(1, 0.2), [-1.0; 4]);
    assert_eq!(primitive_command(2, 0.2), [0.2, 1.0, 0.2, 1.0]);
    assert_eq!(primitive_command(3, 0.2), [1.0, 0.2, 1.0, 0.2]);
    assert_eq!(primitive_command(4, 0.2), [-1.0, -0.2, -1.0, -0.2]);
    assert_eq!(primitive_command(5, 0.2), [-0.2, -1.0, -0.2, -1.0]);
    assert_eq!(motor_command(0), [-1.0; 4]);
    assert_eq!(motor_command(255), [1.0; 4]);
    assert_eq!(motor_command(0b11_10_01_00), [-1.0, -0.5, 0.5, 1.0]);
    let mut all: Vec<[u64; 4]> = (0..256)
        .map(|a| motor_command(a).map(f64::to_bits))
        .collect();
    all.sort();
    all.dedup();
    assert_eq!(all.len(), 256);

    for (mode, na) in [("qlearning_primitives", 6), ("qlearning_motor", 256)] {
        let mut post = Sim::<Postprocessing4>::new();
        post.set_str("mode", mode)
            .set("t_passive_end", 1.0)
            .set("turn_ratio", 0.2);
        post.set_rs("yC", &[0.3; 4])
            .set("goal_angle", 40.0)
            .set_rs("xR", &[0.0; 4]);
        post.init().unwrap();
        for n in 0..500 {
            post.set_rs("xR", &if n % 7 == 0 { [0.0; 4] } else { [0.6; 4] });
            post.step(0.1).unwrap();
            let a = post.i("action");
            let y = post.rs("yR", 4);
            if n < 10 {
                // Passive phase: the controller's command passes through.
                assert_eq!(a, -1);
                assert_eq!(y, vec![0.3; 4]);
            } else {
                assert!((0..na).contains(&a), "{mode}: {a}");
                let cmd = if na == 6 {
                    primitive_command(a as usize, 0.2)
                } else {
                    motor_command(a as usize)
                };
                assert_eq!(y, cmd.to_vec(), "{mode}");
                assert_eq!(post.rs("p", 4), vec![1.0; 4]);
                assert_eq!(post.rs("q", 4), vec![0.0; 4]);
            }
            let stalled = n % 7 == 0;
            assert_eq!(
                post.i("state") == STATE_STALLED as i32,
                stalled,
                "{mode} step {n}"
            );
        }
    }
}
