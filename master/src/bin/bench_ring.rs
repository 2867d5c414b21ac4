//! Benchmark: a ring of six Passthrough FMUs (p_i.y -> p_(i+1).u), stepped for many macro
//! steps without recording; prints microseconds per macro step for Jacobi and Gauss–Seidel.
//!
//! `bench_ring [PATH/Passthrough.fmu] [STEPS] [--isolate]` (default
//! `target/fmu-test/Passthrough.fmu`, 1 000 000 steps). With `--isolate`, the same runs follow
//! with every FMU isolated (`--isolate all`: six child processes of this program), and the
//! start-up cost per isolated instance (`GOS_FMI_ISOLATE_SPIN_US` sets the spin, as for
//! `master`). Build with `--release`.

use master::{
    Algorithm, Fmu, IsolateOptions, Isolation, LogLevel, RecordSelection, SystemBuilder, Value,
};
use std::path::PathBuf;
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The isolated instances' processes are this program.
    if let Some(code) = master::isolate::serve_if_child() {
        std::process::exit(code as i32);
    }
    let isolate = std::env::args().any(|a| a == "--isolate");
    let mut args = std::env::args().skip(1).filter(|a| a != "--isolate");
    let fmu_path = args.next().map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target/fmu-test/Passthrough.fmu")
    });
    let steps: u64 = args
        .next()
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(1_000_000);
    // As `master --isolate-spin-us`, for measuring the spin.
    let spin_us: Option<u64> = std::env::var("GOS_FMI_ISOLATE_SPIN_US")
        .ok()
        .map(|s| s.parse())
        .transpose()?;
    let fmu = Fmu::load(&fmu_path)?;
    let n = 6;
    let modes: &[bool] = if isolate { &[false, true] } else { &[false] };
    for (&iso, alg) in modes
        .iter()
        .flat_map(|m| [(m, Algorithm::Jacobi), (m, Algorithm::GaussSeidel)])
    {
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
        if iso {
            b.isolate(IsolateOptions {
                isolation: Isolation::All,
                spin: spin_us.map(std::time::Duration::from_micros),
                ..Default::default()
            });
        }
        let built = Instant::now();
        let mut sys = b.build()?;
        let build_ms = built.elapsed().as_secs_f64() * 1e3;
        sys.run_steps(steps / 10)?; // warm-up
        let t = Instant::now();
        sys.run_steps(steps)?;
        let dt = t.elapsed().as_secs_f64();
        let label = format!("{alg:?}{}", if iso { " isolated" } else { "" });
        println!(
            "{label:<13} ring of {n} Passthrough FMUs: {steps} macro steps in {dt:.3} s = {:.3} µs per macro step (p1.y = {}); built in {build_ms:.1} ms = {:.2} ms per instance",
            dt / steps as f64 * 1e6,
            sys.real("p1.y")?,
            build_ms / n as f64
        );
    }
    Ok(())
}
