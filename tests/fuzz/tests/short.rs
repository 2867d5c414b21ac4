//! The campaign driver on every target, briefly (seeded): counts add up, nothing is found,
//! and the same seed reproduces the same counts.

use gos_fuzz::{run_target, Budget};

fn budget(n: u64) -> Budget {
    Budget {
        start: 0,
        iterations: Some(n),
        seconds: None,
        hang_seconds: 60.0,
    }
}

#[test]
fn every_target_runs_clean_and_reproducibly() {
    for (t, n) in [
        ("md", 300),
        ("ssd", 300),
        ("ssp", 100),
        ("state:Homeokinesis1", 300),
        ("state:Postprocessing4", 300),
    ] {
        let a = run_target(t, 3, budget(n), None, false);
        assert_eq!(a.executions, n, "{t}");
        assert_eq!(
            a.accepted + a.rejected + a.adopted + a.findings.len() as u64,
            n,
            "{t}"
        );
        assert!(a.findings.is_empty(), "{t}: {:?}", a.findings);
        let b = run_target(t, 3, budget(n), None, false);
        assert_eq!(
            (a.accepted, a.rejected),
            (b.accepted, b.rejected),
            "{t} not reproducible"
        );
        eprintln!("{t}: {}", a.line());
    }
}
