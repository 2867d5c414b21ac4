//! The framework is transparent in `identity` mode: Pre → Homeokinesis1 ×4 → Post → plant gives
//! the controllers exactly the inputs of the direct wiring (controllers → plant), step for step,
//! so the whole run is the same. This is what makes the comparison of the two setups fair.

mod common;

use master::{ssp, RecordSelection, Value};

fn builder(name: &str) -> master::SystemBuilder {
    ssp::load(&common::ssp_path(name)).unwrap().builder
}

#[test]
fn identity_framework_gives_the_controllers_the_direct_wirings_inputs() {
    let names: Vec<String> = (1..=4)
        .flat_map(|i| [format!("ctrl{i}.x[1]"), format!("ctrl{i}.y[1]")])
        .chain(["plant.x".to_string(), "plant.y".to_string()])
        .collect();
    let mut runs = Vec::new();
    for (system, framework) in [("wheeled_framework", true), ("wheeled_direct", false)] {
        let mut b = builder(system);
        b.set("plant", "seed", Value::Integer(7));
        if framework {
            b.set("post", "mode", Value::String("identity".into()));
        }
        b.record(RecordSelection::Names(names.clone()));
        let mut sys = b.build().unwrap();
        let refs: Vec<_> = names.iter().map(|n| sys.var(n).unwrap()).collect();
        let mut rows = Vec::new();
        for _ in 0..3000 {
            sys.step().unwrap();
            rows.push(
                refs.iter()
                    .map(|&r| sys.buffered(r).unwrap().to_bits())
                    .collect::<Vec<u64>>(),
            );
        }
        runs.push(rows);
    }
    for (k, (a, b)) in runs[0].iter().zip(&runs[1]).enumerate() {
        assert_eq!(
            a, b,
            "step {k}: the controllers' signals differ ({names:?})"
        );
    }
    // Not a trivial run: the robot moved.
    let last = &runs[0][2999];
    let (x, y) = (f64::from_bits(last[8]), f64::from_bits(last[9]));
    assert!(x.hypot(y) > 1.0, "the robot did not move: ({x}, {y})");

    // And with the framework guiding (fixed brakes on the left pair), the inputs do differ.
    let mut b = builder("wheeled_framework");
    b.set("plant", "seed", Value::Integer(7));
    b.set("post", "mode", Value::String("fixed".into()));
    b.set("post", "p0", Value::Real(0.5));
    b.record(RecordSelection::Names(names.clone()));
    let mut sys = b.build().unwrap();
    let r = sys.var("plant.x").unwrap();
    let mut differs = false;
    for direct in &runs[1] {
        sys.step().unwrap();
        differs |= sys.buffered(r).unwrap().to_bits() != direct[8];
    }
    assert!(differs, "a fixed p = 0.5 changed nothing");
}
