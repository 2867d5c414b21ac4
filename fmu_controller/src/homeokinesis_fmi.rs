//! The FMI face of the [`Homeokinetic`] controller: `Homeokinesis<K>` for any channel count K
//! (shipped: [`Homeokinesis1`], [`Homeokinesis15`]). One doStep is one controller step,
//! whatever the step size.

use crate::homeokinesis::{Homeokinetic, HomeokineticParams};
use fmi2::{Context, Model, ModelError, ModelSpec, PerCount, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};

/// Inputs of a Homeokinesis FMU.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct HkInputs {
    /// sensor value (normalized)
    #[fmi(len = n, start = 0.0)]
    pub x: Vec<f64>,
}

/// Outputs of a Homeokinesis FMU.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct HkOutputs {
    /// motor command in [-1, 1]
    #[fmi(len = n, start = 0.0)]
    pub y: Vec<f64>,
}

/// Locals of a Homeokinesis FMU: the controller's matrices (written from its state).
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "local")]
pub struct HkLocals {
    /// controller matrix
    #[fmi(name = "C", matrix = (n, n))]
    pub c: Vec<f64>,
    /// model matrix
    #[fmi(name = "A", matrix = (n, n))]
    pub a: Vec<f64>,
    /// controller bias
    #[fmi(len = n)]
    pub h: Vec<f64>,
    /// Time-Loop Error of the last step
    #[fmi(name = "E")]
    pub e: f64,
}

/// The description and handles of a Homeokinesis FMU (built once per channel count).
pub type HkTable = fmi2::Table<HkInputs, HkOutputs, HomeokineticParams, HkLocals>;

/// Builds the variable table of an n-channel Homeokinesis FMU.
pub fn build_table(n: usize) -> HkTable {
    let mut b = SpecBuilder::new(
        &format!("Homeokinesis{n}"),
        &format!(
            "Homeokinetic controller with {n} channel(s): y = tanh(C x + h), model x' = A y, \
             C and h minimize the Time-Loop Error"
        ),
    );
    b.default_experiment(0.0, 60.0, 0.1);
    fmi2::Table::new(b, n)
}

/// The model state: the controller and its I/O buffers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HkState {
    pub ctrl: Homeokinetic,
    inputs: HkInputs,
    outputs: HkOutputs,
}

impl HkState {
    /// Invariants of a restored state: the controller's and the I/O buffers' sizes.
    fn check_consistent(&self, n: usize) -> Result<(), String> {
        self.ctrl.check_consistent(n)?;
        if self.inputs.x.len() != n || self.outputs.y.len() != n {
            return Err(format!("I/O buffers do not match {n} channels"));
        }
        Ok(())
    }

    /// A controller of `p` with its I/O buffers at the table's start values.
    fn new(t: &HkTable, n: usize, p: HomeokineticParams) -> Result<Self, String> {
        Ok(HkState {
            ctrl: Homeokinetic::new(n, p)?,
            inputs: t.start_inputs(),
            outputs: t.start_outputs(),
        })
    }

    fn write_locals(&self, v: &HkLocalsVars, values: &mut Values) {
        let n = self.ctrl.n();
        // Straight from the controller's matrices: a copy into `HkLocals` would be a second
        // buffer of n² per matrix in the FMU state.
        for i in 0..n {
            for j in 0..n {
                values.set_real(v.c[i * n + j], self.ctrl.c()[(i, j)]);
                values.set_real(v.a[i * n + j], self.ctrl.a()[(i, j)]);
            }
            values.set_real(v.h[i], self.ctrl.h()[i]);
        }
        values.set_real(v.e, self.ctrl.error());
    }

    fn initialize(&mut self, n: usize, v: &HkTable, values: &mut Values) -> Result<(), ModelError> {
        let p = HomeokineticParams::try_read(values, &v.params).map_err(ModelError::error)?;
        *self = HkState::new(v, n, p).map_err(ModelError::error)?;
        // No step has been done: the outputs keep their start value 0 (docs/design.md §2.3:
        // outputs are what the last doStep produced).
        self.outputs.write(values, &v.outputs);
        self.write_locals(&v.locals, values);
        Ok(())
    }

    fn do_step(&mut self, v: &HkTable, values: &mut Values) -> Result<(), ModelError> {
        let p = &v.params;
        self.ctrl
            .set_tunables(
                values.real(p.eps),
                values.real(p.factor_a),
                values.bool(p.learning),
            )
            .map_err(ModelError::error)?;
        self.inputs
            .try_read_into(values, &v.inputs)
            .map_err(ModelError::error)?;
        self.ctrl.step(&self.inputs.x, &mut self.outputs.y);
        self.outputs.write(values, &v.outputs);
        self.write_locals(&v.locals, values);
        Ok(())
    }
}

/// A Homeokinesis FMU with `K` channels (modelIdentifier `Homeokinesis<K>`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Homeokinesis<const K: usize> {
    /// Controller state (rebuilt from the parameters at initialize).
    pub state: HkState,
}

/// One-channel homeokinetic controller (one per wheel in the paper's wheeled robot).
pub type Homeokinesis1 = Homeokinesis<1>;
/// 15-channel homeokinetic controller (the paper's hand, one channel per joint).
pub type Homeokinesis15 = Homeokinesis<15>;

impl<const K: usize> Homeokinesis<K> {
    /// Number of channels.
    pub const N: usize = K;

    /// The description and value-reference handles of this FMU.
    pub fn vars() -> &'static HkTable {
        static TABLES: PerCount<HkTable> = PerCount::new();
        TABLES.get(K, build_table)
    }
}

impl<const K: usize> Model for Homeokinesis<K> {
    fn spec() -> &'static ModelSpec {
        &Self::vars().spec
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.state.check_consistent(K)
    }

    fn instantiate(values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        // Parameters may still change before initialize; fall back to the defaults if the
        // start values are not (yet) valid, initialize checks them properly.
        let p = HomeokineticParams::try_read(values, &Self::vars().params).unwrap_or_default();
        let t = Self::vars();
        let state = HkState::new(t, K, p)
            .or_else(|_| HkState::new(t, K, HomeokineticParams::default()))
            .map_err(ModelError::error)?;
        Ok(Homeokinesis { state })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        self.state.initialize(K, Self::vars(), values)
    }

    fn do_step(
        &mut self,
        _t: f64,
        _h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        self.state.do_step(Self::vars(), values)
    }
}
