//! Clone and bincode round trip of model + Values continue bit-identically (the FMU state).

mod common;
use common::{same_bits, Sim};
use fmi2::{Model, Values};
use fmu_framework::{Postprocessing4, Preprocessing4};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

fn drive_post(post: &mut Sim<Postprocessing4>, rng: &mut Pcg64, n: usize) {
    for _ in 0..n {
        let x: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let y: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        post.set_rs("xR", &x)
            .set_rs("yC", &y)
            .set("goal_angle", rng.random_range(-180.0..180.0));
        if rng.random_bool(0.02) {
            let g = post.i("goal_index");
            post.set_int("goal_index", g + 1);
        }
        post.step(0.1).unwrap();
    }
}

fn roundtrip<M: Model>(sim: &Sim<M>) -> Sim<M> {
    let bytes = bincode::serialize(&(&sim.m, &sim.v)).unwrap();
    let (m, v): (M, Values) = bincode::deserialize(&bytes).unwrap();
    Sim {
        m,
        v,
        t: sim.t,
        t0: sim.t0,
        steps: sim.steps,
    }
}

#[test]
fn qlearning_post_state_continues_bit_identically() {
    for mode in ["qlearning", "qlearning_primitives", "qlearning_motor"] {
        let mut a = Sim::<Postprocessing4>::new();
        a.set_str("mode", mode)
            .set("t_passive_end", 2.0)
            .set("t_decay_start", 40.0)
            .set("t_learn_end", 80.0);
        a.set_int("seed", 77);
        a.init().unwrap();
        let mut rng = Pcg64::seed_from_u64(1);
        drive_post(&mut a, &mut rng, 300);
        assert!(a.i("decisions") > 100);
        let mut b = a.clone();
        let mut c = roundtrip(&a);
        assert!(same_bits(&a.v, &c.v));
        // Each continues with its own copy of the same input stream.
        let (mut ra, mut rb, mut rc) = (rng.clone(), rng.clone(), rng.clone());
        let mut actions_differ_from_start = false;
        for _ in 0..600 {
            drive_post(&mut a, &mut ra, 1);
            drive_post(&mut b, &mut rb, 1);
            drive_post(&mut c, &mut rc, 1);
            assert!(same_bits(&a.v, &b.v), "{mode}: clone diverged at {}", a.t);
            assert!(
                same_bits(&a.v, &c.v),
                "{mode}: bincode copy diverged at {}",
                a.t
            );
            actions_differ_from_start |= a.i("action") != 0;
        }
        assert!(actions_differ_from_start);
        // A second instance with another seed takes other decisions (the RNG is in the state).
        let mut d = Sim::<Postprocessing4>::new();
        d.set_str("mode", mode)
            .set("t_passive_end", 2.0)
            .set("t_decay_start", 40.0)
            .set("t_learn_end", 80.0);
        d.set_int("seed", 78);
        d.init().unwrap();
        let mut rd = Pcg64::seed_from_u64(1);
        drive_post(&mut d, &mut rd, 900);
        assert!(!same_bits(&a.v, &d.v), "{mode}: seed has no effect");
    }
}

#[test]
fn pre_state_continues_bit_identically() {
    for general in [false, true] {
        let mut a = Sim::<Preprocessing4>::new();
        a.set_bool("general", general);
        a.init().unwrap();
        let mut rng = Pcg64::seed_from_u64(3);
        let drive = |s: &mut Sim<Preprocessing4>, rng: &mut Pcg64| {
            let x: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let y: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let p: [f64; 4] = std::array::from_fn(|_| rng.random_range(0.3..1.0));
            s.set_rs("xR", &x)
                .set_rs("yR", &y)
                .set_rs("p", &p)
                .set_rs("q", &[-0.2; 4]);
            s.step(0.1).unwrap();
        };
        for _ in 0..200 {
            drive(&mut a, &mut rng);
        }
        let mut b = a.clone();
        let mut c = roundtrip(&a);
        let (mut ra, mut rb, mut rc) = (rng.clone(), rng.clone(), rng.clone());
        for _ in 0..200 {
            drive(&mut a, &mut ra);
            drive(&mut b, &mut rb);
            drive(&mut c, &mut rc);
            assert!(same_bits(&a.v, &b.v) && same_bits(&a.v, &c.v));
        }
    }
}
