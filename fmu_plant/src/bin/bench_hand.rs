//! Benchmark of the hand plant: 10 simulated minutes (h = 0.1 s) with a moving motor pattern
//! and drops on from t = 0, through the plain simulation (no FMI layer). Prints µs per physics
//! step and simulated / wall time. Run with `cargo run --release -p fmu_plant --bin bench_hand`;
//! an optional argument sets the simulated seconds.

use fmu_plant::hand::{HandParams, HandSim, N_JOINTS};
use std::time::Instant;

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().expect("seconds"))
        .unwrap_or(600.0);
    let params = HandParams {
        drop_start: 0.0,
        objects_per_trial: 1000,
        ..HandParams::default()
    };
    let dt = params.physics_step;
    let mut sim = HandSim::new(params, 0.0).expect("parameters");
    let h = 0.1;
    let n = (seconds / h).round() as usize;
    let mut checksum = 0.0;
    let start = Instant::now();
    for k in 0..n {
        let t = k as f64 * h;
        // Each joint swings with its own period (4–13 s), so balls meet open and curled fingers.
        let m: [f64; N_JOINTS] =
            std::array::from_fn(|i| (t * (0.5 + 0.1 * i as f64) + i as f64).sin());
        sim.set_motors(&m);
        sim.advance(h).expect("step");
        checksum += sim.sense().iter().sum::<f64>();
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = sim.steps();
    println!(
        "simulated {seconds} s in {wall:.3} s wall: {:.1}x real time",
        seconds / wall
    );
    println!(
        "{:.1} µs per physics step (dt {dt} s, {steps} steps)",
        wall * 1e6 / steps as f64
    );
    println!(
        "balls dropped {}, placed {} (checksum {checksum:.6})",
        sim.objects_dropped(),
        sim.objects_placed()
    );
    // FMU state snapshot cost (the experiment branches from saved states).
    let t0 = Instant::now();
    let copies: Vec<HandSim> = (0..100).map(|_| sim.clone()).collect();
    println!(
        "clone of the state: {:.1} µs",
        t0.elapsed().as_secs_f64() * 1e6 / copies.len() as f64
    );
}
