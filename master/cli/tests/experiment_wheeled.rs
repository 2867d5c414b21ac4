//! A reduced wheeled experiment through the real FMUs (built by `cargo xtask fmus`): the
//! framework reaches clearly more goals than the direct wiring, the three tasks start from the
//! same saved state, and `summary.json` has the documented shape.

use master_cli::experiment::wheeled::{run, WheeledOptions, TASKS};
mod common;

#[test]
fn framework_beats_direct_and_tasks_share_their_start() {
    let out = tempfile::tempdir().unwrap();
    let o = WheeledOptions {
        trials: 6,
        seed: 1,
        jobs: 2,
        out: out.path().to_path_buf(),
        systems: common::ssp_dir(),
        setups: vec!["framework".into(), "direct".into()],
        ..WheeledOptions::default()
    };
    let trials = run(&o).expect("experiment runs");
    assert_eq!(trials.len(), 12);
    for t in &trials {
        assert_eq!(t.tasks.len(), 3);
        // Every task starts from the state saved at the end of learning.
        for task in &t.tasks[1..] {
            assert_eq!(
                task.start, t.tasks[0].start,
                "{} trial {}",
                t.setup, t.trial
            );
        }
        assert_eq!(t.tasks[0].start[3], 360.0);
    }
    let mean = |setup: &str, k: usize| {
        let v: Vec<f64> = trials
            .iter()
            .filter(|t| t.setup == setup)
            .map(|t| t.tasks[k].goals)
            .collect();
        v.iter().sum::<f64>() / v.len() as f64
    };
    let (f, d) = (mean("framework", 0), mean("direct", 0));
    eprintln!("normal task: framework {f:.1} goals, direct {d:.1}");
    assert!(f >= 3.0 * d.max(1.0), "framework {f} vs direct {d}");

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["experiment"], "wheeled");
    assert_eq!(summary["trials"], 6);
    assert_eq!(summary["seed"], 1);
    for setup in ["framework", "direct"] {
        for task in TASKS {
            let r = &summary["results"][setup][task];
            assert!(
                r["mean"].is_number() && r["std"].is_number(),
                "{setup}/{task}: {r}"
            );
            assert_eq!(r["per_trial"].as_array().unwrap().len(), 6);
        }
    }
    assert_eq!(summary["paper"]["framework"]["normal"], 25.8);
    for f in [
        "summary.md",
        "fig2.svg",
        "fig2.png",
        "fig3_direct_normal.svg",
        "fig3_framework_normal.png",
        "fig3_framework_obstacle.svg",
        "goals.csv",
    ] {
        assert!(out.path().join(f).is_file(), "{f} missing");
    }
    let csv =
        std::fs::read_to_string(out.path().join("trials/framework_trial00_normal.csv")).unwrap();
    assert!(csv.lines().count() > 1000);
}
