//! The hand's parameters: what `HandSim::new` is built from and what the FMU declares, with
//! the rules a range alone cannot say.

use serde::{Deserialize, Serialize};

use crate::param_range::check_range;

/// Parameters of the hand and its environment (the FMU parameters of the same names).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HandParams {
    /// Internal physics step (s).
    pub physics_step: f64,
    /// Colored sensor noise amplitude σ (SPEC 4.3).
    pub noise: f64,
    /// Seed of all randomness (sensor noise, drop offsets).
    pub seed: i64,
    /// Joint range (deg), 0 = straight.
    pub joint_range_deg: f64,
    /// Position servo gain: target joint velocity = gain · (target − angle) (1/s).
    pub servo_gain: f64,
    /// Largest joint velocity the servo commands (rad/s).
    pub servo_max_speed: f64,
    /// Torque limit of each joint motor (N·m).
    pub servo_torque: f64,
    /// Density of the finger segments (a proximal segment of 0.7 weighs 0.03 at 0.25). Light
    /// enough that the torque-limited servos reach their targets within 0.5 s (SPEC 9.3);
    /// at density 1 the proximal joints overshoot by up to 0.4 of the range and need 1 s.
    pub segment_density: f64,
    /// rapier solver substeps per physics step (`num_solver_iterations`). One holds the servo
    /// targets to within 0.05 of the normalized range against gravity at ~50 µs per step.
    pub solver_substeps: i32,
    /// Drops begin at this time (s); the experiments use it as the settle time.
    pub drop_start: f64,
    /// Whether objects are dropped at all.
    pub drops_enabled: bool,
    /// Time the hand must have been empty before the next drop (s).
    pub drop_delay: f64,
    /// Number of drops in a trial (one simulation run).
    pub objects_per_trial: i32,
    /// A ball is removed this long after its drop (s).
    pub hold_time: f64,
    /// A ball counts as placed only if it comes to rest on the palm within this time of its drop (s).
    pub place_window: f64,
    /// Radius of the dropped sphere.
    pub ball_radius: f64,
    /// Mass of the dropped sphere.
    pub ball_mass: f64,
    /// Height of the ball's centre above the palm's top face at the drop.
    pub drop_height: f64,
    /// Largest horizontal offset (x and z, uniform) of the drop from the palm's centre.
    pub drop_offset: f64,
}

impl Default for HandParams {
    fn default() -> Self {
        HandParams {
            physics_step: 0.01,
            noise: 0.05,
            seed: 0,
            joint_range_deg: 72.0,
            servo_gain: 20.0,
            servo_max_speed: 5.0,
            servo_torque: 5.0,
            solver_substeps: 1,
            segment_density: 0.25,
            drop_start: 300.0,
            drops_enabled: true,
            drop_delay: 3.0,
            objects_per_trial: 10,
            hold_time: 10.0,
            place_window: 5.0,
            ball_radius: 0.5,
            ball_mass: 0.3,
            drop_height: 2.5,
            drop_offset: 0.2,
        }
    }
}

fn check(ok: bool, name: &str, value: impl std::fmt::Display, rule: &str) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("parameter {name} = {value} is invalid: {rule}"))
    }
}

/// Allowed ranges (inclusive) of the bounded parameters: the modelDescription's min/max and
/// [`HandParams::validate`] use these. The upper bounds keep the f32 physics finite and a
/// step's cost bounded (as the wheeled robot's `limits`).
pub mod limits {
    pub const PHYSICS_STEP: (f64, f64) = (1e-4, 0.1);
    pub const NOISE: (f64, f64) = (0.0, 10.0);
    /// Degrees; 0 itself is excluded.
    pub const JOINT_RANGE: (f64, f64) = (0.0, 180.0);
    /// 0 itself is excluded.
    pub const SERVO_GAIN: (f64, f64) = (0.0, 1e4);
    /// rad/s; 0 itself is excluded.
    pub const SERVO_MAX_SPEED: (f64, f64) = (0.0, 1e3);
    /// N·m; 0 itself is excluded.
    pub const SERVO_TORQUE: (f64, f64) = (0.0, 1e4);
    pub const SEGMENT_DENSITY: (f64, f64) = (1e-3, 1e3);
    pub const SOLVER_SUBSTEPS: (i32, i32) = (1, 16);
    /// Seconds, also for `drop_start`, `hold_time` (0 excluded) and `place_window` (0 excluded).
    pub const TIMES: (f64, f64) = (0.0, 1e9);
    pub const OBJECTS_PER_TRIAL: (i32, i32) = (0, 1_000_000);
    /// 0 itself is excluded; at most the palm's half width.
    pub const BALL_RADIUS: (f64, f64) = (0.0, 0.9);
    pub const BALL_MASS: (f64, f64) = (1e-6, 1e3);
    /// Also at least `ball_radius` (the ball starts above the palm).
    pub const DROP_HEIGHT: (f64, f64) = (0.0, 1e3);
    /// Over the palm.
    pub const DROP_OFFSET: (f64, f64) = (0.0, 0.9);
}

impl HandParams {
    /// Checks every parameter against [`limits`]; the error names the first bad one.
    pub fn validate(&self) -> Result<(), String> {
        use limits::*;
        let p = self;
        check_range("physics_step", p.physics_step, PHYSICS_STEP, false, " s")?;
        check_range("joint_range", p.joint_range_deg, JOINT_RANGE, true, " deg")?;
        check_range("servo_gain", p.servo_gain, SERVO_GAIN, true, "")?;
        check_range(
            "servo_max_speed",
            p.servo_max_speed,
            SERVO_MAX_SPEED,
            true,
            " rad/s",
        )?;
        check_range("servo_torque", p.servo_torque, SERVO_TORQUE, true, " N.m")?;
        check_range(
            "segment_density",
            p.segment_density,
            SEGMENT_DENSITY,
            false,
            "",
        )?;
        check(
            (SOLVER_SUBSTEPS.0..=SOLVER_SUBSTEPS.1).contains(&p.solver_substeps),
            "solver_substeps",
            p.solver_substeps,
            &format!("must be in {}..={}", SOLVER_SUBSTEPS.0, SOLVER_SUBSTEPS.1),
        )?;
        self.validate_tunable()?;
        check_range("drop_delay", p.drop_delay, TIMES, false, " s")?;
        check(
            (OBJECTS_PER_TRIAL.0..=OBJECTS_PER_TRIAL.1).contains(&p.objects_per_trial),
            "objects_per_trial",
            p.objects_per_trial,
            &format!(
                "must be in {}..={}",
                OBJECTS_PER_TRIAL.0, OBJECTS_PER_TRIAL.1
            ),
        )?;
        check_range("hold_time", p.hold_time, TIMES, true, " s")?;
        check_range("place_window", p.place_window, TIMES, true, " s")?;
        check_range(
            "ball_radius",
            p.ball_radius,
            BALL_RADIUS,
            true,
            " (the palm's half width)",
        )?;
        check_range("ball_mass", p.ball_mass, BALL_MASS, false, "")?;
        check_range("drop_height", p.drop_height, DROP_HEIGHT, false, "")?;
        check(
            p.drop_height >= p.ball_radius,
            "drop_height",
            p.drop_height,
            "must be >= ball_radius (the ball starts above the palm)",
        )?;
        check_range(
            "drop_offset",
            p.drop_offset,
            DROP_OFFSET,
            false,
            " (over the palm)",
        )?;
        Ok(())
    }

    /// Checks the parameters that may change during a run (`noise`, `drop_start`).
    pub fn validate_tunable(&self) -> Result<(), String> {
        check_range("noise", self.noise, limits::NOISE, false, "")?;
        check_range("drop_start", self.drop_start, limits::TIMES, false, " s")
    }

    pub(super) fn joint_range(&self) -> f64 {
        self.joint_range_deg.to_radians()
    }
}
