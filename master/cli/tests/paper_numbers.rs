//! The paper's means have one home, `wheeled::PAPER` and `hand::PAPER`, which the experiments
//! print beside their own results; the README's tables and the design's §8 quote them and
//! must not drift from it.

use master_cli::experiment::{hand, wheeled};

fn read(rel: &str) -> String {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    std::fs::read_to_string(root.join(rel)).unwrap_or_else(|e| panic!("{rel}: {e}"))
}

/// The cells of the table row that starts with `| {head} |`, in `text`.
fn row(text: &str, file: &str, head: &str) -> Vec<String> {
    let line = text
        .lines()
        .find(|l| l.starts_with(&format!("| {head} |")))
        .unwrap_or_else(|| panic!("{file}: no table row \"| {head} |\""));
    line.trim_matches('|')
        .split('|')
        .skip(1)
        .map(|c| c.trim().to_string())
        .collect()
}

fn num(cell: &str) -> f64 {
    cell.parse()
        .unwrap_or_else(|_| panic!("{cell:?} is not a number"))
}

#[test]
fn the_readme_quotes_the_papers_means_as_the_code_holds_them() {
    let readme = read("README.md");
    for (setup, means) in wheeled::PAPER {
        let cells = row(&readme, "README.md", &format!("paper, {setup}"));
        let quoted: Vec<f64> = cells.iter().map(|c| num(c)).collect();
        assert_eq!(quoted, means, "README.md: the paper's {setup} row");
    }
    for (setup, placed) in hand::PAPER {
        let head = readme
            .lines()
            .find(|l| l.starts_with(&format!("| {setup} ")) && l.matches('|').count() == 4)
            .unwrap_or_else(|| panic!("README.md: no hand row for {setup}"));
        let last = head.trim_matches('|').split('|').next_back().unwrap();
        assert_eq!(
            num(last.trim()),
            placed,
            "README.md: the hand's {setup} row"
        );
    }
}

#[test]
fn the_designs_yardstick_is_the_codes() {
    let design = read("docs/design.md");
    let with = |head: &str| row(&design, "docs/design.md", head);
    let [framework, direct] = wheeled::PAPER.map(|(_, m)| m);
    for (k, task) in [
        "wheeled, goals in 10 min, *normal*",
        "wheeled, *obstacle*",
        "wheeled, *defective*",
    ]
    .into_iter()
    .enumerate()
    {
        let c = with(task);
        assert_eq!(
            (num(&c[0]), num(&c[1])),
            (framework[k], direct[k]),
            "design §8: {task}"
        );
    }
    let c = with("hand, objects placed of 10");
    assert_eq!(
        (num(&c[0]), num(&c[1])),
        (hand::PAPER[0].1, hand::PAPER[1].1)
    );
}
