//! `master`: inspect and simulate FMI 2.0 Co-Simulation FMUs and SSP systems, and reproduce the
//! paper's experiments.

fn main() -> std::process::ExitCode {
    master_cli::cli::main()
}
