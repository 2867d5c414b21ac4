//! Homeokinetic controller FMUs (Homeokinesis1, Homeokinesis15) and the Primitives4 counter-example.
//!
//! - [`homeokinesis`]: the n-channel homeokinetic controller of SPEC 4.1 as a plain type
//!   ([`Homeokinetic`]), plus [`time_loop_error`] / [`learning_deltas`] for analysis.
//! - [`fmu`]: the FMU models [`Homeokinesis1`] and [`Homeokinesis15`].
//! - [`primitives`]: [`Primitives4`] (drive straight, reverse on collision, no adaptation).

pub mod fmu;
pub mod homeokinesis;
mod linalg;
pub mod primitives;

pub use fmu::{Homeokinesis1, Homeokinesis15};
pub use homeokinesis::{
    learning_deltas, time_loop_error, Homeokinetic, HomeokineticParams, LearningDeltas,
};
pub use linalg::LuBuf;
pub use primitives::{Primitives, Primitives4, PrimitivesParams};

fmi2::export_fmus!(Homeokinesis1, Homeokinesis15, Primitives4);
