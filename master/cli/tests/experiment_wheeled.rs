//! A reduced wheeled experiment through the real FMUs (built by `cargo xtask fmus`): the
//! framework reaches clearly more goals than the direct wiring, the three tasks start from the
//! same saved state, and `summary.json` has the documented shape.

use master_cli::experiment::wheeled::{run, WheeledOptions, TASKS};
use master_cli::experiment::CommonOptions;
mod common;

#[test]
fn framework_beats_direct_and_tasks_share_their_start() {
    let out = tempfile::tempdir().unwrap();
    let o = WheeledOptions {
        common: CommonOptions {
            trials: 6,
            seed: 1,
            jobs: 2,
            out: out.path().to_path_buf(),
            systems: common::ssp_dir(),
            ..CommonOptions::defaults("wheeled", 6)
        },
        setups: vec!["framework".into(), "direct".into()],
        ..WheeledOptions::default()
    };
    let trials = run(&o)
        .and_then(|r| r.into_trials())
        .expect("experiment runs");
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
            // The mean is the mean of the trials listed.
            let per: Vec<f64> = r["per_trial"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            let m = per.iter().sum::<f64>() / per.len() as f64;
            assert!(
                (r["mean"].as_f64().unwrap() - m).abs() < 1e-9,
                "{setup}/{task}: {r}"
            );
        }
    }
    // summary.md shows summary.json: our mean ± std (sem) per task, the paper's value beside it.
    let md = std::fs::read_to_string(out.path().join("summary.md")).unwrap();
    for setup in ["framework", "direct"] {
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {setup} |")))
            .unwrap_or_else(|| panic!("summary.md has no row for {setup}:\n{md}"));
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        for (k, task) in TASKS.iter().enumerate() {
            let r = &summary["results"][setup][task];
            let f = |key: &str| r[key].as_f64().unwrap();
            assert_eq!(
                cells[2 + k],
                format!("{:.1} ± {:.1} ({:.1})", f("mean"), f("std"), f("sem")),
                "{setup}/{task}: {row}"
            );
            let paper = summary["paper"][setup][task]
                .as_f64()
                .unwrap_or_else(|| panic!("summary.json has no paper value for {setup}/{task}"));
            assert_eq!(cells[5 + k], format!("{paper}"), "{setup}/{task}: {row}");
        }
    }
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

/// The number of `<rect>` elements of each (width, height) in an SVG.
fn rect_sizes(svg: &str) -> std::collections::BTreeMap<(String, String), usize> {
    let attr = |tag: &str, name: &str| {
        let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(tag[at..].split('"').next()?.to_string())
    };
    let mut sizes = std::collections::BTreeMap::new();
    for tag in svg.split("<rect").skip(1) {
        let tag = tag.split('>').next().unwrap_or("");
        if let (Some(w), Some(h)) = (attr(tag, "width"), attr(tag, "height")) {
            *sizes.entry((w, h)).or_insert(0) += 1;
        }
    }
    sizes
}

/// The trajectory figure draws the arena the plant ran in: `--set plant.obstacle_size=1.5`
/// gives four boxes of side 1.5 (they used to be drawn 2 × 2 whatever the setting).
#[test]
fn fig3_draws_the_obstacles_of_the_set_size() {
    let mut svgs = Vec::new();
    for size in ["1.5", "3"] {
        let out = tempfile::tempdir().unwrap();
        let o = WheeledOptions {
            common: CommonOptions {
                out: out.path().to_path_buf(),
                systems: common::ssp_dir(),
                overrides: vec![format!("plant.obstacle_size={size}")],
                ..CommonOptions::defaults("wheeled", 1)
            },
            setups: vec!["framework".into()],
            adapt: 1.0,
            learn: 1.0,
            task: 1.0,
            ..WheeledOptions::default()
        };
        let trials = run(&o)
            .and_then(|r| r.into_trials())
            .expect("experiment runs");
        let side: f64 = size.parse().unwrap();
        let arena = &trials[0].arena;
        assert_eq!(arena.obstacle_size, side);
        assert_eq!(arena.goal_square, 16.0);
        let boxes = &arena.obstacle_boxes;
        assert_eq!(boxes.len(), 4);
        assert_eq!(
            arena.goals,
            vec![(8.0, 8.0), (-8.0, 8.0), (-8.0, -8.0), (8.0, -8.0)]
        );
        for &(x, y, hx, hy) in boxes {
            assert_eq!((hx, hy), (side / 2.0, side / 2.0));
            assert_eq!(x.abs().max(y.abs()), 8.0, "box at ({x}, {y})");
        }
        let svg = std::fs::read_to_string(out.path().join("fig3_framework_obstacle.svg")).unwrap();
        svgs.push(rect_sizes(&svg));
    }
    // The four obstacle rectangles are the only ones whose size follows the setting, and
    // they are twice as large at side 3 as at 1.5 (within a pixel of rounding).
    let only_in = |a: &std::collections::BTreeMap<(String, String), usize>,
                   b: &std::collections::BTreeMap<(String, String), usize>| {
        a.iter()
            .filter(|(k, n)| b.get(*k) != Some(*n))
            .map(|((w, h), n)| (w.parse::<f64>().unwrap(), h.parse::<f64>().unwrap(), *n))
            .collect::<Vec<_>>()
    };
    let (small, large) = (only_in(&svgs[0], &svgs[1]), only_in(&svgs[1], &svgs[0]));
    assert_eq!(small.iter().map(|r| r.2).sum::<usize>(), 4, "{small:?}");
    assert_eq!(large.iter().map(|r| r.2).sum::<usize>(), 4, "{large:?}");
    for s in &small {
        for l in &large {
            let (rw, rh) = (l.0 / s.0, l.1 / s.1);
            assert!(
                (1.8..=2.2).contains(&rw) && (1.8..=2.2).contains(&rh),
                "{s:?} {l:?}"
            );
        }
    }
}
