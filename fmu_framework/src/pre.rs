//! The pre-processing FMU N (`Preprocessing4`, `Preprocessing15`).

use crate::per_k::PerK;

use fmi2::{
    indexed, BoolVar, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar,
    SpecBuilder, Values,
};
use serde::{Deserialize, Serialize};

use crate::pre_logic::{preprocess_general, preprocess_simplified, ModelG, DEFAULT_EPS_B};

/// Start value of the inputs `p[i]` (Post's identity).
const P_START: f64 = 1.0;

/// Value references of one `Preprocessing<K>`.
#[derive(Debug)]
pub struct PreVars {
    /// Inputs `xR[i]`: the robot's sensors x^R(t).
    pub x_r: Vec<RealVar>,
    /// Inputs `yR[i]`: the command Post applied over the last step (it produced x^R(t)).
    pub y_r: Vec<RealVar>,
    /// Inputs `p[i]`, `q[i]`: the p, q Post applied over the last step.
    pub p: Vec<RealVar>,
    pub q: Vec<RealVar>,
    /// Outputs `xC[i]`: the controller's sensors.
    pub x_c: Vec<RealVar>,
    /// Outputs `b[i]`: model G's response strengths (the diagonal `B[i,i]` in the general form).
    pub b: Vec<RealVar>,
    /// Parameters.
    pub eps_b: RealVar,
    pub b_init: RealVar,
    pub learn_b: BoolVar,
    pub general: BoolVar,
    /// Locals `B[i,j]`, row-major (k × k).
    pub b_mat: Vec<RealVar>,
    /// Local `fallbacks`: how often Eq. 2 fell back to Eq. 3 (summed over channels).
    pub fallbacks: IntVar,
}

/// The static tables of one `K`: model description and handles.
pub struct PreTables {
    pub spec: ModelSpec,
    pub vars: PreVars,
}

fn build(k: usize) -> PreTables {
    let mut sb = SpecBuilder::new(
        &format!("Preprocessing{k}"),
        &format!(
            "Goal-orientation framework, pre-processing N with {k} channels: x^C = (x^R - b q) / p (Eq. 3) \
             or the general Eq. 2; model G x^R(t+1) ~ b y^R(t) learned online"
        ),
    );
    sb.default_experiment(0.0, 10.0, 0.1);
    let reals =
        |sb: &mut SpecBuilder, base: &str, c: Causality, d: &str, start: f64| -> Vec<RealVar> {
            indexed(base, k)
                .iter()
                .map(|n| sb.real(n, c, d).real_start(start))
                .collect()
        };
    let x_r = reals(&mut sb, "xR", Causality::Input, "robot sensor x^R(t)", 0.0);
    let y_r = reals(
        &mut sb,
        "yR",
        Causality::Input,
        "motor command Post applied over the last step (it produced xR)",
        0.0,
    );
    let p = reals(
        &mut sb,
        "p",
        Causality::Input,
        "p Post applied over the last step (> 0)",
        P_START,
    );
    let q = reals(
        &mut sb,
        "q",
        Causality::Input,
        "q Post applied over the last step",
        0.0,
    );
    // Computed at initialization from the inputs (FMI 2.0 section 2.2.8): xC[i] from channel
    // i (yR[i] only in the general form, where it decides Eq. 2's fallback), b[i] = b_init.
    let x_c = (1..=k)
        .map(|i| {
            let deps = [
                format!("xR[{i}]"),
                format!("yR[{i}]"),
                format!("p[{i}]"),
                format!("q[{i}]"),
                "b_init".into(),
                "general".into(),
            ];
            sb.real(
                &format!("xC[{i}]"),
                Causality::Output,
                "controller sensor x^C",
            )
            .calculated_from(&deps)
            .real()
        })
        .collect();
    let b = indexed("b", k)
        .iter()
        .map(|n| {
            sb.real(n, Causality::Output, "model G response strength b_i (B_ii)")
                .calculated_from(&["b_init"])
                .real()
        })
        .collect();
    let eps_b = sb
        .real(
            "eps_b",
            Causality::Parameter,
            "learning rate of model G (>= 0)",
        )
        .real_start(DEFAULT_EPS_B);
    let b_init = sb
        .real(
            "b_init",
            Causality::Parameter,
            "initial response strength (B = b_init I)",
        )
        .real_start(1.0);
    let learn_b = sb
        .boolean("learn_b", Causality::Parameter, "model G learns (tunable)")
        .tunable()
        .bool_start(true);
    let general = sb
        .boolean(
            "general",
            Causality::Parameter,
            "general Eq. 2 with a full matrix B instead of the simplified Eq. 3",
        )
        .bool_start(false);
    let mut b_mat = Vec::with_capacity(k * k);
    for i in 1..=k {
        for j in 1..=k {
            b_mat.push(
                sb.real(
                    &format!("B[{i},{j}]"),
                    Causality::Local,
                    "model G matrix entry B_ij",
                )
                .real_start(0.0),
            );
        }
    }
    let fallbacks = sb
        .integer(
            "fallbacks",
            Causality::Local,
            "Eq. 2 evaluations that fell back to Eq. 3",
        )
        .int_start(0);
    PreTables {
        spec: sb.finish(),
        vars: PreVars {
            x_r,
            y_r,
            p,
            q,
            x_c,
            b,
            eps_b,
            b_init,
            learn_b,
            general,
            b_mat,
            fallbacks,
        },
    }
}

/// The tables for `K`, built once.
pub fn pre_tables<const K: usize>() -> &'static PreTables {
    static TABLES: PerK<PreTables> = PerK::new();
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
    x_r: Vec<f64>,
    y_r: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
    y_c_prev: Vec<f64>,
}

/// Pre-processing for the wheeled robot (4 wheels).
pub type Preprocessing4 = Preprocessing<4>;
/// Pre-processing for the hand (15 joints).
pub type Preprocessing15 = Preprocessing<15>;

impl<const K: usize> Preprocessing<K> {
    fn vars() -> &'static PreVars {
        &pre_tables::<K>().vars
    }

    /// Model G (read-only; for tests and diagnostics).
    pub fn model_g(&self) -> &ModelG {
        &self.g
    }

    /// Reads the inputs into the scratch buffers; rejects a non-positive `p[i]` in a step.
    /// At initialization a non-positive `p[i]` counts as its start value 1: masters that cut
    /// the Pre/Post loop there feed 0 before Post's p arrives.
    fn read_inputs(&mut self, values: &Values, initializing: bool) -> Result<(), ModelError> {
        let v = Self::vars();
        for i in 0..K {
            self.x_r[i] = values.real(v.x_r[i]);
            self.y_r[i] = values.real(v.y_r[i]);
            self.p[i] = values.real(v.p[i]);
            self.q[i] = values.real(v.q[i]);
            if initializing && !(self.p[i] > 0.0) {
                self.p[i] = P_START;
            }
            if !(self.p[i] > 0.0) {
                return Err(ModelError::error(format!(
                    "input p[{}] = {} must be > 0 (Eq. 1 needs p_i > 0; wire it to Post's p[{}])",
                    i + 1,
                    self.p[i],
                    i + 1
                )));
            }
        }
        Ok(())
    }

    /// Computes `xC` and writes the outputs and locals.
    fn write_outputs(&mut self, values: &mut Values) {
        let v = Self::vars();
        if self.general {
            for j in 0..K {
                self.y_c_prev[j] = (self.y_r[j] - self.q[j]) / self.p[j];
            }
            for i in 0..K {
                let r = preprocess_general(
                    i,
                    self.x_r[i],
                    self.g.row(i),
                    &self.p,
                    &self.q,
                    &self.y_c_prev,
                );
                if r.fell_back {
                    self.fallbacks = self.fallbacks.saturating_add(1);
                }
                values.set_real(v.x_c[i], r.x_c);
            }
        } else {
            for i in 0..K {
                values.set_real(
                    v.x_c[i],
                    preprocess_simplified(self.x_r[i], self.g.b(i), self.p[i], self.q[i]),
                );
            }
        }
        for i in 0..K {
            values.set_real(v.b[i], self.g.b(i));
            for j in 0..K {
                values.set_real(v.b_mat[i * K + j], self.g.b_ij(i, j));
            }
        }
        values.set_int(v.fallbacks, self.fallbacks);
    }
}

impl<const K: usize> Model for Preprocessing<K> {
    fn spec() -> &'static ModelSpec {
        &pre_tables::<K>().spec
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.g.check(K, self.general)?;
        let vectors = [&self.x_r, &self.y_r, &self.p, &self.q, &self.y_c_prev];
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
        let v = Self::vars();
        Ok(Preprocessing {
            g: ModelG::diagonal(K, values.real(v.b_init)),
            eps_b: values.real(v.eps_b),
            general: values.bool(v.general),
            fallbacks: 0,
            x_r: vec![0.0; K],
            y_r: vec![0.0; K],
            p: vec![1.0; K],
            q: vec![0.0; K],
            y_c_prev: vec![0.0; K],
        })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = Self::vars();
        let eps_b = values.real(v.eps_b);
        if !(eps_b >= 0.0 && eps_b.is_finite()) {
            return Err(ModelError::error(format!(
                "parameter eps_b = {eps_b} must be a finite value >= 0 (model G's learning rate)"
            )));
        }
        let b_init = values.real(v.b_init);
        if !b_init.is_finite() {
            return Err(ModelError::error(format!(
                "parameter b_init = {b_init} must be finite"
            )));
        }
        self.eps_b = eps_b;
        self.general = values.bool(v.general);
        self.g = if self.general {
            ModelG::full(K, b_init)
        } else {
            ModelG::diagonal(K, b_init)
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
        if values.bool(v.learn_b) {
            self.g.learn(&self.x_r, &self.y_r, self.eps_b);
        }
        self.write_outputs(values);
        Ok(())
    }
}
