//! The isolation options every command that runs FMUs takes (simulate, experiment, sweep).

/// `--isolate` and `--isolate-memory` (simulate, experiment, sweep).
#[derive(clap::Args, serde::Deserialize, Debug, Clone, Default)]
#[serde(default, deny_unknown_fields)]
pub struct IsolateArgs {
    /// Run instances in child processes: all, none (default; still every instance beyond the
    /// first of an FMU declaring canBeInstantiatedOnlyOncePerProcess), off (not even those),
    /// or COMP,... . A crash, hang or leak of an isolated FMU ends the run with one error line.
    #[arg(long, value_name = "all|none|off|COMP,...")]
    pub isolate: Option<String>,
    /// The most data memory each isolated instance's process may use (e.g. 512M, 2G).
    #[arg(long, value_name = "SIZE", value_parser = master::import::parse_size)]
    pub isolate_memory: Option<u64>,
    /// How long the master and an isolated instance's process spin waiting for each other
    /// before they sleep, in µs, whatever the count of processes (default: 20 while they fit
    /// the cores, none beyond). A spin as long as the slowest FMU's step makes an isolated
    /// run as fast as an in-process one, for twice the CPU time.
    #[arg(long, value_name = "US", env = "GOS_FMI_ISOLATE_SPIN_US")]
    pub isolate_spin_us: Option<u64>,
    /// The program that serves isolated instances (default: this `master` program).
    #[arg(long, value_name = "PATH", env = "GOS_FMI_ISOLATE_EXE")]
    pub isolate_exe: Option<std::path::PathBuf>,
}

impl IsolateArgs {
    /// The library's options.
    pub fn options(&self) -> master::Result<master::IsolateOptions> {
        Ok(master::IsolateOptions {
            isolation: self.isolate.as_deref().unwrap_or("none").parse()?,
            memory_limit: self.isolate_memory,
            executable: self.isolate_exe.clone(),
            spin: self.isolate_spin_us.map(std::time::Duration::from_micros),
        })
    }
}
