//! FMI 2.0 Co-Simulation for this project's FMUs.
//!
//! - [`model`]: what a model implements (variable table, [`Model`] trait).
//! - [`xml`]: modelDescription.xml and GUID generation from the table.
//! - [`abi`]: the C types of the FMI 2.0 headers and the function table of a loaded binary
//!   (shared with the master).
//! - [`export`]: the 34 exported functions, the CS state machine, FMU states; stamped into a
//!   cdylib by `export_fmus!`.
//! - `state_mac`: the provenance tag of serialized FMU states (trusted only if this process
//!   wrote them).

pub mod abi;
pub mod export;
pub mod model;
mod state_mac;
pub mod xml;

pub use model::*;
