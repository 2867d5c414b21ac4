//! `gos_fmi._native`: the master library in-process for Python. The Python package
//! (`python/gos_fmi/`) wraps it: `simulate` turns the table into fmpy's structured array,
//! `System` adds the context manager and NumPy reads.
//!
//! The GIL is released whenever the master works (loading, stepping), so Python threads that
//! each drive their own system run in parallel. A whole `simulate` runs in a thread of its own
//! while the calling thread waits with the GIL released and looks for signals every
//! [`SIGNAL_POLL`]: Ctrl-C raises `KeyboardInterrupt` after the step in progress.

mod convert;
mod log_bridge;
mod simulate;
mod system;

use pyo3::prelude::*;

pyo3::create_exception!(
    _native,
    MasterError,
    pyo3::exceptions::PyRuntimeError,
    "An error of the master: the message is the one line `master` prints after `error:` (file, component, variable, FMI call, time)."
);

/// How often a waiting `simulate` looks for Python signals (Ctrl-C).
pub(crate) const SIGNAL_POLL: std::time::Duration = std::time::Duration::from_millis(20);

/// A master error as a Python exception with the command line's one-line message.
pub(crate) fn master_err(e: master::Error) -> PyErr {
    MasterError::new_err(e.to_string().replace('\n', " "))
}

/// Runs the `master` command line with `argv` (argv[0] is the program name) and returns its exit
/// status, as `target/release/master` would.
#[pyfunction]
fn cli_main(py: Python<'_>, argv: Vec<String>) -> u8 {
    py.detach(|| master_cli::cli::run(argv))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MasterError", m.py().get_type::<MasterError>())?;
    m.add_function(wrap_pyfunction!(cli_main, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_class::<system::System>()?;
    m.add_class::<system::State>()?;
    Ok(())
}
