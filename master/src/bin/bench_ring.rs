//! Benchmark: a ring of six Passthrough FMUs (p_i.y -> p_(i+1).u), stepped for many macro
//! steps without recording; prints microseconds per macro step for Jacobi and Gauss–Seidel.
//!
//! `bench_ring [PATH/Passthrough.fmu] [STEPS]` (default `target/fmu-test/Passthrough.fmu`,
//! 1 000 000 steps). Build with `--release`.

use master::{Algorithm, Fmu, LogLevel, RecordSelection, SystemBuilder, Value};
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let fmu_path = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu-test/Passthrough.fmu")
    });
    let steps: u64 = args
        .next()
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    let fmu = Fmu::load(&fmu_path)?;
    let n = 6;
    for alg in [Algorithm::Jacobi, Algorithm::GaussSeidel] {
        let mut b = SystemBuilder::new();
        for i in 1..=n {
            b.component(&format!("p{i}"), fmu.clone());
        }
        for i in 1..=n {
            let next = i % n + 1;
            b.connect(&format!("p{i}"), "y", &format!("p{next}"), "u");
        }
        // Gain 0.5 keeps values bounded; offset feeds the ring.
        for i in 1..=n {
            b.set(&format!("p{i}"), "gain", Value::Real(0.5));
        }
        b.set("p1", "offset", Value::Real(1.0))
            .algorithm(alg.clone())
            .step_size(1e-3)
            .record(RecordSelection::None)
            .log_level(LogLevel::Normal);
        let mut sys = b.build()?;
        sys.run_steps(steps / 10)?; // warm-up
        let t = Instant::now();
        sys.run_steps(steps)?;
        let dt = t.elapsed().as_secs_f64();
        println!(
            "{:<13} ring of {n} Passthrough FMUs: {steps} macro steps in {dt:.3} s = {:.3} µs per macro step (p1.y = {})",
            format!("{alg:?}"),
            dt / steps as f64 * 1e6,
            sys.real("p1.y")?
        );
    }
    Ok(())
}
