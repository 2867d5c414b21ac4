//! FMU models `Homeokinesis1` and `Homeokinesis15`: the [`Homeokinetic`] controller behind
//! [`fmi2::Model`]. One doStep is one controller step, whatever the step size.

use crate::homeokinesis::{Homeokinetic, HomeokineticParams, MAX_WINDOW};
use fmi2::{
    indexed, BoolVar, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar,
    SpecBuilder, Values,
};
use serde::{Deserialize, Serialize};

/// Value-reference handles of a Homeokinesis FMU (built once with its spec).
#[derive(Debug)]
pub struct HkVars {
    pub x: Vec<RealVar>,
    pub y: Vec<RealVar>,
    pub eps: RealVar,
    pub factor_a: RealVar,
    pub learn_bias: BoolVar,
    pub learning: BoolVar,
    pub s4avg: IntVar,
    pub s4delay: IntVar,
    pub warmup_steps: IntVar,
    pub c_init: RealVar,
    pub a_init: RealVar,
    pub update_clip: RealVar,
    pub ridge: RealVar,
    pub average_outputs: BoolVar,
    /// `C[i,j]`, row-major.
    pub c: Vec<RealVar>,
    /// `A[i,j]`, row-major.
    pub a: Vec<RealVar>,
    pub h: Vec<RealVar>,
    pub e: RealVar,
}

/// Builds the variable table of an n-channel Homeokinesis FMU.
pub fn build_spec(model_identifier: &str, n: usize) -> (ModelSpec, HkVars) {
    let d = HomeokineticParams::default();
    let mut b = SpecBuilder::new(
        model_identifier,
        &format!(
            "Homeokinetic controller with {n} channel(s): y = tanh(C x + h), model x' = A y, \
             C and h minimize the Time-Loop Error"
        ),
    );
    b.default_experiment(0.0, 60.0, 0.1);
    let x = indexed("x", n)
        .iter()
        .map(|nm| {
            b.real(nm, Causality::Input, "sensor value (normalized)")
                .real_start(0.0)
        })
        .collect();
    let y = indexed("y", n)
        .iter()
        .map(|nm| {
            b.real(nm, Causality::Output, "motor command in [-1, 1]")
                .real_start(0.0)
        })
        .collect();
    let p = Causality::Parameter;
    let eps = b
        .real("eps", p, "learning rate of C and h")
        .tunable()
        .min(0.0)
        .real_start(d.eps);
    let factor_a = b
        .real("factor_a", p, "the model A learns with eps*factor_a")
        .tunable()
        .min(0.0)
        .real_start(d.factor_a);
    let learn_bias = b
        .boolean("learn_bias", p, "learn the bias h (else h = 0)")
        .bool_start(d.learn_bias);
    let learning = b
        .boolean("learning", p, "learning of C, h and A on/off")
        .tunable()
        .bool_start(d.learning);
    let s4avg = b
        .integer(
            "s4avg",
            p,
            "averaging window in steps (inputs, or outputs with average_outputs)",
        )
        .range(1.0, MAX_WINDOW as f64)
        .int_start(d.s4avg);
    let s4delay = b
        .integer(
            "s4delay",
            p,
            "delay d of the learning rule: x' = x(t-d), y' = y(t-d)",
        )
        .range(1.0, MAX_WINDOW as f64)
        .int_start(d.s4delay);
    let warmup_steps = b
        .integer("warmup_steps", p, "steps without learning at the start")
        .min(0.0)
        .int_start(d.warmup_steps);
    let c_init = b
        .real("c_init", p, "initial C = c_init*I")
        .real_start(d.c_init);
    let a_init = b
        .real("a_init", p, "initial A = a_init*I")
        .real_start(d.a_init);
    let update_clip = b
        .real(
            "update_clip",
            p,
            "every element of dC, dh, dA is clipped to +-update_clip",
        )
        .real_start(d.update_clip);
    let ridge = b
        .real(
            "ridge",
            p,
            "ridge of the pseudo-inverse (L^T L + ridge I)^-1 L^T when L is near singular",
        )
        .real_start(d.ridge);
    let average_outputs = b
        .boolean(
            "average_outputs",
            p,
            "false: average the inputs over s4avg (LpzRobots); true: average the outputs",
        )
        .bool_start(d.average_outputs);
    let l = Causality::Local;
    let mut c = Vec::with_capacity(n * n);
    let mut a = Vec::with_capacity(n * n);
    for i in 1..=n {
        for j in 1..=n {
            c.push(
                b.real(&format!("C[{i},{j}]"), l, "controller matrix")
                    .real_start(0.0),
            );
        }
    }
    for i in 1..=n {
        for j in 1..=n {
            a.push(
                b.real(&format!("A[{i},{j}]"), l, "model matrix")
                    .real_start(0.0),
            );
        }
    }
    let h = indexed("h", n)
        .iter()
        .map(|nm| b.real(nm, l, "controller bias").real_start(0.0))
        .collect();
    let e = b
        .real("E", l, "Time-Loop Error of the last step")
        .real_start(0.0);
    (
        b.finish(),
        HkVars {
            x,
            y,
            eps,
            factor_a,
            learn_bias,
            learning,
            s4avg,
            s4delay,
            warmup_steps,
            c_init,
            a_init,
            update_clip,
            ridge,
            average_outputs,
            c,
            a,
            h,
            e,
        },
    )
}

/// Reads all controller parameters from the value store.
pub fn read_params(v: &HkVars, values: &Values) -> HomeokineticParams {
    HomeokineticParams {
        eps: values.real(v.eps),
        factor_a: values.real(v.factor_a),
        learn_bias: values.bool(v.learn_bias),
        learning: values.bool(v.learning),
        s4avg: values.int(v.s4avg),
        s4delay: values.int(v.s4delay),
        warmup_steps: values.int(v.warmup_steps),
        c_init: values.real(v.c_init),
        a_init: values.real(v.a_init),
        update_clip: values.real(v.update_clip),
        ridge: values.real(v.ridge),
        average_outputs: values.bool(v.average_outputs),
    }
}

/// The model state shared by both FMUs: the controller and its I/O buffers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HkState {
    pub ctrl: Homeokinetic,
    xbuf: Vec<f64>,
    ybuf: Vec<f64>,
}

impl HkState {
    /// Invariants of a restored state: the controller's and the I/O buffers' sizes.
    fn check_consistent(&self, n: usize) -> Result<(), String> {
        self.ctrl.check_consistent(n)?;
        if self.xbuf.len() != n || self.ybuf.len() != n {
            return Err(format!("I/O buffers do not match {n} channels"));
        }
        Ok(())
    }

    fn new(n: usize, p: HomeokineticParams) -> Result<Self, String> {
        Ok(HkState {
            ctrl: Homeokinetic::new(n, p)?,
            xbuf: vec![0.0; n],
            ybuf: vec![0.0; n],
        })
    }

    fn write_locals(&self, v: &HkVars, values: &mut Values) {
        let n = self.ctrl.n();
        for i in 0..n {
            for j in 0..n {
                values.set_real(v.c[i * n + j], self.ctrl.c()[(i, j)]);
                values.set_real(v.a[i * n + j], self.ctrl.a()[(i, j)]);
            }
            values.set_real(v.h[i], self.ctrl.h()[i]);
        }
        values.set_real(v.e, self.ctrl.error());
    }

    fn initialize(&mut self, n: usize, v: &HkVars, values: &mut Values) -> Result<(), ModelError> {
        let p = read_params(v, values);
        *self = HkState::new(n, p).map_err(ModelError::error)?;
        // No step has been done: the outputs keep their start value 0 (SPEC 3: outputs are
        // what the last doStep produced).
        for &yv in &v.y {
            values.set_real(yv, 0.0);
        }
        self.write_locals(v, values);
        Ok(())
    }

    fn do_step(&mut self, v: &HkVars, values: &mut Values) -> Result<(), ModelError> {
        self.ctrl
            .set_tunables(
                values.real(v.eps),
                values.real(v.factor_a),
                values.bool(v.learning),
            )
            .map_err(ModelError::error)?;
        for (b, &xv) in self.xbuf.iter_mut().zip(&v.x) {
            *b = values.real(xv);
        }
        self.ctrl.step(&self.xbuf, &mut self.ybuf);
        for (&yv, &y) in v.y.iter().zip(&self.ybuf) {
            values.set_real(yv, y);
        }
        self.write_locals(v, values);
        Ok(())
    }
}

macro_rules! homeokinesis_fmu {
    ($(#[$doc:meta])* $name:ident, $n:expr) => {
        $(#[$doc])*
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        pub struct $name {
            /// Controller state (rebuilt from the parameters at initialize).
            pub state: HkState,
        }

        impl $name {
            /// Number of channels.
            pub const N: usize = $n;

            fn table() -> &'static (ModelSpec, HkVars) {
                static TABLE: std::sync::OnceLock<(ModelSpec, HkVars)> =
                    std::sync::OnceLock::new();
                TABLE.get_or_init(|| build_spec(stringify!($name), $n))
            }

            /// Value-reference handles of this FMU.
            pub fn vars() -> &'static HkVars {
                &Self::table().1
            }
        }

        impl Model for $name {
            fn spec() -> &'static ModelSpec {
                &Self::table().0
            }

            fn check_restored(&self, _values: &Values) -> Result<(), String> {
                self.state.check_consistent($n)
            }

            fn instantiate(values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
                // Parameters may still change before initialize; fall back to the defaults
                // if the start values are not (yet) valid, initialize checks them properly.
                let p = read_params(Self::vars(), values);
                let state = HkState::new($n, p)
                    .or_else(|_| HkState::new($n, HomeokineticParams::default()))
                    .map_err(ModelError::error)?;
                Ok($name { state })
            }

            fn initialize(
                &mut self,
                _start_time: f64,
                values: &mut Values,
                _ctx: &Context,
            ) -> Result<(), ModelError> {
                self.state.initialize($n, Self::vars(), values)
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
    };
}

homeokinesis_fmu!(
    /// One-channel homeokinetic controller (one per wheel in the paper's wheeled robot).
    Homeokinesis1,
    1
);
homeokinesis_fmu!(
    /// 15-channel homeokinetic controller (the paper's hand, one channel per joint).
    Homeokinesis15,
    15
);
