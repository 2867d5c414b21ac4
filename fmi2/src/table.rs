//! [`Table`]: a model's static tables, its model description and the handles of its variable
//! groups, built once (in a `OnceLock`, or per channel count in a [`crate::PerCount`]).
//!
//! Every model declares the same groups in the same order, inputs, outputs, parameters,
//! calculated parameters, locals (`()` for a group it has not), so one type holds them all:
//!
//! ```ignore
//! type PreTable = fmi2::Table<PreInputs, PreOutputs, PreParams, PreLocals>;
//! fn table<const K: usize>() -> &'static PreTable {
//!     static T: fmi2::PerCount<PreTable> = fmi2::PerCount::new();
//!     T.get(K, |k| fmi2::Table::new(SpecBuilder::new(..), k))
//! }
//! ```
//!
//! Start values are the table's too: [`Table::start`] is the value store as `fmi2Instantiate`
//! fills it, so a model reads its start values with the derive ([`Variables::read`]) instead
//! of writing them a second time.

use crate::model::{SpecBuilder, Values};
use crate::spec::ModelSpec;
use crate::variables::Variables;

/// The model description and the handles of one model (for one channel count).
pub struct Table<I: Variables, O: Variables, P: Variables, L: Variables = (), C: Variables = ()> {
    pub spec: ModelSpec,
    pub inputs: I::Vars,
    pub outputs: O::Vars,
    pub params: P::Vars,
    /// Calculated parameters (computed at initialization from the parameters).
    pub calculated: C::Vars,
    pub locals: L::Vars,
    start: Values,
}

impl<I: Variables, O: Variables, P: Variables, L: Variables, C: Variables> Table<I, O, P, L, C> {
    /// Declares inputs, outputs, parameters, calculated parameters and locals into `b` (in
    /// this order; `n` is the channel count of `len`/`matrix`) and finishes the description.
    pub fn new(mut b: SpecBuilder, n: usize) -> Self {
        let inputs = I::declare(&mut b, n);
        let outputs = O::declare(&mut b, n);
        let params = P::declare(&mut b, n);
        let calculated = C::declare(&mut b, n);
        let locals = L::declare(&mut b, n);
        let spec = b.finish();
        let start = Values::from_spec(&spec);
        Table {
            spec,
            inputs,
            outputs,
            params,
            calculated,
            locals,
            start,
        }
    }

    /// The value store filled with the start values (what `fmi2Instantiate` begins with).
    pub fn start(&self) -> &Values {
        &self.start
    }

    /// The inputs at their start values.
    pub fn start_inputs(&self) -> I {
        I::read(&self.start, &self.inputs)
    }

    /// The outputs at their start values (0 where an output is calculated).
    pub fn start_outputs(&self) -> O {
        O::read(&self.start, &self.outputs)
    }

    /// The parameters at their start values.
    pub fn start_params(&self) -> P {
        P::read(&self.start, &self.params)
    }
}
