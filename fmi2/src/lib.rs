//! FMI 2.0 Co-Simulation for this project's FMUs.
//!
//! - [`model`]: what a model implements (variable table, [`Model`] trait).
//! - [`xml`]: modelDescription.xml and GUID generation from the table.
//! - [`abi`]: the C types of the FMI 2.0 headers and the function table of a loaded binary
//!   (shared with the master).
//! - [`export`]: the 34 exported functions, the CS state machine, FMU states; stamped into a
//!   cdylib by `export_fmus!`.
//! - [`variables`]: `#[derive(Variables)]`, one declaration per variable, and the layout every
//!   model follows.
//! - [`channels`]: [`PerCount`], the tables of a model generic in its channel count.
//! - `state_mac`: the provenance tag of serialized FMU states (trusted only if this process
//!   wrote them).

// The derive names paths `::fmi2::...`; this makes them resolve inside this crate too.
extern crate self as fmi2;

pub mod abi;
pub mod channels;
pub mod export;
pub mod model;
mod state_mac;
pub mod variables;
pub mod xml;

pub use channels::PerCount;
pub use fmi2_derive::Variables;
pub use model::*;
pub use variables::{StringEnum, Variables};
