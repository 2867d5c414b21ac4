//! The FMU models through the `fmi2::Model` hooks: variables, many steps, state, bad parameters.
#![allow(clippy::needless_range_loop)]

mod common;

use common::{ctx, Inst};
use fmi2::{Causality, Model, Values, VarType, Variability};
use fmu_controller::{Homeokinesis1, Homeokinesis15, Primitives4};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

#[test]
fn variables_follow_the_name_contract() {
    for (spec, n) in [
        (Homeokinesis1::spec(), 1usize),
        (Homeokinesis15::spec(), 15),
    ] {
        assert_eq!(
            spec.model_identifier,
            if n == 1 {
                "Homeokinesis1"
            } else {
                "Homeokinesis15"
            }
        );
        for i in 1..=n {
            let x = spec.by_name(&format!("x[{i}]")).unwrap();
            assert_eq!((x.causality, x.ty), (Causality::Input, VarType::Real));
            let y = spec.by_name(&format!("y[{i}]")).unwrap();
            assert_eq!((y.causality, y.ty), (Causality::Output, VarType::Real));
            assert_eq!(y.start, Some(fmi2::Value::Real(0.0)));
            assert!(spec.by_name(&format!("h[{i}]")).is_some());
            for j in 1..=n {
                assert_eq!(
                    spec.by_name(&format!("C[{i},{j}]")).unwrap().causality,
                    Causality::Local
                );
                assert_eq!(
                    spec.by_name(&format!("A[{i},{j}]")).unwrap().causality,
                    Causality::Local
                );
            }
        }
        assert!(spec.by_name(&format!("x[{}]", n + 1)).is_none());
        assert_eq!(spec.by_name("E").unwrap().causality, Causality::Local);
        for t in ["eps", "factor_a", "learning"] {
            assert_eq!(
                spec.by_name(t).unwrap().variability,
                Variability::Tunable,
                "{t}"
            );
        }
        for f in [
            "learn_bias",
            "s4avg",
            "s4delay",
            "warmup_steps",
            "c_init",
            "a_init",
            "update_clip",
            "ridge",
            "average_outputs",
        ] {
            let v = spec.by_name(f).unwrap();
            assert_eq!(
                (v.causality, v.variability),
                (Causality::Parameter, Variability::Fixed),
                "{f}"
            );
        }
        let d = spec.default_experiment;
        assert_eq!((d.start_time, d.stop_time, d.step_size), (0.0, 60.0, 0.1));
    }
    let p = Primitives4::spec();
    assert_eq!(p.model_identifier, "Primitives4");
    for i in 1..=4 {
        assert_eq!(
            p.by_name(&format!("x[{i}]")).unwrap().causality,
            Causality::Input
        );
        assert_eq!(
            p.by_name(&format!("y[{i}]")).unwrap().causality,
            Causality::Output
        );
    }
    assert_ne!(Homeokinesis1::spec().guid, Homeokinesis15::spec().guid);
}

/// A coupled 15-joint world: x_{t+1} = 0.8·y_t + 0.1·(neighbour average) + noise.
fn hand_world(x: &mut [f64], y: &[f64], rng: &mut Pcg64) {
    let n = y.len();
    for i in 0..n {
        let nb = 0.5 * (y[(i + 1) % n] + y[(i + n - 1) % n]);
        x[i] = 0.8 * y[i] + 0.1 * nb + rng.random_range(-0.1..0.1);
    }
}

fn run15(inst: &mut Inst<Homeokinesis15>, rng: &mut Pcg64, steps: usize) -> (f64, f64) {
    let v = Homeokinesis15::vars();
    let mut x = vec![0.0; 15];
    let mut y = vec![0.0; 15];
    let (mut sum_abs_y, mut max_e) = (0.0, 0.0f64);
    for k in 0..steps {
        for i in 0..15 {
            inst.values.set_real(v.inputs.x[i], x[i]);
        }
        inst.step(0.1);
        for i in 0..15 {
            y[i] = inst.values.real(v.outputs.y[i]);
            assert!(
                y[i].is_finite() && y[i].abs() <= 1.0,
                "step {k} y[{i}] = {}",
                y[i]
            );
        }
        let e = inst.values.real(v.locals.e);
        assert!(e.is_finite(), "step {k}: E {e}");
        max_e = max_e.max(e);
        if k >= steps - 500 {
            sum_abs_y += y.iter().map(|v| v.abs()).sum::<f64>() / 15.0;
        }
        hand_world(&mut x, &y, rng);
    }
    for r in v.locals.c.iter().chain(&v.locals.a).chain(&v.locals.h) {
        assert!(inst.values.real(*r).is_finite());
    }
    (sum_abs_y / 500.0, max_e)
}

#[test]
fn homeokinesis15_runs_with_finite_outputs() {
    let v = Homeokinesis15::vars();
    // The paper's hand setting (eps 0.01, s4avg 20), the literal output average, and a fast
    // learner that is pushed hard.
    let settings: [(f64, i32, bool); 3] = [(0.01, 20, false), (0.01, 20, true), (0.5, 1, false)];
    for (eps, s4avg, avg_out) in settings {
        let mut inst = Inst::<Homeokinesis15>::new(|vals| {
            vals.set_real(v.params.eps, eps);
            vals.set_int(v.params.s4avg, s4avg);
            vals.set_bool(v.params.average_outputs, avg_out);
        })
        .unwrap();
        let mut rng = Pcg64::seed_from_u64(5);
        let (mean_abs_y, max_e) = run15(&mut inst, &mut rng, 3000);
        eprintln!("eps {eps} s4avg {s4avg} average_outputs {avg_out}: mean|y| {mean_abs_y:.3} max E {max_e:.3e}");
        // Something was learned and the loop is not dead.
        let c11 = inst.values.real(v.locals.c[0]);
        assert!(c11 != 1.0, "C did not change");
        assert!(mean_abs_y > 0.01);
    }
}

#[test]
fn output_averaging_smooths_the_output() {
    // With average_outputs and s4avg = 4 the first outputs are the running mean of
    // tanh(c·x) with zeros before the start.
    let v = Homeokinesis1::vars();
    let mut inst = Inst::<Homeokinesis1>::new(|vals| {
        vals.set_int(v.params.s4avg, 4);
        vals.set_bool(v.params.average_outputs, true);
        vals.set_bool(v.params.learning, false);
    })
    .unwrap();
    let xs = [0.5, -0.2, 0.9, 0.1, 0.3];
    let raw: Vec<f64> = xs.iter().map(|x: &f64| x.tanh()).collect();
    for (k, &x) in xs.iter().enumerate() {
        inst.values.set_real(v.inputs.x[0], x);
        inst.step(0.1);
        let lo = k.saturating_sub(3);
        let want = raw[lo..=k].iter().sum::<f64>() / 4.0;
        assert!(
            (inst.values.real(v.outputs.y[0]) - want).abs() < 1e-15,
            "k {k}"
        );
    }
    // Input averaging (default): y = tanh(mean of the last 4 inputs).
    let mut inst = Inst::<Homeokinesis1>::new(|vals| {
        vals.set_int(v.params.s4avg, 4);
        vals.set_bool(v.params.learning, false);
    })
    .unwrap();
    for (k, &x) in xs.iter().enumerate() {
        inst.values.set_real(v.inputs.x[0], x);
        inst.step(0.1);
        let lo = k.saturating_sub(3);
        let want = (xs[lo..=k].iter().sum::<f64>() / 4.0).tanh();
        assert!(
            (inst.values.real(v.outputs.y[0]) - want).abs() < 1e-15,
            "k {k}"
        );
    }
}

#[test]
fn step_size_does_not_matter() {
    let v = Homeokinesis1::vars();
    let mut a = Inst::<Homeokinesis1>::new(|_| {}).unwrap();
    let mut b = Inst::<Homeokinesis1>::new(|_| {}).unwrap();
    for k in 0..50 {
        let x = (k as f64 * 0.3).sin() * 0.5;
        a.values.set_real(v.inputs.x[0], x);
        b.values.set_real(v.inputs.x[0], x);
        a.step(0.1);
        b.step(0.37);
    }
    assert_eq!(a.values, b.values);
}

#[test]
fn tunable_parameters_take_effect_between_steps() {
    let v = Homeokinesis1::vars();
    let mut inst = Inst::<Homeokinesis1>::new(|_| {}).unwrap();
    let mut rng = Pcg64::seed_from_u64(1);
    for _ in 0..30 {
        inst.values
            .set_real(v.inputs.x[0], rng.random_range(-0.5..0.5));
        inst.step(0.1);
    }
    inst.values.set_bool(v.params.learning, false);
    let c = inst.values.real(v.locals.c[0]);
    let a = inst.values.real(v.locals.a[0]);
    for _ in 0..30 {
        inst.values
            .set_real(v.inputs.x[0], rng.random_range(-0.5..0.5));
        inst.step(0.1);
    }
    assert_eq!(
        (
            inst.values.real(v.locals.c[0]),
            inst.values.real(v.locals.a[0])
        ),
        (c, a)
    );
    // eps = 0 freezes C and h but A still learns with factor_a·eps = 0 too; factor_a alone
    // cannot move A without eps.
    inst.values.set_bool(v.params.learning, true);
    inst.values.set_real(v.params.eps, 0.0);
    for _ in 0..10 {
        inst.values
            .set_real(v.inputs.x[0], rng.random_range(-0.5..0.5));
        inst.step(0.1);
    }
    assert_eq!(inst.values.real(v.locals.c[0]), c);
    inst.values.set_real(v.params.eps, 0.1);
    inst.values.set_real(v.inputs.x[0], 0.3);
    inst.step(0.1);
    assert_ne!(inst.values.real(v.locals.c[0]), c);
    // A negative eps between steps is an error, not silent unlearning.
    inst.values.set_real(v.params.eps, -0.1);
    let err = inst
        .model
        .do_step(inst.t, 0.1, &mut inst.values, &ctx())
        .unwrap_err();
    assert!(err.message.contains("eps"), "{}", err.message);
}

fn continue_identically<M: Model>(mut inst: Inst<M>, mut drive: impl FnMut(&mut Inst<M>, usize)) {
    for k in 0..100 {
        drive(&mut inst, k);
    }
    let mut clone = inst.clone();
    let bytes = bincode::serialize(&(&inst.model, &inst.values)).unwrap();
    let (model, values): (M, Values) = bincode::deserialize(&bytes).unwrap();
    let mut restored = Inst {
        model,
        values,
        t: inst.t,
    };
    for k in 100..400 {
        drive(&mut inst, k);
        drive(&mut clone, k);
        drive(&mut restored, k);
        assert_eq!(inst.values, clone.values, "clone diverged at {k}");
        assert_eq!(
            inst.values, restored.values,
            "bincode round trip diverged at {k}"
        );
    }
    let bits = |v: &Values| v.reals.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&inst.values), bits(&restored.values));
}

#[test]
fn state_clone_and_serialization_continue_bit_identically() {
    // Homeokinesis15 with input averaging and a delay: the ring buffers are part of the state.
    let v15 = Homeokinesis15::vars();
    let inst = Inst::<Homeokinesis15>::new(|vals| {
        vals.set_int(v15.params.s4avg, 7);
        vals.set_int(v15.params.s4delay, 3);
    })
    .unwrap();
    continue_identically(inst, |inst, k| {
        for i in 0..15 {
            let x = ((k * 15 + i) as f64 * 0.731).sin() * 0.6
                + 0.5 * inst.values.real(v15.outputs.y[i]);
            inst.values.set_real(v15.inputs.x[i], x);
        }
        inst.step(0.1);
    });
    let v1 = Homeokinesis1::vars();
    let inst =
        Inst::<Homeokinesis1>::new(|vals| vals.set_bool(v1.params.average_outputs, true)).unwrap();
    continue_identically(inst, |inst, k| {
        let x = 0.8 * inst.values.real(v1.outputs.y[0]) + ((k as f64) * 1.37).sin() * 0.1;
        inst.values.set_real(v1.inputs.x[0], x);
        inst.step(0.1);
    });
    let vp = Primitives4::vars();
    let inst = Inst::<Primitives4>::new(|_| {}).unwrap();
    continue_identically(inst, |inst, k| {
        // Drives freely, hits a wall every 60 steps.
        let y = inst.values.real(vp.outputs.y[0]);
        let wall = k % 60 > 40;
        for i in 0..4 {
            let x = if wall && i >= 2 { 0.07 * y } else { y };
            inst.values.set_real(vp.inputs.x[i], x);
        }
        inst.step(0.1);
    });
}

#[test]
fn bad_parameters_are_rejected_at_initialize() {
    let v = Homeokinesis1::vars();
    type Setter = Box<dyn Fn(&mut Values)>;
    let cases: Vec<(&str, Setter)> = vec![
        ("eps", Box::new(|x| x.set_real(v.params.eps, -0.01))),
        (
            "factor_a",
            Box::new(|x| x.set_real(v.params.factor_a, -1.0)),
        ),
        ("s4avg", Box::new(|x| x.set_int(v.params.s4avg, 0))),
        ("s4avg", Box::new(|x| x.set_int(v.params.s4avg, 1_000_000))),
        ("s4delay", Box::new(|x| x.set_int(v.params.s4delay, 0))),
        ("s4delay", Box::new(|x| x.set_int(v.params.s4delay, -3))),
        (
            "warmup_steps",
            Box::new(|x| x.set_int(v.params.warmup_steps, -1)),
        ),
        ("ridge", Box::new(|x| x.set_real(v.params.ridge, 0.0))),
        ("ridge", Box::new(|x| x.set_real(v.params.ridge, -1e-6))),
        (
            "update_clip",
            Box::new(|x| x.set_real(v.params.update_clip, 0.0)),
        ),
        (
            "c_init",
            Box::new(|x| x.set_real(v.params.c_init, f64::NAN)),
        ),
        (
            "a_init",
            Box::new(|x| x.set_real(v.params.a_init, f64::INFINITY)),
        ),
    ];
    for (name, set) in &cases {
        let err = Inst::<Homeokinesis1>::new(|x| set(x))
            .err()
            .unwrap_or_else(|| panic!("{name} accepted"));
        assert!(
            err.message.contains(name),
            "message for {name}: {}",
            err.message
        );
    }
    let v15 = Homeokinesis15::vars();
    let err = Inst::<Homeokinesis15>::new(|x| x.set_int(v15.params.s4avg, 0))
        .err()
        .expect("s4avg 0 accepted");
    assert!(err.message.contains("s4avg"), "{}", err.message);
    let err = Inst::<Homeokinesis15>::new(|x| x.set_real(v15.params.ridge, 0.0))
        .err()
        .expect("ridge 0 accepted");
    assert!(err.message.contains("ridge"), "{}", err.message);
    // Good but unusual values are accepted.
    assert!(Inst::<Homeokinesis1>::new(|x| {
        x.set_real(v.params.eps, 0.0);
        x.set_int(v.params.warmup_steps, 0);
        x.set_int(v.params.s4delay, 5);
        x.set_real(v.params.a_init, 0.0);
    })
    .is_ok());

    let p = Primitives4::vars();
    let cases: Vec<(&str, Setter)> = vec![
        ("speed", Box::new(|x| x.set_real(p.params.speed, -0.5))),
        ("speed", Box::new(|x| x.set_real(p.params.speed, 1.5))),
        (
            "stall_threshold",
            Box::new(|x| x.set_real(p.params.stall_threshold, 2.0)),
        ),
        (
            "stall_time",
            Box::new(|x| x.set_real(p.params.stall_time, -1.0)),
        ),
        (
            "reverse_hold",
            Box::new(|x| x.set_real(p.params.reverse_hold, f64::NAN)),
        ),
    ];
    for (name, set) in &cases {
        let err = Inst::<Primitives4>::new(|x| set(x))
            .err()
            .unwrap_or_else(|| panic!("{name} accepted"));
        assert!(
            err.message.contains(name),
            "message for {name}: {}",
            err.message
        );
    }
}
