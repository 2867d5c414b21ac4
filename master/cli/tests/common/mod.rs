//! Helpers of the command line's tests: the library tests' helpers (FMUs, archives, the
//! packaged systems) and running the `master` binary, which only this package builds.
#![allow(dead_code)]

#[path = "../../../tests/common/mod.rs"]
mod shared;
pub use shared::*;

/// A wheeled experiment short enough for a test: phases in seconds, two setups.
pub const SHORT: [&str; 8] = [
    "--adapt",
    "5",
    "--learn",
    "10",
    "--task",
    "15",
    "--setups",
    "framework,direct",
];

/// Runs the `master` binary.
pub fn run_master(args: &[&str]) -> (i32, String, String) {
    let out = child::output(std::process::Command::new(env!("CARGO_BIN_EXE_master")).args(args));
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
