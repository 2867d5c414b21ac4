//! Running a program from a test with a deadline: a child that hangs fails its test with what
//! it printed so far, instead of hanging the whole suite (a CI job would only time out).
//!
//! Dependency-free on purpose: `master/tests/common` includes this file with `#[path]`, and
//! the system tests use it through `system_tests::child`.

use std::io::Read;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The deadline of [`output`]: far beyond any test's program (the longest, a short
/// experiment, takes well under a minute), well within the CI job's limit.
pub const DEADLINE: Duration = Duration::from_secs(600);

/// `cmd.output()`, except that a child still running after [`DEADLINE`] is killed and the
/// test panics naming the command.
pub fn output(cmd: &mut Command) -> Output {
    output_within(cmd, DEADLINE)
}

/// [`output`] with the deadline `limit`.
pub fn output_within(cmd: &mut Command, limit: Duration) -> Output {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start {cmd:?}: {e}"));
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = r.read_to_end(&mut v);
            v
        })
    };
    let out = drain(Box::new(child.stdout.take().expect("piped")));
    let err = drain(Box::new(child.stderr.take().expect("piped")));
    let started = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().expect("waiting for the child") {
            break st;
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            // The readers are not joined: a grandchild may still hold the pipes.
            panic!("{cmd:?} still ran after {limit:?}: killed");
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Output {
        status,
        stdout: out.join().expect("stdout reader"),
        stderr: err.join().expect("stderr reader"),
    }
}

/// `cmd.status()` with the deadline of [`output`] (the output is captured, not shown: a
/// failing test prints it through its assertion).
pub fn status(cmd: &mut Command) -> std::process::ExitStatus {
    output(cmd).status
}
