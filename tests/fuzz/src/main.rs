//! `gos_fuzz`: long fuzz campaigns on stable Rust.
//!
//! ```text
//! gos_fuzz run <target> [--seconds S] [--iterations N] [--seed S] [--findings DIR]
//! gos_fuzz replay <target> --seed S --iteration I      (re-run one generated input)
//! gos_fuzz file <target> FILE                           (run a saved input)
//! ```
//! Targets: `md`, `ssd`, `ssp`, `state:<FMU>` (e.g. `state:WheeledRobot`). `run` is a
//! supervisor: the campaign runs in a child process (`worker`); if the child dies (signal,
//! abort, stack overflow) or hangs (exit 3 from the watchdog), the input that did it is saved
//! to the findings directory and a new child continues with the next iteration.

use gos_fuzz::{run_target, Budget};
use std::path::PathBuf;
use std::process::Command;
use std::time::Instant;

struct Args {
    cmd: String,
    target: String,
    seconds: Option<f64>,
    iterations: Option<u64>,
    seed: u64,
    start: u64,
    findings: PathBuf,
    file: Option<PathBuf>,
    hang: f64,
}

fn parse() -> Args {
    let v: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: gos_fuzz run|worker|replay|file <target> [--seconds S] [--iterations N] [--seed S] [--start I] [--iteration I] [--findings DIR] [--hang S] [FILE]";
    if v.len() < 2 {
        eprintln!("{usage}");
        std::process::exit(2);
    }
    let mut a = Args {
        cmd: v[0].clone(),
        target: v[1].clone(),
        seconds: None,
        iterations: None,
        seed: 1,
        start: 0,
        findings: gos_fuzz::crate_dir().join("findings"),
        file: None,
        hang: 20.0,
    };
    let mut k = 2;
    while k < v.len() {
        let val = || v.get(k + 1).cloned().unwrap_or_else(|| panic!("{usage}"));
        match v[k].as_str() {
            "--seconds" => a.seconds = Some(val().parse().unwrap()),
            "--iterations" => a.iterations = Some(val().parse().unwrap()),
            "--seed" => a.seed = val().parse().unwrap(),
            "--start" | "--iteration" => a.start = val().parse().unwrap(),
            "--findings" => a.findings = PathBuf::from(val()),
            "--hang" => a.hang = val().parse().unwrap(),
            f => {
                a.file = Some(PathBuf::from(f));
                k += 1;
                continue;
            }
        }
        k += 2;
    }
    a
}

fn main() {
    let a = parse();
    std::fs::create_dir_all(&a.findings).unwrap();
    let budget = Budget {
        start: a.start,
        iterations: a.iterations,
        seconds: a.seconds,
        hang_seconds: a.hang,
    };
    match a.cmd.as_str() {
        "worker" => {
            // Panics are findings, reported once by the campaign: keep stderr readable.
            std::panic::set_hook(Box::new(|_| {}));
            let st = run_target(&a.target, a.seed, budget, Some(&a.findings), true);
            println!("{}", st.line());
        }
        "replay" | "file" => {
            let input = a.file.as_ref().map(|f| std::fs::read(f).unwrap());
            let one = Budget {
                iterations: Some(1),
                ..budget
            };
            // Re-generate (replay) or substitute the saved bytes (file) for iteration `start`.
            let st = gos_fuzz::run_target_with(&a.target, a.seed, one, input);
            println!("{}", st.line());
            for (i, m) in &st.findings {
                println!("iteration {i}: {m}");
            }
        }
        "run" => supervise(&a),
        other => panic!("unknown command {other}"),
    }
}

fn supervise(a: &Args) {
    let t0 = Instant::now();
    let exe = std::env::current_exe().unwrap();
    let mut next = a.start;
    let (mut execs, mut acc, mut rej, mut finds, mut crashes) = (0u64, 0u64, 0u64, 0u64, 0u64);
    let mut adopted = 0u64;
    loop {
        let left_s = a.seconds.map(|s| s - t0.elapsed().as_secs_f64());
        let left_n = a.iterations.map(|n| (a.start + n).saturating_sub(next));
        if left_s.is_some_and(|s| s <= 0.0) || left_n == Some(0) {
            break;
        }
        let mut c = Command::new(&exe);
        c.args(["worker", &a.target, "--seed", &a.seed.to_string()])
            .args(["--start", &next.to_string(), "--hang", &a.hang.to_string()])
            .arg("--findings")
            .arg(&a.findings);
        if let Some(s) = left_s {
            c.args(["--seconds", &format!("{s:.1}")]);
        }
        if let Some(n) = left_n {
            c.args(["--iterations", &n.to_string()]);
        }
        let out = c.output().expect("spawning the worker");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        eprint!("{stderr}");
        let stats_file = a
            .findings
            .join(format!(".stats-{}", a.target.replace(':', "_")));
        let line = stdout
            .lines()
            .find(|l| l.starts_with("STATS"))
            .map(str::to_owned)
            // A dead worker printed nothing: take its last periodic counts.
            .or_else(|| std::fs::read_to_string(&stats_file).ok());
        let _ = std::fs::remove_file(&stats_file);
        if let Some(line) = &line {
            let get = |k: &str| -> u64 {
                line.split_whitespace()
                    .find_map(|w| w.strip_prefix(&format!("{k}=")))
                    .and_then(|v| v.parse().ok())
                    .unwrap_or(0)
            };
            execs += get("executions");
            acc += get("accepted");
            rej += get("rejected");
            adopted += get("adopted");
            finds += get("findings");
            println!("{line}");
        }
        if out.status.success() {
            break;
        }
        // The worker died: the crash file holds the input it was running.
        crashes += 1;
        let cf = a
            .findings
            .join(format!(".current-{}", a.target.replace(':', "_")));
        let bytes = std::fs::read(&cf).unwrap_or_default();
        if bytes.len() < 8 {
            eprintln!("worker died before its first input: {:?}", out.status);
            std::process::exit(1);
        }
        let i = u64::from_le_bytes(bytes[..8].try_into().unwrap());
        let kind = if out.status.code() == Some(3) {
            "hang"
        } else {
            "crash"
        };
        let saved = a.findings.join(format!(
            "{}-{kind}-{}-{i}.bin",
            a.target.replace(':', "_"),
            a.seed
        ));
        std::fs::write(&saved, &bytes[8..]).unwrap();
        println!(
            "{} {} seed {} iteration {i} ({:?}); input saved to {}",
            kind.to_uppercase(),
            a.target,
            a.seed,
            out.status,
            saved.display()
        );
        // Inputs run after the last periodic counts (at most ~1 s of them) are not in the
        // accepted/rejected split but are in the execution count.
        let counted = line
            .as_deref()
            .and_then(|l| {
                l.split_whitespace()
                    .find_map(|w| w.strip_prefix("next="))?
                    .parse::<u64>()
                    .ok()
            })
            .unwrap_or(next);
        execs += i.saturating_sub(counted) + 1;
        finds += 1;
        next = i + 1;
    }
    println!(
        "TOTAL {} seed {}: executions={execs} accepted={acc} rejected={rej} adopted={adopted} findings={finds} (process deaths {crashes}) in {:.0} s ({:.0}/s)",
        a.target,
        a.seed,
        t0.elapsed().as_secs_f64(),
        execs as f64 / t0.elapsed().as_secs_f64()
    );
}
