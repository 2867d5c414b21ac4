//! Short, seeded versions of the master fuzz targets (the long ones: `tests/fuzz`, see
//! tests/fuzz/README.md): modelDescription parser, SSD parser, SSP loading. Every input must
//! give Ok or Err, never a panic. The mutator and the targets are the fuzz crate's own files.
//!
//! Runs on a thread with a large stack, a margin for the recursive drop of deep (up to
//! `xmltree::MAX_DEPTH`) element trees.

#[path = "../../tests/src/mutate.rs"]
#[allow(dead_code)]
mod mutate;
#[path = "../../tests/fuzz/src/targets.rs"]
#[allow(dead_code)]
mod targets;

use mutate::{Kind, Mutator, Rng};
use std::panic::AssertUnwindSafe;
use std::path::{Path, PathBuf};
use targets::Outcome;

fn corpus(t: &str) -> Vec<Vec<u8>> {
    targets::read_corpus(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/fuzz/corpus")
            .join(t),
    )
}

/// Runs `n` inputs on a big-stack thread; panics list every finding.
fn campaign(
    name: &str,
    n: u64,
    gen: impl Fn(u64) -> Vec<u8> + Send,
    run: impl Fn(&[u8]) -> Outcome + Send,
) {
    let name = name.to_string();
    std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(256 << 20)
            .spawn_scoped(s, move || {
                let (mut acc, mut rej, mut findings) = (0, 0, Vec::new());
                for i in 0..n {
                    let input = gen(i);
                    match std::panic::catch_unwind(AssertUnwindSafe(|| run(&input))) {
                        Ok(Outcome::Accepted | Outcome::Adopted) => acc += 1,
                        Ok(Outcome::Rejected) => rej += 1,
                        Ok(Outcome::Finding(m)) => findings.push((i, m)),
                        Err(_) => findings.push((i, "panic".to_string())),
                    }
                }
                eprintln!(
                    "{name}: {n} inputs, {acc} accepted, {rej} rejected, {} findings",
                    findings.len()
                );
                assert!(
                    findings.is_empty(),
                    "{name} findings (seed 1, iteration: message): {findings:?}"
                );
                // The mutations must not be so wild that nothing parses, nor so mild that all does.
                assert!(
                    acc > 0 && rej > n / 4,
                    "{name}: {acc} accepted, {rej} rejected"
                );
            })
            .unwrap()
            .join()
            .unwrap();
    });
}

#[test]
fn fuzz_short_model_description_parser() {
    let m = Mutator::new(corpus("md"));
    campaign(
        "md",
        2000,
        |i| m.generate(&mut Rng::for_iteration(1, i), Kind::Xml),
        targets::md,
    );
}

#[test]
fn fuzz_short_ssd_parser() {
    let m = Mutator::new(corpus("ssd"));
    campaign(
        "ssd",
        2000,
        |i| m.generate(&mut Rng::for_iteration(1, i), Kind::Xml),
        targets::ssd,
    );
}

/// The FMU the SSP inputs embed (test-only, built by `cargo xtask fmus`).
fn passthrough() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let dir = std::env::var_os("GOS_FMU_TEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/fmu-test"));
    let p = dir.join("Passthrough.fmu");
    p.is_file().then_some(p)
}

#[test]
fn fuzz_short_ssp_loading() {
    let Some(p) = passthrough() else {
        panic!("Passthrough.fmu not built: run `cargo xtask fmus` first");
    };
    let s = targets::SspFuzz::new(corpus("ssp"), std::fs::read(p).unwrap());
    campaign("ssp", 400, |i| s.generate(1, i), |b| s.run(b));
}
