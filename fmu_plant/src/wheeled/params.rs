//! The wheeled robot's parameters: what [`super::WheeledSim::new`] is built from and, field by
//! field, what the `WheeledRobot` FMU declares (start value, range, unit, description), with
//! the rules between parameters that a range alone cannot say.
//!
//! The upper bounds keep the f32 physics finite and the cost of a step bounded (a 1e20 m
//! arena, from a forged state, made parry's EPA panic; a 1e-300 s physics step would never
//! finish a communication step).

use serde::{Deserialize, Serialize};

use super::{BODY_LENGTH, BODY_RADIUS, WHEELS, WHEEL_OFFSETS, WHEEL_RADIUS};

/// How a defective wheel is broken (docs/design.md §5.4): the String parameter `defect_mode`,
/// one value per variant (snake_case of its name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, fmi2::StringEnum)]
pub enum DefectMode {
    /// The wheel is mounted reversed: its joint axis is flipped, so actuator and rotation sensor
    /// both see the opposite sense (the paper's setup).
    ReversedWheel,
    /// Only the command's sign flips; the sensor measures the true rotation.
    MotorOnly,
}

/// Number of goals (the corners of the goal square).
pub const GOALS: usize = 4;
/// Number of obstacle boxes (one per side of the goal square).
pub const OBSTACLES: usize = 4;

/// What the parameters put into the arena, and the robot's geometry, for a master to read after
/// initialization (the experiments draw the goals, boxes and robot and pick the defective wheel
/// from these, so that no copy of [`WheeledParams::goal`], [`WheeledParams::obstacle_centre`]
/// or the body's constants exists outside the plant): the FMU's calculated parameters,
/// computed by [`WheeledParams::arena`].
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "calculated_parameter")]
pub struct WheeledArena {
    /// number of wheels (FL, FR, RL, RR; defect_wheel counts from 1)
    #[fmi(calculated_from = [])]
    pub wheels: i32,
    /// goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise
    /// from +x, +y)
    #[fmi(calculated_from = ["goal_square"])]
    pub goal_x: [f64; GOALS],
    /// goal centre y
    #[fmi(calculated_from = ["goal_square"])]
    pub goal_y: [f64; GOALS],
    /// obstacle box centre x (box i between goals i and i+1; present while obstacles is true)
    #[fmi(calculated_from = ["goal_square", "obstacle_offset"])]
    pub obstacle_x: [f64; OBSTACLES],
    /// obstacle box centre y
    #[fmi(calculated_from = ["goal_square", "obstacle_offset"])]
    pub obstacle_y: [f64; OBSTACLES],
    /// obstacle box side along x
    #[fmi(calculated_from = ["obstacle_size"])]
    pub obstacle_size_x: [f64; OBSTACLES],
    /// obstacle box side along y
    #[fmi(calculated_from = ["obstacle_size"])]
    pub obstacle_size_y: [f64; OBSTACLES],
    /// length of the robot's body (a capsule along its heading), end to end
    #[fmi(calculated_from = [])]
    pub body_length: f64,
    /// width of the robot's body
    #[fmi(calculated_from = [])]
    pub body_width: f64,
    /// height of the robot's body (its centre is at z)
    #[fmi(calculated_from = [])]
    pub body_height: f64,
    /// radius of the (spherical) wheels
    #[fmi(calculated_from = [])]
    pub wheel_radius: f64,
    /// wheel centre along the heading from the body centre (FL, FR, RL, RR)
    #[fmi(calculated_from = [])]
    pub wheel_x: [f64; WHEELS],
    /// wheel centre to the robot's left of the body centre
    #[fmi(calculated_from = [])]
    pub wheel_y: [f64; WHEELS],
    /// wheel centre above the body centre
    #[fmi(calculated_from = [])]
    pub wheel_z: [f64; WHEELS],
}

/// All parameters of the wheeled plant; `Default` gives the FMU's start values. Planar
/// coordinates and headings as in the [module docs](super).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct WheeledParams {
    /// internal physics step; h must be a whole multiple
    #[fmi(start = 0.01, unit = "s", min = 1e-4, max = 0.1)]
    pub physics_step: f64,
    /// wheel-ground friction coefficient (tangential force cap mu*N per axis)
    #[fmi(start = 2.4, min = 0.0, max = 100.0)]
    pub mu: f64,
    /// force-dependent slip of the tyres (m/s per N)
    // The tyre is viscous with damping 1/slip.
    #[fmi(start = 0.01, min = 1e-6, max = 10.0)]
    pub slip: f64,
    /// wheel servo torque limit
    #[fmi(start = 3.0, unit = "N.m", min = 0.0, max = 1e4)]
    pub motor_torque: f64,
    /// wheel angular velocity at command 1 and sensor scale
    #[fmi(start = 15.0, unit = "rad/s", min = 1e-3, max = 1e3)]
    pub max_wheel_speed: f64,
    /// gain of the wheel velocity servos (rapier motor factor)
    #[fmi(start = 1.0e4, min = 1e-6, max = 1e6)]
    pub motor_factor: f64,
    /// natural frequency of contacts with fixed bodies (softness)
    #[fmi(start = 10.0, unit = "Hz", min = 1e-3, max = 1e4)]
    pub contact_frequency: f64,
    /// damping ratio of contacts with fixed bodies
    #[fmi(start = 10.0, min = 0.0, max = 1e3)]
    pub contact_damping_ratio: f64,
    /// rapier solver substeps per physics step
    #[fmi(start = 4, min = 1, max = 64)]
    pub solver_substeps: u32,
    /// rapier internal PGS iterations per substep
    #[fmi(start = 2, min = 1, max = 64)]
    pub pgs_iterations: u32,
    /// inner side of the square arena (larger than goal_square and at least 4 obstacle_size;
    /// the obstacles must fit, see obstacle_offset)
    #[fmi(start = 32.0, min = 2.0, max = 1e3)]
    pub arena_size: f64,
    /// side of the centred square whose corners are the goals (smaller than arena_size; the
    /// obstacles must fit, see obstacle_offset)
    #[fmi(start = 16.0, min = 0.1, max = 1e3)]
    pub goal_square: f64,
    /// a goal is reached within this distance of the body centre
    #[fmi(start = 1.0, min = 1e-3, max = 1e3)]
    pub goal_radius: f64,
    /// switch to the next goal after this time without reaching it (0 = never)
    #[fmi(start = 0.0, unit = "s", min = 0.0, max = 1e9, tunable)]
    pub goal_timeout: f64,
    /// boxes at the midpoints of the goal square's sides
    #[fmi(start = false, tunable)]
    pub obstacles: bool,
    /// side of the square obstacle boxes (height 1; at most arena_size / 4, and the obstacles
    /// must fit, see obstacle_offset)
    #[fmi(start = 2.0, min = 0.01, max = 1e3)]
    pub obstacle_size: f64,
    /// shift of the obstacle boxes from the midpoints of the goal square's sides towards the
    /// arena centre (0 = on the straight paths, negative towards the walls); the boxes must fit:
    /// |goal_square / 2 - obstacle_offset| + obstacle_size / 2 < arena_size / 2
    #[fmi(start = 0.0, min = -1e3, max = 1e3)]
    pub obstacle_offset: f64,
    /// defective wheel 1..4 (0 = none)
    #[fmi(start = 0, min = 0, max = WHEELS, tunable)]
    pub defect_wheel: u32,
    /// how the defective wheel is broken (reversed_wheel: actuator and sensor reversed;
    /// motor_only: the command only)
    #[fmi(start = DefectMode::ReversedWheel, tunable)]
    pub defect_mode: DefectMode,
    /// amplitude of the colored sensor noise
    #[fmi(start = 0.05, min = 0.0, max = 10.0, tunable)]
    pub noise: f64,
    /// seed of the sensor noise
    // Used as the bit pattern of the Integer ([`WheeledParams::noise_seed`]), so that negative
    // seeds are distinct seeds too.
    #[fmi(start = 1)]
    pub seed: i32,
    /// start position x
    // Also inside the arena (see `validate`).
    #[fmi(start = 0.0)]
    pub start_x: f64,
    /// start position y
    #[fmi(start = 0.0)]
    pub start_y: f64,
    /// start heading, counter-clockwise from +x
    #[fmi(start = 0.0, unit = "deg")]
    pub start_heading: f64,
}

impl WheeledParams {
    /// Checks every parameter: the declared ranges, then the rules between parameters; the
    /// message names the offending one.
    pub fn validate(&self) -> Result<(), String> {
        self.check().map_err(|e| format!("parameter {e}"))?;
        if self.goal_square >= self.arena_size {
            return Err(format!(
                "parameter goal_square ({}) must be smaller than arena_size ({})",
                self.goal_square, self.arena_size
            ));
        }
        if self.obstacle_size > self.arena_size / 4.0 {
            return Err(format!(
                "parameter obstacle_size ({}) must be at most arena_size / 4 ({})",
                self.obstacle_size,
                self.arena_size / 4.0
            ));
        }
        let reach =
            (self.goal_square / 2.0 - self.obstacle_offset).abs() + self.obstacle_size / 2.0;
        if reach >= self.arena_size / 2.0 {
            return Err(format!(
                "parameter obstacle_offset ({}) puts the obstacles outside the arena: \
                 |goal_square / 2 - obstacle_offset| + obstacle_size / 2 = {reach} must be below \
                 arena_size / 2 = {} (goal_square {}, obstacle_size {}, arena_size {})",
                self.obstacle_offset,
                self.arena_size / 2.0,
                self.goal_square,
                self.obstacle_size,
                self.arena_size
            ));
        }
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

    /// The seed of the noise generator: the Integer `seed`'s bit pattern.
    pub fn noise_seed(&self) -> u64 {
        self.seed as u32 as u64
    }

    /// What these parameters put into the arena, as the calculated parameters of the FMU.
    pub fn arena(&self) -> WheeledArena {
        let goals: [[f64; 2]; GOALS] = std::array::from_fn(|i| self.goal(i));
        let boxes: [[f64; 2]; OBSTACLES] = std::array::from_fn(|i| self.obstacle_centre(i));
        WheeledArena {
            wheels: WHEELS as i32,
            goal_x: goals.map(|g| g[0]),
            goal_y: goals.map(|g| g[1]),
            obstacle_x: boxes.map(|c| c[0]),
            obstacle_y: boxes.map(|c| c[1]),
            obstacle_size_x: [self.obstacle_size; OBSTACLES],
            obstacle_size_y: [self.obstacle_size; OBSTACLES],
            body_length: (BODY_LENGTH + 2.0 * BODY_RADIUS) as f64,
            body_width: 2.0 * BODY_RADIUS as f64,
            body_height: 2.0 * BODY_RADIUS as f64,
            wheel_radius: WHEEL_RADIUS as f64,
            // Body frame X forward, Y up, Z right: the robot's left is −Z.
            wheel_x: WHEEL_OFFSETS.map(|o| o[0] as f64),
            wheel_y: WHEEL_OFFSETS.map(|o| -o[2] as f64),
            wheel_z: WHEEL_OFFSETS.map(|o| o[1] as f64),
        }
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
