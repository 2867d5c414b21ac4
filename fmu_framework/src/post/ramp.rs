//! The hand's opening ramp (the `schedule` mode): a smoothstep between closed and open.

use serde::{Deserialize, Serialize};

/// The hand's opening ramp: a level λ ∈ [0, 1] that moves at `1 / ramp_time` per second
/// towards 1 while the hand should be open and towards 0 otherwise; the applied shape is the
/// smoothstep `S(λ) = 3λ² − 2λ³` (the paper's "smooth ramp function"), so
/// `p = (1 − S(λ)) + S(λ) p_open`, `q = S(λ) q_open`, and a reversal mid-ramp stays continuous.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    /// λ.
    pub level: f64,
}

impl Ramp {
    /// Advances λ by a step of `h` seconds towards `open` (1) or closed (0).
    /// `ramp_time = 0` jumps. Values within 1e-9 of an end snap to it, so the ends are reached
    /// exactly after `ramp_time / h` steps despite rounding.
    pub fn advance(&mut self, open: bool, h: f64, ramp_time: f64) {
        let target = if open { 1.0 } else { 0.0 };
        if ramp_time <= 0.0 {
            self.level = target;
            return;
        }
        let d = h / ramp_time;
        let l = if open { self.level + d } else { self.level - d };
        self.level = if l >= 1.0 - 1e-9 {
            1.0
        } else if l <= 1e-9 {
            0.0
        } else {
            l
        };
    }

    /// `S(λ)`.
    pub fn shape(&self) -> f64 {
        let l = self.level;
        l * l * (3.0 - 2.0 * l)
    }

    /// `(p, q)` for the current level.
    pub fn pq(&self, p_open: f64, q_open: f64) -> (f64, f64) {
        let s = self.shape();
        // Written as a convex combination so the ends are exact: S = 1 gives p_open itself.
        ((1.0 - s) + s * p_open, s * q_open)
    }
}
