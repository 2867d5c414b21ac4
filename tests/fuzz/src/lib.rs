//! Stable-Rust fuzzing of the master and the FMUs' state deserialization: a seeded,
//! coverage-less, structure-aware mutation fuzzer (see `system_tests::mutate`) and a campaign
//! driver that catches panics, detects hangs with a watchdog and, under the supervisor of the
//! `gos_fuzz` binary, survives crashes (aborts, stack overflows, signals) of the process.
//!
//! Targets: `md` (modelDescription parser), `ssd` (SSD parser), `ssp` (SSP archive loading),
//! `state:<FMU>` (fmi2DeSerializeFMUstate of a shipped FMU through the C ABI).

pub use system_tests::mutate;
pub mod targets;

use std::io::Write;
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};
pub use targets::Outcome;

/// The fuzz crate's directory (seed corpora are under `corpus/`).
pub fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The seed corpus of a target.
pub fn corpus(target: &str) -> Vec<Vec<u8>> {
    targets::read_corpus(&crate_dir().join("corpus").join(target))
}

/// When a campaign stops.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    /// First iteration index (a restarted worker continues after the crashing input).
    pub start: u64,
    /// Iteration count limit.
    pub iterations: Option<u64>,
    /// Wall-time limit.
    pub seconds: Option<f64>,
    /// An input taking longer than this is a hang (the process exits with code 3).
    pub hang_seconds: f64,
}

/// Results of a campaign.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    pub executions: u64,
    pub accepted: u64,
    pub rejected: u64,
    /// Forged FMU states accepted as foreign states (rebuilt by the model, fmi2Warning).
    pub adopted: u64,
    /// (iteration, message) of every finding.
    pub findings: Vec<(u64, String)>,
    /// Iteration after the last one run.
    pub next: u64,
    pub seconds: f64,
    /// Slowest input (seconds) and its iteration.
    pub slowest: (f64, u64),
}

impl Stats {
    /// One summary line (parsed back by the supervisor).
    pub fn line(&self) -> String {
        format!(
            "STATS executions={} accepted={} rejected={} adopted={} findings={} next={} seconds={:.1} slowest={:.3}@{}",
            self.executions,
            self.accepted,
            self.rejected,
            self.adopted,
            self.findings.len(),
            self.next,
            self.seconds,
            self.slowest.0,
            self.slowest.1
        )
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "<non-string panic>".into())
}

/// Runs a campaign: `generate(i)` makes input `i`, `run` judges it. Panics become findings.
/// With `findings_dir`, each finding's input is saved there as `<name>-<seed>-<i>.bin`, and
/// (`crash_file`) every input is written to `.current-<name>` before it runs (iteration as
/// 8 bytes little endian, then the input) so a supervisor can save what crashed the process.
pub fn campaign(
    name: &str,
    seed: u64,
    budget: Budget,
    findings_dir: Option<&Path>,
    crash_file: bool,
    mut generate: impl FnMut(u64) -> Vec<u8>,
    mut run: impl FnMut(&[u8]) -> Outcome,
) -> Stats {
    let t0 = Instant::now();
    let started = Arc::new(AtomicU64::new(u64::MAX)); // ms since t0 of the running input
    let current = Arc::new(AtomicU64::new(0));
    {
        let (started, current, hang, name) = (
            started.clone(),
            current.clone(),
            budget.hang_seconds,
            name.to_string(),
        );
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(200));
            let s = started.load(Ordering::SeqCst);
            if s != u64::MAX && t0.elapsed().as_millis() as u64 > s + (hang * 1000.0) as u64 {
                eprintln!(
                    "HANG {name} seed {seed} iteration {}: input running for more than {hang} s",
                    current.load(Ordering::SeqCst)
                );
                std::process::exit(3);
            }
        });
    }
    let mut st = Stats {
        next: budget.start,
        ..Stats::default()
    };
    let crash_path = findings_dir.map(|d| d.join(format!(".current-{}", name.replace(':', "_"))));
    // Counts so far, rewritten every second: a supervisor reads them when the worker dies.
    let stats_path = findings_dir.map(|d| d.join(format!(".stats-{}", name.replace(':', "_"))));
    let mut last_stats = Instant::now();
    let mut i = budget.start;
    loop {
        if budget.iterations.is_some_and(|n| i >= budget.start + n)
            || budget
                .seconds
                .is_some_and(|s| t0.elapsed().as_secs_f64() >= s)
        {
            break;
        }
        let input = generate(i);
        if let (true, Some(p)) = (crash_file, &crash_path) {
            let mut f = std::fs::File::create(p).unwrap();
            f.write_all(&i.to_le_bytes()).unwrap();
            f.write_all(&input).unwrap();
        }
        current.store(i, Ordering::SeqCst);
        let ti = Instant::now();
        started.store(t0.elapsed().as_millis() as u64, Ordering::SeqCst);
        let out = std::panic::catch_unwind(AssertUnwindSafe(|| run(&input)))
            .unwrap_or_else(|p| Outcome::Finding(format!("panic: {}", panic_text(&*p))));
        started.store(u64::MAX, Ordering::SeqCst);
        let dt = ti.elapsed().as_secs_f64();
        if dt > st.slowest.0 {
            st.slowest = (dt, i);
        }
        st.executions += 1;
        match out {
            Outcome::Accepted => st.accepted += 1,
            Outcome::Rejected => st.rejected += 1,
            Outcome::Adopted => st.adopted += 1,
            Outcome::Finding(m) => {
                eprintln!("FINDING {name} seed {seed} iteration {i}: {m}");
                if let Some(d) = findings_dir {
                    let _ = std::fs::write(
                        d.join(format!("{}-{seed}-{i}.bin", name.replace(':', "_"))),
                        &input,
                    );
                }
                st.findings.push((i, m));
            }
        }
        i += 1;
        st.next = i;
        if let (true, Some(p)) = (crash_file, &stats_path) {
            if last_stats.elapsed() > Duration::from_secs(1) {
                st.seconds = t0.elapsed().as_secs_f64();
                let _ = std::fs::write(p, st.line());
                last_stats = Instant::now();
            }
        }
    }
    st.seconds = t0.elapsed().as_secs_f64();
    st
}

/// Runs `target` (`md`, `ssd`, `ssp`, `state:<FMU>`) for `budget` with `seed`.
pub fn run_target(
    target: &str,
    seed: u64,
    budget: Budget,
    findings_dir: Option<&Path>,
    crash_file: bool,
) -> Stats {
    run_inner(target, seed, budget, findings_dir, crash_file, None)
}

/// Runs `target` on `input` (a saved finding) when given, else on the generated inputs of
/// `budget` (a replay), with panics reported normally (no findings directory).
pub fn run_target_with(target: &str, seed: u64, budget: Budget, input: Option<Vec<u8>>) -> Stats {
    run_inner(target, seed, budget, None, false, input)
}

fn run_inner(
    target: &str,
    seed: u64,
    budget: Budget,
    findings_dir: Option<&Path>,
    crash_file: bool,
    input: Option<Vec<u8>>,
) -> Stats {
    use mutate::{Kind, Mutator, Rng};
    let fixed = |g: &dyn Fn(u64) -> Vec<u8>, i: u64| input.clone().unwrap_or_else(|| g(i));
    match target {
        "md" | "ssd" => {
            let m = Mutator::new(corpus(target));
            let f = if target == "md" {
                targets::md
            } else {
                targets::ssd
            };
            campaign(
                target,
                seed,
                budget,
                findings_dir,
                crash_file,
                |i| {
                    fixed(
                        &|i| m.generate(&mut Rng::for_iteration(seed, i), Kind::Xml),
                        i,
                    )
                },
                f,
            )
        }
        "ssp" => {
            let fmu = std::fs::read(system_tests::fmu_path("Passthrough")).unwrap();
            let mut s = targets::SspFuzz::new(corpus("ssp"), fmu);
            // TMPDIR of the process (the master's temp folders) must be empty after each run.
            let tmp = tempfile::Builder::new()
                .prefix("gos-fuzz-tmp-")
                .tempdir()
                .unwrap();
            let old_tmpdir = std::env::var_os("TMPDIR");
            std::env::set_var("TMPDIR", tmp.path());
            s.must_stay_empty = Some(tmp.path().to_path_buf());
            let s = s;
            let st = campaign(
                target,
                seed,
                budget,
                findings_dir,
                crash_file,
                |i| fixed(&|i| s.generate(seed, i), i),
                |b| s.run(b),
            );
            match old_tmpdir {
                Some(v) => std::env::set_var("TMPDIR", v),
                None => std::env::remove_var("TMPDIR"),
            }
            st
        }
        t if t.starts_with("state:") => {
            let id = &t["state:".len()..];
            let fmu = system_tests::Fmu::load(id);
            let mut sf = system_tests::fuzz_state::StateFuzz::new(&fmu);
            let m = sf.mutator.clone();
            let gen = |i| fixed(&|i| system_tests::fuzz_state::generate(&m, seed, i), i);
            campaign(
                t,
                seed,
                budget,
                findings_dir,
                crash_file,
                gen,
                |b| match sf.run(b) {
                    system_tests::fuzz_state::Outcome::Accepted => Outcome::Accepted,
                    system_tests::fuzz_state::Outcome::Rejected => Outcome::Rejected,
                    system_tests::fuzz_state::Outcome::Adopted => Outcome::Adopted,
                    system_tests::fuzz_state::Outcome::Finding(m) => Outcome::Finding(m),
                },
            )
        }
        other => panic!("unknown target {other}: md, ssd, ssp, state:<FMU>"),
    }
}
