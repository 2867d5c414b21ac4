//! The system's initialization: connected inputs equal their sources from the start (SSP 1.0
//! section 5.3.5; FMI 2.0 section 4.4: inputs are set between fmi2EnterInitializationMode and
//! fmi2ExitInitializationMode), in both algorithms, on the paper's hand system.

mod common;
use common::*;
use master::{ssp, Algorithm, LogLevel, Value};

fn real(sys: &mut master::System, name: &str) -> f64 {
    match sys.value(name).unwrap() {
        Value::Real(x) => x,
        v => panic!("{name} is {v:?}"),
    }
}

/// In hand_framework, Pre's inputs at the exit are the Hand's initial angles (straight, -1,
/// plus the first noise sample) and Post's p = 1, q = 0, b = 1: its xC at the start time is
/// exactly the Hand's angle, and every connected input equals its source.
#[test]
fn hand_framework_pre_sees_the_hands_initial_angles() {
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let mut b = ssp::load(&ssp_path("hand_framework")).unwrap().builder;
        b.log_level(LogLevel::Quiet).algorithm(alg.clone());
        let mut sys = b.build().unwrap();
        for k in 1..=15 {
            let angle = real(&mut sys, &format!("plant.angle[{k}]"));
            assert!((angle + 1.0).abs() < 0.2, "{alg:?}: angle[{k}] = {angle}");
            assert_eq!(real(&mut sys, &format!("post.p[{k}]")), 1.0);
            assert_eq!(real(&mut sys, &format!("post.q[{k}]")), 0.0);
            let x_r = real(&mut sys, &format!("pre.xR[{k}]"));
            let x_c = real(&mut sys, &format!("pre.xC[{k}]"));
            assert_eq!(x_r.to_bits(), angle.to_bits(), "{alg:?}: pre.xR[{k}]");
            assert_eq!(x_c.to_bits(), angle.to_bits(), "{alg:?}: pre.xC[{k}]");
            let x = real(&mut sys, &format!("ctrl.x[{k}]"));
            assert_eq!(x.to_bits(), x_c.to_bits(), "{alg:?}: ctrl.x[{k}]");
        }
    }
}
