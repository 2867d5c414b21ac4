//! Flat memory over a long run: 10 simulated minutes (6,000 steps of 0.1 s) of
//! target/ssp/wheeled_framework.ssp through the master library. RSS after 6,000 steps must be
//! within a small margin of RSS after 1,000 steps; the peak RSS is printed.

use std::path::{Path, PathBuf};

fn status_kb(key: &str) -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines()
        .find(|l| l.starts_with(key))
        .and_then(|l| l.split_whitespace().nth(1)?.parse().ok())
        .unwrap()
}

fn ssp() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let p = std::env::var_os("GOS_SSP_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/ssp"))
        .join("wheeled_framework.ssp");
    assert!(
        p.is_file(),
        "{} missing: run `cargo xtask fmus`",
        p.display()
    );
    p
}

#[test]
fn ten_simulated_minutes_of_the_wheeled_framework_have_flat_memory() {
    let loaded = master::ssp::load(&ssp()).unwrap();
    let mut sys = loaded.builder.build().unwrap();
    let t = std::time::Instant::now();
    let mut rss = Vec::new();
    for k in 1..=6000 {
        sys.step().unwrap();
        if k % 1000 == 0 {
            rss.push(status_kb("VmRSS:"));
        }
    }
    let peak = status_kb("VmHWM:");
    eprintln!(
        "wheeled_framework: 6000 steps to t = {:.1} s in {:.1} s wall; RSS (kB) every 1000 steps {rss:?}; peak RSS {peak} kB",
        sys.time(),
        t.elapsed().as_secs_f64()
    );
    assert!((sys.time() - 600.0).abs() < 1e-6);
    let growth = rss[5] as i64 - rss[0] as i64;
    assert!(
        growth < 2048,
        "RSS grew {growth} kB between step 1000 and 6000: {rss:?}"
    );
}
