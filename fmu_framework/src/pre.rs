//! Pure pre-processing logic (no FMI): model G and the compensation of Eqs. 2 and 3.
//!
//! Notation as in the paper: the robot's sensors `x^R` and motors `y^R`, the controller's sensors
//! `x^C` and commands `y^C`, Post's mapping `y^R = p y^C + q` (Eq. 1).

use serde::{Deserialize, Serialize};

/// Default learning rate of model G (`eps_b`). Not given in the paper. With commands of
/// magnitude ~0.5 the estimate relaxes with a time constant of about `1 / (eps_b E[y²]) ≈ 400`
/// control steps (40 s at 0.1 s), i.e. within the wheeled robot's 60 s adaptation phase, while
/// sensor noise of 0.05 leaves a stationary spread of only ~0.003 on `b`.
pub const DEFAULT_EPS_B: f64 = 0.01;

/// Parameters of Pre (N), declared once for the plain API and the FMUs (the doc comments are
/// the model description's).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct PreParams {
    /// learning rate of model G
    #[fmi(start = DEFAULT_EPS_B, min = 0.0)]
    pub eps_b: f64,
    /// initial response strength (B = b_init I)
    #[fmi(start = 1.0)]
    pub b_init: f64,
    /// model G learns (tunable)
    #[fmi(start = true, tunable)]
    pub learn_b: bool,
    /// general Eq. 2 with a full matrix B instead of the simplified Eq. 3
    #[fmi(start = false)]
    pub general: bool,
}

impl PreParams {
    /// Checks the parameters: the declared ranges (the export layer checked them at set time;
    /// this is for the plain API); no rule relates them. The message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|e| format!("parameter {e}"))
    }
}

/// The general form (Eq. 2) falls back to Eq. 3 when `|Σ_j y^C_j p_j b_ij|` is below
/// `GENERAL_DEN_ABS + GENERAL_DEN_REL · Σ_j |y^C_j p_j b_ij|`: the weights `v_is` are then
/// undefined (all commands ~0) or dominated by cancellation (they would amplify noise without bound).
pub const GENERAL_DEN_ABS: f64 = 1e-9;
/// Relative part of the Eq. 2 denominator guard, see [`GENERAL_DEN_ABS`].
pub const GENERAL_DEN_REL: f64 = 1e-6;

/// Model G, the linear predictor `x^R_{t+1} ≈ B y^R_t` learned online by gradient descent on the
/// squared prediction error.
///
/// Diagonal form (the paper's simplified wiring, sensor i measures what motor i drives):
/// `b_i += eps (x^R_i − b_i y^R_i) y^R_i`. Full form (for Eq. 2): the k × k matrix `B`,
/// `B_ij += eps (x^R_i − Σ_l B_il y^R_l) y^R_j`, starting at `b_init · I`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelG {
    k: usize,
    full: bool,
    /// `k` entries (diagonal form) or `k*k` entries row-major (full form).
    b: Vec<f64>,
}

impl ModelG {
    /// Diagonal model with every `b_i = b_init`.
    pub fn diagonal(k: usize, b_init: f64) -> Self {
        ModelG {
            k,
            full: false,
            b: vec![b_init; k],
        }
    }

    /// Full-matrix model `B = b_init · I`.
    pub fn full(k: usize, b_init: f64) -> Self {
        let mut b = vec![0.0; k * k];
        for i in 0..k {
            b[i * k + i] = b_init;
        }
        ModelG { k, full: true, b }
    }

    /// Checks a model decoded from untrusted bytes: `k` channels, the form's number of finite
    /// entries.
    pub fn check(&self, k: usize, full: bool) -> Result<(), String> {
        let n = if full { k * k } else { k };
        if self.k != k || self.full != full || self.b.len() != n {
            return Err(format!("model G has the wrong shape for {k} channels"));
        }
        if !self.b.iter().all(|b| b.is_finite()) {
            return Err("model G holds a non-finite entry".into());
        }
        Ok(())
    }

    /// Number of channels.
    pub fn k(&self) -> usize {
        self.k
    }

    /// Whether this is the full-matrix form.
    pub fn is_full(&self) -> bool {
        self.full
    }

    /// The response strength of sensor `i` to its own motor (`b_i`, or `B_ii` in the full form).
    pub fn b(&self, i: usize) -> f64 {
        if self.full {
            self.b[i * self.k + i]
        } else {
            self.b[i]
        }
    }

    /// Matrix entry `B_ij` (0 off the diagonal in the diagonal form).
    pub fn b_ij(&self, i: usize, j: usize) -> f64 {
        if self.full {
            self.b[i * self.k + j]
        } else if i == j {
            self.b[i]
        } else {
            0.0
        }
    }

    /// Row `i` of `B` (full form only).
    pub fn row(&self, i: usize) -> &[f64] {
        assert!(self.full, "row() needs the full form");
        &self.b[i * self.k..(i + 1) * self.k]
    }

    /// Sets `B_ij` (tests and initialisation); in the diagonal form only `i == j` is allowed.
    pub fn set_b_ij(&mut self, i: usize, j: usize, value: f64) {
        if self.full {
            self.b[i * self.k + j] = value;
        } else {
            assert_eq!(i, j, "the diagonal model has no off-diagonal entries");
            self.b[i] = value;
        }
    }

    /// The prediction `Σ_j B_ij y_j` of sensor `i`.
    pub fn predict(&self, i: usize, y_r: &[f64]) -> f64 {
        if self.full {
            self.row(i).iter().zip(y_r).map(|(b, y)| b * y).sum()
        } else {
            self.b[i] * y_r[i]
        }
    }

    /// One gradient step on the pair (`x_r` = x^R_{t+1}, `y_r` = y^R_t, the command that
    /// produced it) with learning rate `eps`.
    pub fn learn(&mut self, x_r: &[f64], y_r: &[f64], eps: f64) {
        let k = self.k;
        assert!(
            x_r.len() == k && y_r.len() == k,
            "ModelG::learn: length mismatch"
        );
        if self.full {
            for i in 0..k {
                // The error uses the row before its own update (a true gradient step).
                let err = x_r[i] - self.predict(i, y_r);
                for j in 0..k {
                    self.b[i * k + j] += eps * err * y_r[j];
                }
            }
        } else {
            for i in 0..k {
                let err = x_r[i] - self.b[i] * y_r[i];
                self.b[i] += eps * err * y_r[i];
            }
        }
    }
}

/// Eq. 1, Post's mapping for one channel: `y^R = p y^C + q`.
#[inline]
pub fn postprocess(y_c: f64, p: f64, q: f64) -> f64 {
    p * y_c + q
}

/// Eq. 3, the simplified pre-processing of one channel: `x^C = (x^R − b q) / p`.
#[inline]
pub fn preprocess_simplified(x_r: f64, b: f64, p: f64, q: f64) -> f64 {
    (x_r - b * q) / p
}

/// Result of the general pre-processing of one channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GeneralResult {
    /// `x^C_i`.
    pub x_c: f64,
    /// True when the denominator guard fell back to Eq. 3.
    pub fell_back: bool,
}

/// Eq. 2 for sensor `i`:
/// `x^C_i = Σ_s v_is (x^R_i − Σ_j B_ij q_j) / p_s` with
/// `v_is = y^C_s p_s B_is / Σ_j y^C_j p_j B_ij`, where `y_c_prev` holds the previous commands
/// `y^C_{t−1} = (y^R − q) / p` that produced `x_r_i`.
///
/// Since `Σ_s v_is / p_s = Σ_s y^C_s B_is / Σ_j y^C_j p_j B_ij` this is evaluated as one ratio.
/// When the denominator is tiny (see [`GENERAL_DEN_ABS`]) it falls back to Eq. 3 with `b_i = B_ii`.
pub fn preprocess_general(
    i: usize,
    x_r_i: f64,
    b_row: &[f64],
    p: &[f64],
    q: &[f64],
    y_c_prev: &[f64],
) -> GeneralResult {
    let mut offset = 0.0;
    let mut num = 0.0;
    let mut den = 0.0;
    let mut den_abs = 0.0;
    for j in 0..b_row.len() {
        offset += b_row[j] * q[j];
        num += y_c_prev[j] * b_row[j];
        let term = y_c_prev[j] * p[j] * b_row[j];
        den += term;
        den_abs += term.abs();
    }
    if den.abs() <= GENERAL_DEN_ABS + GENERAL_DEN_REL * den_abs {
        GeneralResult {
            x_c: preprocess_simplified(x_r_i, b_row[i], p[i], q[i]),
            fell_back: true,
        }
    } else {
        GeneralResult {
            x_c: (x_r_i - offset) * num / den,
            fell_back: false,
        }
    }
}
