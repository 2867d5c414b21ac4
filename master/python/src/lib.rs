//! `gos_fmi._native`: the master library in-process for Python (see `python/gos_fmi/`).

use pyo3::prelude::*;

/// Runs the `master` command line with `argv` (argv[0] is the program name) and returns its exit
/// status, as `target/release/master` would.
#[pyfunction]
fn cli_main(py: Python<'_>, argv: Vec<String>) -> u8 {
    py.detach(|| master_cli::cli::run(argv))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(cli_main, m)?)?;
    Ok(())
}
