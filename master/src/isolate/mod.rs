//! Instances in child processes ("isolated"): an FMU that crashes, hangs, leaks or keeps
//! process-wide state cannot take the master down or disturb another instance.
//!
//! An isolated [`crate::Instance`] has the same API as an in-process one; its calls go to a
//! child process of a master executable ([`child_executable`]) started with [`CHILD_ARG`],
//! which loads the FMU from the parent's unpacked folder with the same import code and answers
//! the calls ([`serve_if_child`]). Transport: a shared memory region and a pipe as doorbell
//! (`channel.rs`); messages: `proto.rs`; the parent's side: `remote.rs`; the child's:
//! `child.rs`.
//!
//! Which instances are isolated: [`Isolation`] in [`IsolateOptions`] (`master simulate
//! --isolate`), and automatically every instance beyond the first of an FMU whose model
//! description says `canBeInstantiatedOnlyOncePerProcess="true"` (FMI 2.0, section 4.3.1:
//! "the FMU can be instantiated only once per process"), counted over the whole process.

mod channel;
mod child;
mod proto;
mod remote;

pub use child::serve_if_child;
pub(crate) use proto::Op;
pub(crate) use remote::Remote;

use crate::error::{Error, Result};
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::Mutex;

/// The first argument that makes a master executable serve one isolated instance.
pub const CHILD_ARG: &str = "__isolated-instance";

/// Which components run in child processes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Isolation {
    /// None chosen; the automatic isolation of single-instance FMUs still applies.
    #[default]
    None,
    /// None at all, not even automatically (to show what sharing a process does).
    Off,
    /// Every component.
    All,
    /// These components (names as in the system; for a single FMU its model name).
    Components(Vec<String>),
}

impl std::str::FromStr for Isolation {
    type Err = Error;
    fn from_str(s: &str) -> Result<Isolation> {
        Ok(match s.trim() {
            "none" | "" => Isolation::None,
            "off" => Isolation::Off,
            "all" => Isolation::All,
            list => Isolation::Components(
                list.split(',')
                    .map(|c| c.trim().to_string())
                    .filter(|c| !c.is_empty())
                    .collect(),
            ),
        })
    }
}

/// How instances are isolated (see the module documentation).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct IsolateOptions {
    /// Which components.
    pub isolation: Isolation,
    /// The most data memory (`RLIMIT_DATA`: heap and private mappings) each child may use;
    /// an allocation beyond it fails in the FMU, which usually ends the child.
    pub memory_limit: Option<u64>,
    /// The executable started for each isolated instance (default: this process's own
    /// executable, which must then call [`serve_if_child`] first; a host that is not a master
    /// program, such as the Python module, names the `master` program).
    pub executable: Option<PathBuf>,
    /// How long the master spins waiting for a child's reply before it sleeps (and the child
    /// for the next call), whatever the count of children; default: 20 µs while the children
    /// and this process fit the cores, none beyond (spinning then takes the core that
    /// computes).
    pub spin: Option<std::time::Duration>,
}

impl IsolateOptions {
    /// Whether component `name` is isolated by choice (not counting the automatic rule).
    pub fn chosen(&self, name: &str) -> bool {
        match &self.isolation {
            Isolation::None | Isolation::Off => false,
            Isolation::All => true,
            Isolation::Components(c) => c.iter().any(|c| c == name),
        }
    }

    /// Component names of [`Isolation::Components`] that are not in `names`.
    pub fn unknown<'a>(&'a self, names: &[&str]) -> Vec<&'a str> {
        match &self.isolation {
            Isolation::Components(c) => c
                .iter()
                .filter(|c| !names.contains(&c.as_str()))
                .map(String::as_str)
                .collect(),
            _ => Vec::new(),
        }
    }
}

/// The executable that serves isolated instances (see [`IsolateOptions::executable`]).
pub fn child_executable(opts: &IsolateOptions) -> Result<PathBuf> {
    if let Some(p) = &opts.executable {
        return Ok(p.clone());
    }
    std::env::current_exe()
        .map_err(|e| Error::system(format!("isolation: cannot find this program's path: {e}")))
}

/// GUIDs of single-instance FMUs with a live in-process instance (per process: the FMU's
/// global state is per process).
fn in_process() -> std::sync::MutexGuard<'static, BTreeSet<String>> {
    static IN_PROCESS: Mutex<BTreeSet<String>> = Mutex::new(BTreeSet::new());
    IN_PROCESS.lock().unwrap_or_else(|p| p.into_inner())
}

/// Claims the one in-process instance of a single-instance FMU: true if none is alive (the
/// caller then instantiates in-process and gives the claim back with [`release`]).
pub(crate) fn claim(guid: &str) -> bool {
    in_process().insert(guid.to_string())
}

/// Gives back a [`claim`] that returned true.
pub(crate) fn release(guid: &str) {
    in_process().remove(guid);
}

/// A [`claim`] given back when dropped (a field of the instance: dropped after the instance
/// is freed, so that a new in-process instance never meets the old one).
#[derive(Debug)]
pub(crate) struct Claim(pub String);

impl Drop for Claim {
    fn drop(&mut self) {
        release(&self.0);
    }
}

/// Bytes as the memory options write them (`256 MiB`).
pub(crate) fn human_bytes(n: u64) -> String {
    const UNITS: [(&str, u64); 3] = [("GiB", 1 << 30), ("MiB", 1 << 20), ("KiB", 1 << 10)];
    for (u, k) in UNITS {
        if n >= k && n / k * k == n {
            return format!("{} {u}", n / k);
        }
    }
    format!("{n} bytes")
}
