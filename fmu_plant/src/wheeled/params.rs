//! The wheeled robot's parameters: what `WheeledSim::new` is built from and what the FMU
//! declares, with the rules between parameters that a range alone cannot say.

use serde::{Deserialize, Serialize};

use super::sim::WHEELS;
use crate::param_range::check_range;

/// How a defective wheel is broken (SPEC 4.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum DefectMode {
    /// The wheel is mounted reversed: its joint axis is flipped, so actuator and rotation sensor
    /// both see the opposite sense (the paper's setup).
    ReversedWheel,
    /// Only the command's sign flips; the sensor measures the true rotation.
    MotorOnly,
}

impl DefectMode {
    /// Parses the FMU string parameter (`reversed_wheel`, `motor_only`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "reversed_wheel" => Some(DefectMode::ReversedWheel),
            "motor_only" => Some(DefectMode::MotorOnly),
            _ => None,
        }
    }

    /// The string form used by the FMU parameter.
    pub fn as_str(self) -> &'static str {
        match self {
            DefectMode::ReversedWheel => "reversed_wheel",
            DefectMode::MotorOnly => "motor_only",
        }
    }
}

/// All parameters of the wheeled plant; `Default` gives the FMU's start values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WheeledParams {
    /// Internal physics step (s).
    pub physics_step: f64,
    /// Wheel–ground friction coefficient μ (cap of the tangential force per axis, μN).
    pub mu: f64,
    /// Force-dependent slip (m/s per N): the tyre is viscous with damping 1/slip.
    pub slip: f64,
    /// Wheel servo torque limit (N·m).
    pub motor_torque: f64,
    /// Wheel angular velocity at command 1 (rad/s); also the sensor scale.
    pub max_wheel_speed: f64,
    /// Velocity-servo gain of the wheel motors (rapier motor factor).
    pub motor_factor: f64,
    /// Softness of contacts with fixed bodies: natural frequency (Hz).
    pub contact_frequency: f64,
    /// Softness of contacts with fixed bodies: damping ratio.
    pub contact_damping_ratio: f64,
    /// Solver substeps per physics step.
    pub solver_substeps: u32,
    /// Internal PGS iterations per substep.
    pub pgs_iterations: u32,
    /// Inner side of the square arena.
    pub arena_size: f64,
    /// Side of the centred square whose corners are the goals.
    pub goal_square: f64,
    /// Distance from the body centre within which a goal counts as reached.
    pub goal_radius: f64,
    /// After this many seconds without reaching it the goal switches to the next (0 = never).
    pub goal_timeout: f64,
    /// Obstacle boxes at the midpoints of the goal square's sides.
    pub obstacles: bool,
    /// Side of the (square) obstacle boxes.
    pub obstacle_size: f64,
    /// Shift of the boxes from the sides' midpoints towards the arena centre (0: on the straight
    /// paths between the goals; negative: towards the walls).
    pub obstacle_offset: f64,
    /// Defective wheel, 1..4; 0 = none.
    pub defect_wheel: u32,
    /// What the defect does.
    pub defect_mode: DefectMode,
    /// Colored sensor-noise amplitude σ.
    pub noise: f64,
    /// Seed of the sensor noise.
    pub seed: u64,
    /// Start position x (planar, see module docs).
    pub start_x: f64,
    /// Start position y.
    pub start_y: f64,
    /// Start heading (deg, counter-clockwise from +x).
    pub start_heading: f64,
}

impl Default for WheeledParams {
    fn default() -> Self {
        WheeledParams {
            physics_step: 0.01,
            mu: 2.4,
            slip: 0.01,
            motor_torque: 3.0,
            max_wheel_speed: 15.0,
            motor_factor: 1.0e4,
            contact_frequency: 10.0,
            contact_damping_ratio: 10.0,
            solver_substeps: 4,
            pgs_iterations: 2,
            arena_size: 32.0,
            goal_square: 16.0,
            goal_radius: 1.0,
            goal_timeout: 0.0,
            obstacles: false,
            obstacle_size: 2.0,
            obstacle_offset: 0.0,
            defect_wheel: 0,
            defect_mode: DefectMode::ReversedWheel,
            noise: 0.05,
            seed: 1,
            start_x: 0.0,
            start_y: 0.0,
            start_heading: 0.0,
        }
    }
}

/// Allowed ranges (inclusive) of the bounded parameters: the modelDescription's min/max and
/// [`WheeledParams::validate`] use these. The upper bounds keep the f32 physics finite and the
/// cost of a step bounded (a 1e20 m arena, from a forged state, made parry's EPA panic; a
/// 1e-300 s physics step would never finish a communication step).
pub mod limits {
    pub const PHYSICS_STEP: (f64, f64) = (1e-4, 0.1);
    pub const MU: (f64, f64) = (0.0, 100.0);
    pub const SLIP: (f64, f64) = (1e-6, 10.0);
    pub const MOTOR_TORQUE: (f64, f64) = (0.0, 1e4);
    pub const MAX_WHEEL_SPEED: (f64, f64) = (1e-3, 1e3);
    pub const MOTOR_FACTOR: (f64, f64) = (1e-6, 1e6);
    pub const CONTACT_FREQUENCY: (f64, f64) = (1e-3, 1e4);
    pub const CONTACT_DAMPING_RATIO: (f64, f64) = (0.0, 1e3);
    pub const ARENA_SIZE: (f64, f64) = (2.0, 1e3);
    /// Also below `arena_size`.
    pub const GOAL_SQUARE: (f64, f64) = (0.1, 1e3);
    pub const GOAL_RADIUS: (f64, f64) = (1e-3, 1e3);
    pub const GOAL_TIMEOUT: (f64, f64) = (0.0, 1e9);
    /// Also at most `arena_size / 4`.
    pub const OBSTACLE_SIZE: (f64, f64) = (0.01, 1e3);
    /// Also keeps the boxes inside the arena.
    pub const OBSTACLE_OFFSET: (f64, f64) = (-1e3, 1e3);
    pub const NOISE: (f64, f64) = (0.0, 10.0);
}

/// [`check_range`] over a closed range, as every wheeled parameter has.
pub(super) fn within(name: &str, v: f64, range: (f64, f64)) -> Result<(), String> {
    check_range(name, v, range, false, "")
}

impl WheeledParams {
    /// Checks every parameter; the message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        use limits::*;
        within("physics_step", self.physics_step, PHYSICS_STEP)?;
        within("mu", self.mu, MU)?;
        within("slip", self.slip, SLIP)?;
        within("motor_torque", self.motor_torque, MOTOR_TORQUE)?;
        within("max_wheel_speed", self.max_wheel_speed, MAX_WHEEL_SPEED)?;
        within("motor_factor", self.motor_factor, MOTOR_FACTOR)?;
        within(
            "contact_frequency",
            self.contact_frequency,
            CONTACT_FREQUENCY,
        )?;
        within(
            "contact_damping_ratio",
            self.contact_damping_ratio,
            CONTACT_DAMPING_RATIO,
        )?;
        if !(1..=64).contains(&self.solver_substeps) {
            return Err(format!(
                "parameter solver_substeps must be in 1..64, got {}",
                self.solver_substeps
            ));
        }
        if !(1..=64).contains(&self.pgs_iterations) {
            return Err(format!(
                "parameter pgs_iterations must be in 1..64, got {}",
                self.pgs_iterations
            ));
        }
        within("arena_size", self.arena_size, ARENA_SIZE)?;
        within("goal_square", self.goal_square, GOAL_SQUARE)?;
        if self.goal_square >= self.arena_size {
            return Err(format!(
                "parameter goal_square ({}) must be smaller than arena_size ({})",
                self.goal_square, self.arena_size
            ));
        }
        within("goal_radius", self.goal_radius, GOAL_RADIUS)?;
        within("goal_timeout", self.goal_timeout, GOAL_TIMEOUT)?;
        within("obstacle_size", self.obstacle_size, OBSTACLE_SIZE)?;
        if self.obstacle_size > self.arena_size / 4.0 {
            return Err(format!(
                "parameter obstacle_size ({}) must be at most arena_size / 4 ({})",
                self.obstacle_size,
                self.arena_size / 4.0
            ));
        }
        within("obstacle_offset", self.obstacle_offset, OBSTACLE_OFFSET)?;
        let reach =
            (self.goal_square / 2.0 - self.obstacle_offset).abs() + self.obstacle_size / 2.0;
        if reach >= self.arena_size / 2.0 {
            return Err(format!(
                "parameter obstacle_offset ({}) puts the obstacles outside the arena",
                self.obstacle_offset
            ));
        }
        if self.defect_wheel > WHEELS as u32 {
            return Err(format!(
                "parameter defect_wheel must be in 0..4, got {}",
                self.defect_wheel
            ));
        }
        within("noise", self.noise, NOISE)?;
        let half = self.arena_size / 2.0 - 0.5;
        for (name, v) in [("start_x", self.start_x), ("start_y", self.start_y)] {
            if !v.is_finite() || v.abs() > half {
                return Err(format!(
                    "parameter {name} must lie inside the arena (|{name}| <= {half}), got {v}"
                ));
            }
        }
        if !self.start_heading.is_finite() {
            return Err("parameter start_heading must be finite".into());
        }
        Ok(())
    }

    /// Goal `i` (0..3) in planar coordinates: corners of the goal square, counter-clockwise from
    /// the upper right (+x, +y).
    pub fn goal(&self, i: usize) -> [f64; 2] {
        let s = self.goal_square / 2.0;
        [[s, s], [-s, s], [-s, -s], [s, -s]][i % 4]
    }

    /// Centre of obstacle `i`: the midpoint of the side from goal `i` to goal `i+1`, moved
    /// `obstacle_offset` towards the arena centre.
    pub fn obstacle_centre(&self, i: usize) -> [f64; 2] {
        let (a, b) = (self.goal(i), self.goal(i + 1));
        let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let k = 1.0 - self.obstacle_offset / (self.goal_square / 2.0);
        [m[0] * k, m[1] * k]
    }
}
