//! The options of a run as `gos_fmi._run` hands them to `simulate` and `System` alike: the
//! command line's [`RunArgs`] as JSON, and fmpy's input table beside it (too large for JSON).

use crate::master_err;
use master::input::Cells;
use master::simulation::SimulateOptions;
use master_cli::run_args::{OptionsError, RunArgs};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// fmpy's structured input array as (names, times, one column per name).
pub type InputTable = (Vec<String>, Vec<f64>, Vec<Column>);

/// One column of the input array: a float column as floats, an integer or bool one as Python
/// ints (never through f64, so an int64 or uint64 column is exact).
#[derive(FromPyObject)]
pub enum Column {
    Integers(Vec<i128>),
    Reals(Vec<f64>),
}

/// The engine's options of the JSON `options` (no stop token: the caller adds its own), and
/// its wall-time limit; a wrong value is a `ValueError`, an input that cannot be read a
/// `MasterError`.
pub fn run_options(
    options: &str,
    input_table: Option<InputTable>,
) -> PyResult<(SimulateOptions, Option<std::time::Duration>)> {
    let py_err = |e: OptionsError| match e {
        OptionsError::Invalid(m) => PyValueError::new_err(m),
        OptionsError::Master(e) => master_err(e),
    };
    let args = RunArgs::from_json(options).map_err(py_err)?;
    let mut opts = args.options().map_err(py_err)?;
    if let Some((names, times, columns)) = input_table {
        let columns = columns
            .into_iter()
            .map(|c| match c {
                Column::Integers(v) => Cells::Integers(v),
                Column::Reals(v) => Cells::Reals(v),
            })
            .collect();
        opts.input = Some(
            master::input::InputFile::from_columns(names, times, columns).map_err(master_err)?,
        );
    }
    Ok((opts, args.timeout.map(std::time::Duration::from_secs_f64)))
}
