//! Benchmark and calibration of the wheeled plant.
//!
//! `bench_wheeled` — 10 simulated minutes with a moving motor pattern: µs per physics step and
//! simulated time / wall time.
//! `bench_wheeled calibrate` — the steady-state table of docs/design.md §5.6 (speed, yaw rate,
//! wheel sensors, loads) plus lateral creep and the wall push, to compare with ODE.

use std::time::Instant;

use fmu_plant::wheeled::{WheeledParams, WheeledSim};

fn pattern(t: f64) -> [f64; 4] {
    // Slowly varying, different per wheel, so the robot drives, turns and hits walls.
    [
        (0.31 * t).sin(),
        (0.23 * t + 1.0).sin(),
        (0.29 * t + 2.0).sin(),
        (0.37 * t + 0.5).cos(),
    ]
}

fn bench() {
    let mut sim = WheeledSim::new(WheeledParams::default()).unwrap();
    let h = 0.1;
    let steps = 6000;
    let start = Instant::now();
    for k in 0..steps {
        sim.set_motors(pattern(k as f64 * h)).unwrap();
        sim.step(h).unwrap();
    }
    let wall = start.elapsed().as_secs_f64();
    let n = sim.physics_steps();
    let o = sim.outputs();
    println!(
        "10 simulated minutes: {:.3} s wall, {:.1} us per physics step, {:.0}x real time \
         (final x {:.2} y {:.2}, goals {})",
        wall,
        wall * 1e6 / n as f64,
        600.0 / wall,
        o.x,
        o.y,
        o.goals_reached
    );
}

/// Steady state under commands (left pair, right pair): mean speed, yaw rate, sensors, loads.
fn steady(l: f64, r: f64) -> (f64, f64, [f64; 4], [f64; 4]) {
    let p = WheeledParams {
        noise: 0.0,
        ..Default::default()
    };
    let mut sim = WheeledSim::new(p).unwrap();
    sim.set_motors([l, r, l, r]).unwrap();
    for _ in 0..30 {
        sim.step(0.1).unwrap();
    }
    let (mut sp, mut yaw, mut sens, mut load) = (0.0, 0.0, [0.0; 4], [0.0; 4]);
    let n = 30;
    for _ in 0..n {
        sim.step(0.1).unwrap();
        let o = sim.outputs();
        sp += o.forward_speed / n as f64;
        yaw += o.yaw_rate / n as f64;
        for i in 0..4 {
            sens[i] += o.wheel_velocity_true[i] / n as f64;
            load[i] += o.wheel_load[i] / n as f64;
        }
    }
    (sp, yaw, sens, load)
}

fn calibrate() {
    println!("| L / R | speed | yaw (deg/s, + = left) | sensors FL FR RL RR | loads (N) |");
    for (l, r) in [
        (1.0, 1.0),
        (0.9, 1.0),
        (0.5, 1.0),
        (0.0, 1.0),
        (-0.1, 0.1),
        (-1.0, 1.0),
        (-0.5, 0.5),
        (1.0, 0.5),
    ] {
        let (sp, yaw, s, ld) = steady(l, r);
        println!(
            "| {l:+.1} / {r:+.1} | {sp:.2} | {yaw:.1} | {:.2} {:.2} {:.2} {:.2} | {:.1} {:.1} {:.1} {:.1} |",
            s[0], s[1], s[2], s[3], ld[0], ld[1], ld[2], ld[3]
        );
    }
    for push in [20.0, 100.0] {
        let p = WheeledParams {
            noise: 0.0,
            ..Default::default()
        };
        let mut sim = WheeledSim::new(p).unwrap();
        sim.set_motors([0.0; 4]).unwrap();
        sim.step(0.5).unwrap();
        sim.set_lateral_push(push);
        sim.step(1.0).unwrap();
        let (x0, y0) = (sim.outputs().x, sim.outputs().y);
        sim.step(2.0).unwrap();
        let (x1, y1) = (sim.outputs().x, sim.outputs().y);
        let v = ((x1 - x0).powi(2) + (y1 - y0).powi(2)).sqrt() / 2.0;
        println!("lateral creep at {push} N: {v:.3} m/s (ODE 20 N: 0.05, 100 N: 0.32)");
    }
    let p = WheeledParams {
        noise: 0.0,
        start_x: 13.0,
        ..Default::default()
    };
    let mut sim = WheeledSim::new(p).unwrap();
    sim.set_motors([1.0; 4]).unwrap();
    sim.step(5.0).unwrap();
    let mut s = [0.0; 4];
    let mut ld = [0.0; 4];
    for _ in 0..20 {
        sim.step(0.1).unwrap();
        for i in 0..4 {
            s[i] += sim.outputs().wheel_velocity_true[i] / 20.0;
            ld[i] += sim.outputs().wheel_load[i] / 20.0;
        }
    }
    let o = sim.outputs();
    println!(
        "wall push at +1: x {:.2}, sensors {:.2} {:.2} {:.2} {:.2}, loads {:.1} {:.1} {:.1} {:.1}, upright {:.3}, collision {} \
         (ODE: front 4.4 N sensor 1.0, rear 54 N sensor 0.07)",
        o.x, s[0], s[1], s[2], s[3], ld[0], ld[1], ld[2], ld[3], o.uprightness, o.collision
    );
}

fn main() {
    match std::env::args().nth(1).as_deref() {
        Some("calibrate") => calibrate(),
        _ => bench(),
    }
}
