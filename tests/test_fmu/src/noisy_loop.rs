//! [`NoisyLoop3`]: a 3-channel test plant, `x[i] = gain · u[i] + noise` per step, on which a
//! homeokinetic controller self-organizes (the world of the controller's own closed-loop test,
//! three times). The noise is what drives the learning: without it nothing moves.

use fmi2::{Context, Model, ModelError, ModelSpec, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Parameters of [`NoisyLoop3`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct NoisyLoopParams {
    /// response x = gain * u
    #[fmi(start = 0.8)]
    pub gain: f64,
    /// amplitude of the uniform sensor noise
    #[fmi(start = 0.1, min = 0.0)]
    pub noise: f64,
    /// seed of the noise
    #[fmi(start = 1)]
    pub seed: u32,
}

/// Inputs of [`NoisyLoop3`].
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct NoisyLoopInputs {
    /// motor command
    #[fmi(start = 0.0)]
    pub u: [f64; 3],
}

/// Outputs of [`NoisyLoop3`].
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct NoisyLoopOutputs {
    /// sensor: gain * u of the last step plus noise
    #[fmi(start = 0.0)]
    pub x: [f64; 3],
}

/// Value references of [`NoisyLoop3`].
#[derive(Debug)]
pub struct NoisyLoopVars {
    pub params: NoisyLoopParamsVars,
    pub inputs: NoisyLoopInputsVars,
    pub outputs: NoisyLoopOutputsVars,
}

fn table() -> &'static (ModelSpec, NoisyLoopVars) {
    static T: OnceLock<(ModelSpec, NoisyLoopVars)> = OnceLock::new();
    T.get_or_init(|| {
        let mut b = SpecBuilder::new(
            "NoisyLoop3",
            "Test plant: x[i] = gain * u[i] + uniform noise, three channels",
        );
        b.default_experiment(0.0, 100.0, 0.1);
        let vars = NoisyLoopVars {
            params: NoisyLoopParams::declare(&mut b, 3),
            inputs: NoisyLoopInputs::declare(&mut b, 3),
            outputs: NoisyLoopOutputs::declare(&mut b, 3),
        };
        (b.finish(), vars)
    })
}

/// The 3-channel test plant (see the module docs).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NoisyLoop3 {
    params: NoisyLoopParams,
    /// xorshift64 state (never 0).
    rng: u64,
}

impl NoisyLoop3 {
    /// Uniform in [-1, 1).
    fn uniform(&mut self) -> f64 {
        let mut s = self.rng;
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        self.rng = s;
        (s >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

impl Model for NoisyLoop3 {
    fn spec() -> &'static ModelSpec {
        &table().0
    }
    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        Ok(NoisyLoop3 {
            params: NoisyLoopParams::default(),
            rng: 1,
        })
    }
    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        self.params = NoisyLoopParams::read(values, &table().1.params);
        self.rng = 0x9e37_79b9_7f4a_7c15 ^ u64::from(self.params.seed);
        Ok(())
    }
    fn do_step(
        &mut self,
        _t: f64,
        _h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = &table().1;
        let u = NoisyLoopInputs::read(values, &v.inputs).u;
        let mut x = [0.0; 3];
        for (xi, ui) in x.iter_mut().zip(u) {
            *xi = self.params.gain * ui + self.params.noise * self.uniform();
        }
        NoisyLoopOutputs { x }.write(values, &v.outputs);
        Ok(())
    }
}
