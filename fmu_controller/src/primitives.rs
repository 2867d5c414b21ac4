//! `Primitives4`: the paper's counter-example (its conclusion) — a controller with predefined
//! primitives that drives straight and reverses its direction when it hits something. It has no
//! adaptation: with a reversed wheel it keeps commanding all four wheels the same sign.
//!
//! Collision detection from the measured wheel velocities `x[1..4]` only: driving freely at
//! command `d·speed` every wheel reads about `d·speed`, so `m = mean_i(d·x_i)/speed ≈ 1`.
//! Pushing into a wall the front pair keeps spinning (≈ 1.0) while the rear pair is held
//! (≈ 0.07, docs/design.md §5.6), so `m` drops to ≈ 0.5 and lower once all wheels are stopped.

use serde::{Deserialize, Serialize};

/// Tolerance for comparing accumulated times (sums of step sizes are not exact).
const TIME_TOL: f64 = 1e-9;

/// Parameters of [`Primitives`], declared once for the plain API and `Primitives4` (the doc
/// comments are the model description's). Every one is tunable.
///
/// Defaults: `speed` 1.0. `stall_threshold` 0.7: halfway between the ≈ 0.5 of pushing into a
/// wall and the ≈ 1.0 of driving freely, well above the sensor noise (σ 0.05 colored, ≈ 0.01
/// on the mean of four wheels). `stall_time` 0.3 s (three control steps of 0.1 s): long enough
/// to ignore a single noisy or bumpy reading, short compared with the seconds a robot would
/// otherwise push. `reverse_hold` 1.5 s, while the robot decelerates and accelerates the other
/// way and its wheel readings pass through zero: at the calibrated 18 N of drive per wheel the
/// 12 kg robot needs ≈ 0.4 s to stop from 2.5 units/s, and about as long to reach speed again,
/// plus margin.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct PrimitivesParams {
    /// command magnitude
    #[fmi(start = 1.0, min = 0.0, max = 1.0, tunable)]
    pub speed: f64,
    /// stall when mean(direction*x) < stall_threshold*speed
    #[fmi(start = 0.7, min = 0.0, max = 1.0, tunable)]
    pub stall_threshold: f64,
    /// stall duration before reversing
    #[fmi(start = 0.3, min = 0.0, unit = "s", tunable)]
    pub stall_time: f64,
    /// stall detection off for this long after a reversal and at the start
    #[fmi(start = 1.5, min = 0.0, unit = "s", tunable)]
    pub reverse_hold: f64,
}

impl PrimitivesParams {
    /// Checks the parameters: the declared ranges, and finite; the message names the offending
    /// parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.check()?;
        for (name, x) in [
            ("stall_time", self.stall_time),
            ("reverse_hold", self.reverse_hold),
        ] {
            if !x.is_finite() {
                return Err(format!("{name} must be finite and >= 0, got {x}"));
            }
        }
        Ok(())
    }
}

/// The drive-straight-and-reverse controller as a plain type.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primitives {
    /// Parameters (may be changed between steps; validate them first).
    pub params: PrimitivesParams,
    direction: f64,
    /// Time left with stall detection off.
    hold_left: f64,
    /// How long the stall condition has held so far.
    stalled_for: f64,
    reversals: u32,
}

impl Primitives {
    /// Checks a controller decoded from untrusted bytes: valid parameters, direction ±1,
    /// finite timers (the hold may end up to one step below zero).
    pub fn check_consistent(&self) -> Result<(), String> {
        self.params.validate()?;
        if !(self.direction == 1.0 || self.direction == -1.0)
            || !(self.hold_left.is_finite() && self.hold_left <= self.params.reverse_hold + 1e-9)
            || !(self.stalled_for.is_finite() && self.stalled_for >= 0.0)
        {
            return Err("direction or timers out of range".into());
        }
        Ok(())
    }

    /// Starts driving forward; detection is held off for `reverse_hold` while it spins up.
    pub fn new(params: PrimitivesParams) -> Self {
        let hold_left = params.reverse_hold;
        Primitives {
            params,
            direction: 1.0,
            hold_left,
            stalled_for: 0.0,
            reversals: 0,
        }
    }

    /// +1 forward, −1 backward.
    pub fn direction(&self) -> f64 {
        self.direction
    }
    /// Number of reversals so far.
    pub fn reversals(&self) -> u32 {
        self.reversals
    }

    /// One control step of length `h` on wheel readings `x`; writes the commands into `y`.
    /// A reversal takes effect in the commands of the same step.
    pub fn step(&mut self, h: f64, x: &[f64; 4], y: &mut [f64; 4]) {
        let p = &self.params;
        if self.hold_left > TIME_TOL {
            self.hold_left -= h;
            self.stalled_for = 0.0;
        } else if p.speed > 0.0 {
            let m = x.iter().map(|v| self.direction * v).sum::<f64>() / 4.0;
            if m < p.stall_threshold * p.speed {
                self.stalled_for += h;
                if self.stalled_for + TIME_TOL >= p.stall_time {
                    self.direction = -self.direction;
                    self.reversals += 1;
                    self.hold_left = p.reverse_hold;
                    self.stalled_for = 0.0;
                }
            } else {
                self.stalled_for = 0.0;
            }
        }
        y.fill(self.direction * p.speed);
    }
}
