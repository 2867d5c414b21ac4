//! The FMI face of [`Primitives`]: the FMU model `Primitives4` (four wheels: front-left,
//! front-right, rear-left, rear-right).

use crate::primitives::{Primitives, PrimitivesParams};
use fmi2::{Context, Model, ModelError, ModelSpec, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Inputs of `Primitives4`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct PrimInputs {
    /// measured wheel velocity (normalized)
    #[fmi(start = 0.0)]
    pub x: [f64; 4],
}

/// Outputs of `Primitives4`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct PrimOutputs {
    /// wheel command
    #[fmi(start = 0.0)]
    pub y: [f64; 4],
}

/// Locals of `Primitives4`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "local")]
pub struct PrimLocals {
    /// +1 forward, -1 backward
    #[fmi(start = 1)]
    pub direction: i32,
    /// reversals so far
    #[fmi(start = 0)]
    pub reversals: i32,
}

/// The description and handles of `Primitives4`.
pub type PrimTable = fmi2::Table<PrimInputs, PrimOutputs, PrimitivesParams, PrimLocals>;

fn build_table() -> PrimTable {
    let mut b = SpecBuilder::new(
        "Primitives4",
        "Predefined primitives (no adaptation): drive straight, reverse when the wheel \
         velocities collapse (collision)",
    );
    b.default_experiment(0.0, 60.0, 0.1);
    fmi2::Table::new(b, 4)
}

/// FMU model `Primitives4`. It needs exactly four wheels (its collision test is the mean of
/// four readings), so it exists for no other channel count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primitives4 {
    /// Controller state (rebuilt at initialize).
    pub ctrl: Primitives,
}

impl Primitives4 {
    /// The description and value-reference handles.
    pub fn vars() -> &'static PrimTable {
        static TABLE: OnceLock<PrimTable> = OnceLock::new();
        TABLE.get_or_init(build_table)
    }
    fn write(&self, values: &mut Values, y: [f64; 4]) {
        let v = Self::vars();
        PrimOutputs { y }.write(values, &v.outputs);
        PrimLocals {
            direction: self.ctrl.direction() as i32,
            reversals: self.ctrl.reversals() as i32,
        }
        .write(values, &v.locals);
    }
}

impl Model for Primitives4 {
    fn spec() -> &'static ModelSpec {
        &Self::vars().spec
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.ctrl.check_consistent()
    }

    fn instantiate(values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        let p =
            PrimitivesParams::try_read(values, &Self::vars().params).map_err(ModelError::error)?;
        Ok(Primitives4 {
            ctrl: Primitives::new(p),
        })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let p = PrimitivesParams::read(values, &Self::vars().params);
        p.validate().map_err(ModelError::error)?;
        self.ctrl = Primitives::new(p);
        // Outputs are what the last doStep produced: none yet, so 0 (at rest).
        self.write(values, [0.0; 4]);
        Ok(())
    }

    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = Self::vars();
        // Tunable: re-read every step; their ranges were checked when they were set.
        self.ctrl.params = PrimitivesParams::read(values, &v.params);
        let x = PrimInputs::read(values, &v.inputs).x;
        let mut y = [0.0; 4];
        self.ctrl.step(h, &x, &mut y);
        self.write(values, y);
        Ok(())
    }
}
