//! The FMI face of pre-processing N: `Preprocessing<K>` for any channel count K (shipped:
//! [`Preprocessing4`], [`Preprocessing15`]).

use fmi2::{Context, Model, ModelError, ModelSpec, PerCount, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};

use crate::pre::{preprocess_general, preprocess_simplified, ModelG, PreParams};

/// Inputs of Pre: the robot's sensors and what Post applied over the last step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct PreInputs {
    /// robot sensor x^R(t)
    #[fmi(name = "xR", len = n, start = 0.0)]
    pub x_r: Vec<f64>,
    /// motor command Post applied over the last step (it produced xR)
    #[fmi(name = "yR", len = n, start = 0.0)]
    pub y_r: Vec<f64>,
    /// p Post applied over the last step (> 0; a value <= 0 counts as this start value at
    /// initialization, where the Pre/Post loop may still be cut)
    #[fmi(len = n, start = 1.0)]
    pub p: Vec<f64>,
    /// q Post applied over the last step
    #[fmi(len = n, start = 0.0)]
    pub q: Vec<f64>,
}

/// Outputs of Pre. Computed at initialization from the inputs (FMI 2.0 section 2.2.8): xC[i]
/// from channel i (yR[i] only in the general form, where it decides Eq. 2's fallback), b[i] =
/// b_init.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct PreOutputs {
    /// controller sensor x^C
    #[fmi(name = "xC", len = n, calculated_from = ["xR[i]", "yR[i]", "p[i]", "q[i]", "b_init", "general"])]
    pub x_c: Vec<f64>,
    /// model G response strength b_i (B_ii)
    #[fmi(len = n, calculated_from = ["b_init"])]
    pub b: Vec<f64>,
}

/// Locals of Pre.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "local")]
pub struct PreLocals {
    /// model G matrix entry B_ij
    #[fmi(name = "B", matrix = (n, n), start = 0.0)]
    pub b_mat: Vec<f64>,
    /// Eq. 2 evaluations that fell back to Eq. 3
    #[fmi(start = 0)]
    pub fallbacks: i32,
}

/// The description and handles of one `Preprocessing<K>`.
pub type PreTable = fmi2::Table<PreInputs, PreOutputs, PreParams, PreLocals>;

fn build(k: usize) -> PreTable {
    let mut sb = SpecBuilder::new(
        &format!("Preprocessing{k}"),
        &format!(
            "Goal-orientation framework, pre-processing N with {k} channels: x^C = (x^R - b q) / p (Eq. 3) \
             or the general Eq. 2; model G x^R(t+1) ~ b y^R(t) learned online"
        ),
    );
    sb.default_experiment(0.0, 10.0, 0.1);
    fmi2::Table::new(sb, k)
}

/// The table for `K`, built once.
pub fn pre_tables<const K: usize>() -> &'static PreTable {
    static TABLES: PerCount<PreTable> = PerCount::new();
    TABLES.get(K, build)
}

/// Pre-processing N with `K` paired channels. Each step (inputs x^R(t) and the y^R, p, q that
/// produced it):
/// 1. model G learns from (x^R(t), y^R) if `learn_b` (so it learns from the start, also while
///    the framework is passive);
/// 2. `xC[i] = (xR[i] − b_i q_i) / p_i` (Eq. 3), or with `general` the full Eq. 2 with the
///    previous commands `y^C = (yR − q) / p` as weights (Eq. 3 when its denominator is tiny).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Preprocessing<const K: usize> {
    g: ModelG,
    eps_b: f64,
    general: bool,
    fallbacks: i32,
    // Per-step scratch (overwritten every step; kept in the state for simplicity).
    inputs: PreInputs,
    outputs: PreOutputs,
    y_c_prev: Vec<f64>,
}

/// Pre-processing for the wheeled robot (4 wheels).
pub type Preprocessing4 = Preprocessing<4>;
/// Pre-processing for the hand (15 joints).
pub type Preprocessing15 = Preprocessing<15>;

impl<const K: usize> Preprocessing<K> {
    fn vars() -> &'static PreTable {
        pre_tables::<K>()
    }

    /// Model G (read-only; for tests and diagnostics).
    pub fn model_g(&self) -> &ModelG {
        &self.g
    }

    /// Reads the inputs into the scratch buffers; rejects a non-positive `p[i]` in a step.
    /// At initialization a non-positive `p[i]` counts as its start value 1: masters that cut
    /// the Pre/Post loop there feed 0 before Post's p arrives.
    fn read_inputs(&mut self, values: &Values, initializing: bool) -> Result<(), ModelError> {
        let t = Self::vars();
        self.inputs
            .try_read_into(values, &t.inputs)
            .map_err(ModelError::error)?;
        for (i, p) in self.inputs.p.iter_mut().enumerate() {
            if initializing && !(*p > 0.0) {
                *p = t.start().real(t.inputs.p[i]);
            }
            if !(*p > 0.0) {
                return Err(ModelError::error(format!(
                    "input p[{}] = {} must be > 0 (Eq. 1 needs p_i > 0; wire it to Post's p[{}])",
                    i + 1,
                    *p,
                    i + 1
                )));
            }
        }
        Ok(())
    }

    /// Computes `xC` and writes the outputs and locals.
    fn write_outputs(&mut self, values: &mut Values) {
        let v = Self::vars();
        let inp = &self.inputs;
        let x_c = &mut self.outputs.x_c;
        if self.general {
            for j in 0..K {
                self.y_c_prev[j] = (inp.y_r[j] - inp.q[j]) / inp.p[j];
            }
            for i in 0..K {
                let r = preprocess_general(
                    i,
                    inp.x_r[i],
                    self.g.row(i),
                    &inp.p,
                    &inp.q,
                    &self.y_c_prev,
                );
                if r.fell_back {
                    self.fallbacks = self.fallbacks.saturating_add(1);
                }
                x_c[i] = r.x_c;
            }
        } else {
            for i in 0..K {
                x_c[i] = preprocess_simplified(inp.x_r[i], self.g.b(i), inp.p[i], inp.q[i]);
            }
        }
        for i in 0..K {
            self.outputs.b[i] = self.g.b(i);
        }
        self.outputs.write(values, &v.outputs);
        // Straight from model G: no second copy of B in the FMU state.
        for i in 0..K {
            for j in 0..K {
                values.set_real(v.locals.b_mat[i * K + j], self.g.b_ij(i, j));
            }
        }
        values.set_int(v.locals.fallbacks, self.fallbacks);
    }
}

impl<const K: usize> Model for Preprocessing<K> {
    fn spec() -> &'static ModelSpec {
        &pre_tables::<K>().spec
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.g.check(K, self.general)?;
        let i = &self.inputs;
        let o = &self.outputs;
        let vectors = [&i.x_r, &i.y_r, &i.p, &i.q, &o.x_c, &o.b, &self.y_c_prev];
        if !vectors
            .iter()
            .all(|v| v.len() == K && v.iter().all(|x| x.is_finite()))
        {
            return Err("an input buffer has the wrong length or a non-finite entry".into());
        }
        if !(self.eps_b >= 0.0 && self.eps_b.is_finite() && self.fallbacks >= 0) {
            return Err("eps_b or the fallback count is out of range".into());
        }
        Ok(())
    }

    fn instantiate(values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        // Everything at its start value, from the table (`values` holds the start values).
        let t = Self::vars();
        let p = PreParams::try_read(values, &t.params).map_err(ModelError::error)?;
        Ok(Preprocessing {
            g: ModelG::diagonal(K, p.b_init),
            eps_b: p.eps_b,
            general: p.general,
            fallbacks: 0,
            inputs: PreInputs::try_read(values, &t.inputs).map_err(ModelError::error)?,
            outputs: PreOutputs::try_read(values, &t.outputs).map_err(ModelError::error)?,
            y_c_prev: vec![0.0; K],
        })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let p = PreParams::read(values, &Self::vars().params);
        p.validate().map_err(ModelError::error)?;
        self.eps_b = p.eps_b;
        self.general = p.general;
        self.g = if self.general {
            ModelG::full(K, p.b_init)
        } else {
            ModelG::diagonal(K, p.b_init)
        };
        self.fallbacks = 0;
        self.read_inputs(values, true)?;
        // The start time has no "previous step": no learning, only the outputs.
        self.write_outputs(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        _t: f64,
        _h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = Self::vars();
        self.read_inputs(values, false)?;
        if values.bool(v.params.learn_b) {
            let i = &self.inputs;
            self.g.learn(&i.x_r, &i.y_r, self.eps_b);
        }
        self.write_outputs(values);
        Ok(())
    }
}
