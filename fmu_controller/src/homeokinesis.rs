//! The n-channel homeokinetic controller of docs/design.md §3 as a plain Rust type (no FMI).
//!
//! Controller `y = tanh(C x̄ + h)`, linear forward model `x_{t+1} ≈ A y_t`; `C` and `h` follow
//! the gradient of the Time-Loop Error `E = vᵀv`, `v = L⁻¹ξ`, `L = A·diag(g')·C`, and `A` the
//! gradient of the model error `ξ`. See [`Homeokinetic::step`] for the exact order of one step.

use crate::linalg::LuBuf;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Largest accepted `s4avg` / `s4delay`: the history buffers are preallocated with this many
/// columns at most, so an absurd value is rejected instead of exhausting memory.
pub const MAX_WINDOW: i32 = 10_000;

/// `L` counts as near singular when the smallest LU pivot is below `SINGULAR_FACTOR·√ridge`.
/// At that point the ridge pseudo-inverse `(LᵀL + λI)⁻¹Lᵀ` differs from the exact inverse by a
/// factor `1/(1 + λ/σ²) ≈ 1/(1 + 1/SINGULAR_FACTOR²)`, i.e. about 1 %, so switching is nearly
/// seamless; below it the exact `v = L⁻¹ξ` would grow like `1/σ` without bound (and `E` could
/// overflow to infinity), while the ridge solution stays below `|ξ|/(2√λ)`.
pub const SINGULAR_FACTOR: f64 = 10.0;

/// Parameters of the controller (docs/design.md §3.3), declared once for the plain API and the
/// FMUs (the doc comments are the model description's). `eps`, `factor_a` and `learning` may be
/// changed between steps ([`Homeokinetic::set_tunables`]); the others are fixed at construction.
///
/// Details: `warmup_steps` lets the history fill before learning starts. `average_outputs`
/// false (default, LpzRobots) averages the inputs over `s4avg` before the controller; true
/// computes `tanh(C x_t + h)` from the raw input and emits the average of the last `s4avg` such
/// values (the paper's literal "outputs averaged"); the emitted (averaged) output is what acts
/// on the world, so it is the y' the model learns from. `ridge` is the λ of the pseudo-inverse
/// used when L is near singular ([`SINGULAR_FACTOR`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct HomeokineticParams {
    /// learning rate of C and h
    #[fmi(start = 0.1, min = 0.0, tunable)]
    pub eps: f64,
    /// the model A learns with eps*factor_a
    #[fmi(start = 1.0, min = 0.0, tunable)]
    pub factor_a: f64,
    /// learn the bias h (else h = 0)
    #[fmi(start = true)]
    pub learn_bias: bool,
    /// learning of C, h and A on/off
    #[fmi(start = true, tunable)]
    pub learning: bool,
    /// averaging window in steps (inputs, or outputs with average_outputs)
    #[fmi(start = 1, min = 1, max = MAX_WINDOW)]
    pub s4avg: i32,
    /// delay d of the learning rule: x' = x(t-d), y' = y(t-d)
    #[fmi(start = 1, min = 1, max = MAX_WINDOW)]
    pub s4delay: i32,
    /// steps without learning at the start
    #[fmi(start = 10, min = 0)]
    pub warmup_steps: i32,
    /// initial C = c_init*I
    #[fmi(start = 1.0)]
    pub c_init: f64,
    /// initial A = a_init*I
    #[fmi(start = 1.0)]
    pub a_init: f64,
    /// every element of dC, dh, dA is clipped to +-update_clip
    #[fmi(start = 0.1, gt = 0.0)]
    pub update_clip: f64,
    /// ridge of the pseudo-inverse (L^T L + ridge I)^-1 L^T when L is near singular
    #[fmi(start = 1e-6, gt = 0.0)]
    pub ridge: f64,
    /// false: average the inputs over s4avg (LpzRobots); true: average the outputs
    #[fmi(start = false)]
    pub average_outputs: bool,
}

impl HomeokineticParams {
    /// Checks the parameters for a change of the tunable ones: the declared ranges (eps and
    /// factor_a >= 0, from the derive), and finite (for the plain API; FMI setters refuse NaN
    /// and infinities). The message names the offending parameter.
    pub fn validate_tunable(&self) -> Result<(), String> {
        self.check()?;
        for (name, x) in [("eps", self.eps), ("factor_a", self.factor_a)] {
            if !x.is_finite() {
                return Err(format!("{name} must be finite, got {x}"));
            }
        }
        Ok(())
    }

    /// Checks every parameter; the message names the offending parameter.
    pub fn validate(&self) -> Result<(), String> {
        // The declared ranges (eps, factor_a, s4avg, s4delay, warmup_steps, update_clip > 0,
        // ridge > 0), then what a range cannot say: finite (for the plain API; FMI setters
        // refuse NaN and infinities).
        self.validate_tunable()?;
        if !self.c_init.is_finite() {
            return Err(format!("c_init must be finite, got {}", self.c_init));
        }
        if !self.a_init.is_finite() {
            return Err(format!("a_init must be finite, got {}", self.a_init));
        }
        for (name, x) in [("update_clip", self.update_clip), ("ridge", self.ridge)] {
            if !x.is_finite() {
                return Err(format!("{name} must be finite, got {x}"));
            }
        }
        Ok(())
    }
}

/// Result of one evaluation of the learning rule (unclipped updates).
#[derive(Clone, Debug, PartialEq)]
pub struct LearningDeltas {
    /// Time-Loop Error E = vᵀv.
    pub e: f64,
    /// ΔC = ε(2μvᵀ − 4(μ⊙ζ⊙u)x'ᵀ).
    pub d_c: DMatrix<f64>,
    /// Δh = −4ε(μ⊙ζ⊙u) (zero when learn_bias is off).
    pub d_h: DVector<f64>,
    /// ΔA = ε·factor_a·ξy'ᵀ.
    pub d_a: DMatrix<f64>,
    /// Model error ξ = x − A y'.
    pub xi: DVector<f64>,
    /// True when L was near singular and the ridge pseudo-inverse was used.
    pub ridge_used: bool,
}

/// `out = a·b` (or `aᵀ·b` with `transpose_a`) for square matrices, without allocating.
fn mat_mul(a: &DMatrix<f64>, b: &DMatrix<f64>, out: &mut DMatrix<f64>, transpose_a: bool) {
    let n = a.nrows();
    for j in 0..n {
        for i in 0..n {
            let mut s = 0.0;
            for k in 0..n {
                let aik = if transpose_a { a[(k, i)] } else { a[(i, k)] };
                s += aik * b[(k, j)];
            }
            out[(i, j)] = s;
        }
    }
}

/// Preallocated buffers of the learning rule; fully overwritten by every evaluation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Learner {
    z: DVector<f64>,
    u: DVector<f64>,
    gp: DVector<f64>,
    xi: DVector<f64>,
    ag: DMatrix<f64>,
    l: DMatrix<f64>,
    m: DMatrix<f64>,
    lu: LuBuf,
    rhs: DVector<f64>,
    v: DVector<f64>,
    chi: DVector<f64>,
    tmp: DVector<f64>,
    mu: DVector<f64>,
    zeta: DVector<f64>,
    w: DVector<f64>,
    pub(crate) d_c: DMatrix<f64>,
    pub(crate) d_h: DVector<f64>,
    pub(crate) d_a: DMatrix<f64>,
    pub(crate) ridge_used: bool,
}

impl Learner {
    /// True if every buffer is sized for `n` channels.
    fn has_size(&self, n: usize) -> bool {
        let vectors = [
            &self.z, &self.u, &self.gp, &self.xi, &self.rhs, &self.v, &self.chi, &self.tmp,
            &self.mu, &self.zeta, &self.w, &self.d_h,
        ];
        let matrices = [&self.ag, &self.l, &self.m, &self.d_c, &self.d_a];
        vectors.iter().all(|v| v.len() == n)
            && matrices.iter().all(|m| m.shape() == (n, n))
            && self.lu.has_size(n)
    }

    pub(crate) fn new(n: usize) -> Self {
        let vz = || DVector::zeros(n);
        let mz = || DMatrix::zeros(n, n);
        Learner {
            z: vz(),
            u: vz(),
            gp: vz(),
            xi: vz(),
            ag: mz(),
            l: mz(),
            m: mz(),
            lu: LuBuf::new(n),
            rhs: vz(),
            v: vz(),
            chi: vz(),
            tmp: vz(),
            mu: vz(),
            zeta: vz(),
            w: vz(),
            d_c: mz(),
            d_h: vz(),
            d_a: mz(),
            ridge_used: false,
        }
    }

    /// Computes v and χ = L⁻ᵀv (or their ridge versions). Returns false if even the ridge
    /// solve produced non-finite numbers (only possible with absurd magnitudes).
    fn solve(&mut self, ridge: f64) -> bool {
        let min_pivot = self.lu.factor(&self.l);
        // A NaN pivot (non-finite L) also takes the ridge path.
        self.ridge_used = min_pivot.is_nan() || min_pivot < SINGULAR_FACTOR * ridge.sqrt();
        if !self.ridge_used {
            self.lu.solve(&self.xi, &mut self.v);
            self.lu.solve_transpose(&self.v, &mut self.chi);
            if self.v.iter().chain(self.chi.iter()).all(|a| a.is_finite()) {
                return true;
            }
            self.ridge_used = true;
        }
        // L⁺ = (LᵀL + λI)⁻¹Lᵀ: v = M⁻¹Lᵀξ and, M being symmetric, χ = L⁺ᵀv = L·M⁻¹v.
        mat_mul(&self.l, &self.l, &mut self.m, true);
        for i in 0..self.m.nrows() {
            self.m[(i, i)] += ridge;
        }
        self.rhs.gemv_tr(1.0, &self.l, &self.xi, 0.0);
        let p = self.lu.factor(&self.m);
        if p.is_nan() || p <= 0.0 {
            return false;
        }
        self.lu.solve(&self.rhs, &mut self.v);
        self.lu.solve(&self.v, &mut self.tmp);
        self.chi.gemv(1.0, &self.l, &self.tmp, 0.0);
        self.v.iter().chain(self.chi.iter()).all(|a| a.is_finite())
    }

    /// Evaluates the Time-Loop Error and, if `with_deltas`, the updates into `d_c`, `d_h`,
    /// `d_a` (unclipped). Returns E.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn eval(
        &mut self,
        c: &DMatrix<f64>,
        a: &DMatrix<f64>,
        h: &DVector<f64>,
        xp: &DVector<f64>,
        yp: &DVector<f64>,
        x: &DVector<f64>,
        p: &HomeokineticParams,
        with_deltas: bool,
    ) -> f64 {
        let n = h.len();
        // z = C x' + h, u = tanh z, g' = 1 − u².
        self.z.copy_from(h);
        self.z.gemv(1.0, c, xp, 1.0);
        for i in 0..n {
            let u = self.z[i].tanh();
            self.u[i] = u;
            self.gp[i] = 1.0 - u * u;
        }
        // ξ = x − A y'.
        self.xi.copy_from(x);
        self.xi.gemv(-1.0, a, yp, 1.0);
        // L = A·diag(g')·C. Plain loops: nalgebra's gemm on dynamic matrices goes through
        // matrixmultiply, which allocates a packing buffer per call.
        self.ag.copy_from(a);
        for k in 0..n {
            let g = self.gp[k];
            self.ag.column_mut(k).scale_mut(g);
        }
        mat_mul(&self.ag, c, &mut self.l, false);

        if !self.solve(p.ridge) {
            // Cannot happen with finite inputs of sane magnitude; keep E finite and learn
            // nothing rather than poison C with NaN.
            self.d_c.fill(0.0);
            self.d_h.fill(0.0);
            self.d_a.fill(0.0);
            return f64::MAX;
        }
        let e = self.v.dot(&self.v);
        let e = if e.is_finite() { e } else { f64::MAX };
        if !with_deltas {
            return e;
        }
        // μ = g' ⊙ (Aᵀχ), ζ = C v, w = μ⊙ζ⊙u.
        self.tmp.gemv_tr(1.0, a, &self.chi, 0.0);
        self.zeta.gemv(1.0, c, &self.v, 0.0);
        for i in 0..n {
            self.mu[i] = self.gp[i] * self.tmp[i];
            self.w[i] = self.mu[i] * self.zeta[i] * self.u[i];
        }
        let eps = p.eps;
        self.d_c.ger(2.0 * eps, &self.mu, &self.v, 0.0);
        self.d_c.ger(-4.0 * eps, &self.w, xp, 1.0);
        if p.learn_bias {
            self.d_h.copy_from(&self.w);
            self.d_h.scale_mut(-4.0 * eps);
        } else {
            self.d_h.fill(0.0);
        }
        self.d_a.ger(eps * p.factor_a, &self.xi, yp, 0.0);
        e
    }
}

/// The Time-Loop Error E(C, h) with A, x' (`xp`), y' (`yp`) and x held fixed, computed by the
/// same code the controller runs (ridge pseudo-inverse if L is near singular).
pub fn time_loop_error(
    c: &DMatrix<f64>,
    a: &DMatrix<f64>,
    h: &DVector<f64>,
    xp: &DVector<f64>,
    yp: &DVector<f64>,
    x: &DVector<f64>,
    ridge: f64,
) -> f64 {
    let p = HomeokineticParams {
        ridge,
        ..Default::default()
    };
    Learner::new(h.len()).eval(c, a, h, xp, yp, x, &p, false)
}

/// The unclipped updates the controller would apply for this state (uses `eps`, `factor_a`,
/// `learn_bias` and `ridge` of `p`). Allocates; for analysis and tests.
pub fn learning_deltas(
    c: &DMatrix<f64>,
    a: &DMatrix<f64>,
    h: &DVector<f64>,
    xp: &DVector<f64>,
    yp: &DVector<f64>,
    x: &DVector<f64>,
    p: &HomeokineticParams,
) -> LearningDeltas {
    let mut l = Learner::new(h.len());
    let e = l.eval(c, a, h, xp, yp, x, p, true);
    LearningDeltas {
        e,
        d_c: l.d_c.clone(),
        d_h: l.d_h.clone(),
        d_a: l.d_a.clone(),
        xi: l.xi.clone(),
        ridge_used: l.ridge_used,
    }
}

/// The n-channel homeokinetic controller. All buffers are allocated at construction; a step
/// does not allocate. Clone/serialize it to save its complete state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Homeokinetic {
    n: usize,
    params: HomeokineticParams,
    c: DMatrix<f64>,
    a: DMatrix<f64>,
    h: DVector<f64>,
    /// Time-Loop Error of the last step (0 until the history holds x_{t−d}).
    e: f64,
    /// Steps done so far.
    t: u64,
    /// Ring buffers, column `t % k`: raw inputs, emitted outputs, raw tanh outputs (the last
    /// only used with `average_outputs`).
    k: usize,
    x_hist: DMatrix<f64>,
    y_hist: DMatrix<f64>,
    yraw_hist: DMatrix<f64>,
    xbar: DVector<f64>,
    xcur: DVector<f64>,
    xp: DVector<f64>,
    yp: DVector<f64>,
    ycur: DVector<f64>,
    learner: Learner,
    ridge_used: bool,
}

impl Homeokinetic {
    /// A controller with `n` inputs and `n` outputs. Fails with a message naming the parameter
    /// if `params` is invalid.
    pub fn new(n: usize, params: HomeokineticParams) -> Result<Self, String> {
        if n == 0 {
            return Err("the number of channels must be >= 1".into());
        }
        params.validate()?;
        let k = (params.s4avg as usize).max(params.s4delay as usize + 1);
        let vz = || DVector::zeros(n);
        Ok(Homeokinetic {
            n,
            c: DMatrix::identity(n, n) * params.c_init,
            a: DMatrix::identity(n, n) * params.a_init,
            h: vz(),
            e: 0.0,
            t: 0,
            k,
            x_hist: DMatrix::zeros(n, k),
            y_hist: DMatrix::zeros(n, k),
            yraw_hist: DMatrix::zeros(n, if params.average_outputs { k } else { 0 }),
            xbar: vz(),
            xcur: vz(),
            xp: vz(),
            yp: vz(),
            ycur: vz(),
            learner: Learner::new(n),
            ridge_used: false,
            params,
        })
    }

    /// Checks the invariants of a controller restored from bytes: valid parameters and every
    /// buffer of the size they imply (a forged state must not make a step loop or index out of
    /// bounds).
    pub fn check_consistent(&self, n: usize) -> Result<(), String> {
        self.params.validate()?;
        let k = (self.params.s4avg as usize).max(self.params.s4delay as usize + 1);
        let yraw = if self.params.average_outputs { k } else { 0 };
        let square = |m: &DMatrix<f64>| m.nrows() == n && m.ncols() == n;
        let vectors = [
            &self.h, &self.xbar, &self.xcur, &self.xp, &self.yp, &self.ycur,
        ];
        if self.n != n
            || self.k != k
            || !square(&self.c)
            || !square(&self.a)
            || vectors.iter().any(|v| v.len() != n)
            || self.x_hist.shape() != (n, k)
            || self.y_hist.shape() != (n, k)
            || self.yraw_hist.shape() != (n, yraw)
            || !self.learner.has_size(n)
        {
            return Err(format!(
                "buffer sizes do not match {n} channels and the parameters"
            ));
        }
        Ok(())
    }

    /// Number of channels.
    pub fn n(&self) -> usize {
        self.n
    }
    /// Current parameters.
    pub fn params(&self) -> &HomeokineticParams {
        &self.params
    }
    /// Sets the tunable parameters (`eps`, `factor_a`, `learning`); the fixed ones are kept.
    pub fn set_tunables(&mut self, eps: f64, factor_a: f64, learning: bool) -> Result<(), String> {
        let p = HomeokineticParams {
            eps,
            factor_a,
            learning,
            ..self.params.clone()
        };
        p.validate_tunable()?;
        self.params = p;
        Ok(())
    }
    /// Controller matrix C.
    pub fn c(&self) -> &DMatrix<f64> {
        &self.c
    }
    /// Model matrix A.
    pub fn a(&self) -> &DMatrix<f64> {
        &self.a
    }
    /// Bias h.
    pub fn h(&self) -> &DVector<f64> {
        &self.h
    }
    /// Overwrites C (e.g. to start from a given state).
    pub fn set_c(&mut self, c: &DMatrix<f64>) {
        self.c.copy_from(c);
    }
    /// Overwrites A.
    pub fn set_a(&mut self, a: &DMatrix<f64>) {
        self.a.copy_from(a);
    }
    /// Overwrites h.
    pub fn set_h(&mut self, h: &DVector<f64>) {
        self.h.copy_from(h);
    }
    /// Time-Loop Error E of the last step (0 before the history holds x_{t−d}).
    pub fn error(&self) -> f64 {
        self.e
    }
    /// Whether the last step used the ridge pseudo-inverse (L near singular).
    pub fn ridge_used(&self) -> bool {
        self.ridge_used
    }
    /// Steps done.
    pub fn steps(&self) -> u64 {
        self.t
    }

    /// One controller step with input `x` (length n), writing `y` (length n):
    /// 1. store x_t; `x̄` = mean of the last `s4avg` inputs (zeros before the start);
    ///    `y_t = tanh(C x̄ + h)` (or, with `average_outputs`, the mean of the last `s4avg`
    ///    values of `tanh(C x_t + h)`);
    /// 2. if the history holds x_{t−d}: evaluate E with x' = x_{t−d}, y' = y_{t−d} and the
    ///    current C, A, h; if learning is on and more than `warmup_steps` steps have passed,
    ///    clip every element of ΔC, Δh, ΔA to ±`update_clip` and apply them (C, h, then A).
    ///
    /// The y written is the one computed in 1., before this step's update (as in LpzRobots:
    /// control, then learn).
    pub fn step(&mut self, x: &[f64], y: &mut [f64]) {
        let n = self.n;
        assert_eq!(x.len(), n, "input length");
        assert_eq!(y.len(), n, "output length");
        let k = self.k;
        let t = self.t as usize;
        let slot = t % k;
        for (i, &xi) in x.iter().enumerate() {
            self.xcur[i] = xi;
            self.x_hist[(i, slot)] = xi;
        }
        let avg = self.params.s4avg as usize;
        // Column of the entry j steps back; entries before the start are still zero.
        let col = |j: usize| (t + k - j) % k;
        if !self.params.average_outputs {
            self.xbar.fill(0.0);
            for j in 0..avg {
                self.xbar.axpy(1.0, &self.x_hist.column(col(j)), 1.0);
            }
            self.xbar /= avg as f64;
            self.ycur.copy_from(&self.h);
            self.ycur.gemv(1.0, &self.c, &self.xbar, 1.0);
            self.ycur.apply(|v| *v = v.tanh());
        } else {
            self.ycur.copy_from(&self.h);
            self.ycur.gemv(1.0, &self.c, &self.xcur, 1.0);
            self.ycur.apply(|v| *v = v.tanh());
            self.yraw_hist.set_column(slot, &self.ycur);
            self.ycur.fill(0.0);
            for j in 0..avg {
                self.ycur.axpy(1.0, &self.yraw_hist.column(col(j)), 1.0);
            }
            self.ycur /= avg as f64;
        }
        self.y_hist.set_column(slot, &self.ycur);
        y.copy_from_slice(self.ycur.as_slice());

        let d = self.params.s4delay as usize;
        if t >= d {
            self.xp.copy_from(&self.x_hist.column(col(d)));
            self.yp.copy_from(&self.y_hist.column(col(d)));
            let learn = self.params.learning && t > self.params.warmup_steps as usize;
            self.e = self.learner.eval(
                &self.c,
                &self.a,
                &self.h,
                &self.xp,
                &self.yp,
                &self.xcur,
                &self.params,
                learn,
            );
            self.ridge_used = self.learner.ridge_used;
            if learn {
                let clip = self.params.update_clip;
                let cl = |v: &mut f64| *v = v.clamp(-clip, clip);
                self.learner.d_c.apply(cl);
                self.learner.d_h.apply(cl);
                self.learner.d_a.apply(cl);
                self.c += &self.learner.d_c;
                self.h.axpy(1.0, &self.learner.d_h, 1.0);
                self.a += &self.learner.d_a;
            }
        }
        self.t += 1;
    }
}
