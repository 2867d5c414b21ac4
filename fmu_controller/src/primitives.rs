//! `Primitives4`: the paper's counter-example (its conclusion) — a controller with predefined
//! primitives that drives straight and reverses its direction when it hits something. It has no
//! adaptation: with a reversed wheel it keeps commanding all four wheels the same sign.
//!
//! Collision detection from the measured wheel velocities `x[1..4]` only: driving freely at
//! command `d·speed` every wheel reads about `d·speed`, so `m = mean_i(d·x_i)/speed ≈ 1`.
//! Pushing into a wall the front pair keeps spinning (≈ 1.0) while the rear pair is held
//! (≈ 0.07, SPEC 4.3), so `m` drops to ≈ 0.5 and lower once all wheels are stopped.

use fmi2::{
    indexed, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar, SpecBuilder, Values,
};
use serde::{Deserialize, Serialize};

/// Tolerance for comparing accumulated times (sums of step sizes are not exact).
const TIME_TOL: f64 = 1e-9;

/// Parameters of [`Primitives`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrimitivesParams {
    /// Command magnitude: all outputs are `direction·speed`. Default 1.0.
    pub speed: f64,
    /// Stall when `mean_i(direction·x_i) < stall_threshold·speed`. Default 0.7: halfway between
    /// the ≈ 0.5 of pushing into a wall and the ≈ 1.0 of driving freely, well above the sensor
    /// noise (σ 0.05 colored, ≈ 0.01 on the mean of four wheels).
    pub stall_threshold: f64,
    /// The stall must last this long (s) before the direction reverses. Default 0.3 s (three
    /// control steps of 0.1 s): long enough to ignore a single noisy or bumpy reading, short
    /// compared with the seconds a robot would otherwise push.
    pub stall_time: f64,
    /// After a reversal (and at the start) stall detection is off for this long (s), while the
    /// robot decelerates and accelerates the other way and its wheel readings pass through
    /// zero. Default 1.5 s: at the calibrated 18 N of drive per wheel the 12 kg robot needs
    /// ≈ 0.4 s to stop from 2.5 units/s, and about as long to reach speed again, plus margin.
    pub reverse_hold: f64,
}

impl Default for PrimitivesParams {
    fn default() -> Self {
        PrimitivesParams {
            speed: 1.0,
            stall_threshold: 0.7,
            stall_time: 0.3,
            reverse_hold: 1.5,
        }
    }
}

impl PrimitivesParams {
    /// Checks the parameters; the message names the offending parameter.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.speed.is_finite() && (0.0..=1.0).contains(&self.speed)) {
            return Err(format!("speed must be in [0, 1], got {}", self.speed));
        }
        if !(self.stall_threshold.is_finite() && (0.0..=1.0).contains(&self.stall_threshold)) {
            return Err(format!(
                "stall_threshold must be in [0, 1], got {}",
                self.stall_threshold
            ));
        }
        if !(self.stall_time.is_finite() && self.stall_time >= 0.0) {
            return Err(format!(
                "stall_time must be finite and >= 0, got {}",
                self.stall_time
            ));
        }
        if !(self.reverse_hold.is_finite() && self.reverse_hold >= 0.0) {
            return Err(format!(
                "reverse_hold must be finite and >= 0, got {}",
                self.reverse_hold
            ));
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

/// Value-reference handles of `Primitives4`.
#[derive(Debug)]
pub struct PrimVars {
    pub x: Vec<RealVar>,
    pub y: Vec<RealVar>,
    pub speed: RealVar,
    pub stall_threshold: RealVar,
    pub stall_time: RealVar,
    pub reverse_hold: RealVar,
    /// Local: +1 forward, −1 backward.
    pub direction: IntVar,
    /// Local: reversals so far.
    pub reversals: IntVar,
}

fn build_spec() -> (ModelSpec, PrimVars) {
    let d = PrimitivesParams::default();
    let mut b = SpecBuilder::new(
        "Primitives4",
        "Predefined primitives (no adaptation): drive straight, reverse when the wheel \
         velocities collapse (collision)",
    );
    b.default_experiment(0.0, 60.0, 0.1);
    let x = indexed("x", 4)
        .iter()
        .map(|nm| {
            b.real(nm, Causality::Input, "measured wheel velocity (normalized)")
                .real_start(0.0)
        })
        .collect();
    let y = indexed("y", 4)
        .iter()
        .map(|nm| {
            b.real(nm, Causality::Output, "wheel command")
                .real_start(0.0)
        })
        .collect();
    let p = Causality::Parameter;
    let speed = b
        .real("speed", p, "command magnitude")
        .tunable()
        .range(0.0, 1.0)
        .real_start(d.speed);
    let stall_threshold = b
        .real(
            "stall_threshold",
            p,
            "stall when mean(direction*x) < stall_threshold*speed",
        )
        .tunable()
        .range(0.0, 1.0)
        .real_start(d.stall_threshold);
    let stall_time = b
        .real("stall_time", p, "stall duration before reversing")
        .tunable()
        .min(0.0)
        .unit("s")
        .real_start(d.stall_time);
    let reverse_hold = b
        .real(
            "reverse_hold",
            p,
            "stall detection off for this long after a reversal and at the start",
        )
        .tunable()
        .min(0.0)
        .unit("s")
        .real_start(d.reverse_hold);
    let direction = b
        .integer("direction", Causality::Local, "+1 forward, -1 backward")
        .int_start(1);
    let reversals = b
        .integer("reversals", Causality::Local, "reversals so far")
        .int_start(0);
    (
        b.finish(),
        PrimVars {
            x,
            y,
            speed,
            stall_threshold,
            stall_time,
            reverse_hold,
            direction,
            reversals,
        },
    )
}

/// FMU model `Primitives4` (four wheels: front-left, front-right, rear-left, rear-right).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primitives4 {
    /// Controller state (rebuilt at initialize).
    pub ctrl: Primitives,
}

impl Primitives4 {
    fn table() -> &'static (ModelSpec, PrimVars) {
        static TABLE: std::sync::OnceLock<(ModelSpec, PrimVars)> = std::sync::OnceLock::new();
        TABLE.get_or_init(build_spec)
    }
    /// Value-reference handles.
    pub fn vars() -> &'static PrimVars {
        &Self::table().1
    }
    fn read_params(values: &Values) -> PrimitivesParams {
        let v = Self::vars();
        PrimitivesParams {
            speed: values.real(v.speed),
            stall_threshold: values.real(v.stall_threshold),
            stall_time: values.real(v.stall_time),
            reverse_hold: values.real(v.reverse_hold),
        }
    }
    fn write(&self, values: &mut Values, y: &[f64; 4]) {
        let v = Self::vars();
        for (&yv, &yi) in v.y.iter().zip(y) {
            values.set_real(yv, yi);
        }
        values.set_int(v.direction, self.ctrl.direction() as i32);
        values.set_int(v.reversals, self.ctrl.reversals() as i32);
    }
}

impl Model for Primitives4 {
    fn spec() -> &'static ModelSpec {
        &Self::table().0
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.ctrl.check_consistent()
    }

    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        Ok(Primitives4 {
            ctrl: Primitives::new(PrimitivesParams::default()),
        })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let p = Self::read_params(values);
        p.validate().map_err(ModelError::error)?;
        self.ctrl = Primitives::new(p);
        // Outputs are what the last doStep produced: none yet, so 0 (at rest).
        self.write(values, &[0.0; 4]);
        Ok(())
    }

    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let p = Self::read_params(values);
        p.validate().map_err(ModelError::error)?;
        self.ctrl.params = p;
        let v = Self::vars();
        let mut x = [0.0; 4];
        for (xi, &xv) in x.iter_mut().zip(&v.x) {
            *xi = values.real(xv);
        }
        let mut y = [0.0; 4];
        self.ctrl.step(h, &x, &mut y);
        self.write(values, &y);
        Ok(())
    }
}
