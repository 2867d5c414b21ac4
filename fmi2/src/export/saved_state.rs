//! What an `fmi2FMUstate` points to: a heap copy of the model, the values and the clock, shared
//! by the FMU-state calls (`fmu_state`) and the byte form (`state_codec`).

use super::erased_model::ErasedModel;
use super::machine::Clock;
use crate::model::Values;

/// Tag at the start of every live FMU state ("GOSFMI2S").
pub(super) const STATE_MAGIC: u64 = 0x474f_5346_4d49_3253;

/// A saved FMU state, what an `fmi2FMUstate` points to.
pub(super) struct SavedState {
    pub(super) magic: u64,
    pub(super) guid: &'static str,
    pub(super) clock: Clock,
    pub(super) values: Values,
    pub(super) model: Box<dyn ErasedModel>,
}
