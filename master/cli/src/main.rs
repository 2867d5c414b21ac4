//! `master`: inspect and simulate FMI 2.0 Co-Simulation FMUs and SSP systems, and reproduce the
//! paper's experiments.

fn main() -> std::process::ExitCode {
    // A child process serving an isolated instance (`--isolate`) is this program too.
    if let Some(code) = master::isolate::serve_if_child() {
        return std::process::ExitCode::from(code);
    }
    master_cli::cli::main()
}
