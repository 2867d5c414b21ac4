//! The FMI face of the wheeled robot: the `WheeledRobot` variable table and its [`Model`]
//! hooks over [`WheeledSim`].

use std::sync::OnceLock;

use super::{limits, DefectMode, WheeledParams, WheeledSim, WHEELS};
use crate::world::adopt_rebuilt;
use fmi2::model::{
    indexed, BoolVar, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar,
    SpecBuilder, StrVar, Values,
};
use serde::{Deserialize, Serialize};

/// Typed handles of every variable, built with the spec.
pub struct Vars {
    pub motor: [RealVar; WHEELS],
    pub wheel_velocity: [RealVar; WHEELS],
    pub goal_angle: RealVar,
    pub x: RealVar,
    pub y: RealVar,
    pub heading: RealVar,
    pub speed: RealVar,
    pub forward_speed: RealVar,
    pub yaw_rate: RealVar,
    pub wheel_load: [RealVar; WHEELS],
    pub goal_index: IntVar,
    pub goals_reached: IntVar,
    pub collision: BoolVar,
    // Parameters.
    pub physics_step: RealVar,
    pub mu: RealVar,
    pub slip: RealVar,
    pub motor_torque: RealVar,
    pub max_wheel_speed: RealVar,
    pub motor_factor: RealVar,
    pub contact_frequency: RealVar,
    pub contact_damping_ratio: RealVar,
    pub arena_size: RealVar,
    pub goal_square: RealVar,
    pub goal_radius: RealVar,
    pub goal_timeout: RealVar,
    pub obstacle_size: RealVar,
    pub noise: RealVar,
    pub start_x: RealVar,
    pub start_y: RealVar,
    pub start_heading: RealVar,
    pub seed: IntVar,
    pub defect_wheel: IntVar,
    pub solver_substeps: IntVar,
    pub pgs_iterations: IntVar,
    pub obstacles: BoolVar,
    pub defect_mode: StrVar,
    pub obstacle_offset: RealVar,
}

fn build() -> (ModelSpec, Vars) {
    use Causality::{Input, Output, Parameter};
    let d = WheeledParams::default();
    let mut b = SpecBuilder::new(
        "WheeledRobot",
        "LpzRobots' Nimm4 four-wheeled robot in a 32 x 32 walled arena with four goals (rapier3d)",
    );
    b.default_experiment(0.0, 600.0, 0.1);
    let names = indexed("motor", WHEELS);
    let motor = [0, 1, 2, 3].map(|i| {
        b.real(
            &names[i],
            Input,
            "wheel command in [-1, 1] (saturated); FL, FR, RL, RR",
        )
        .real_start(0.0)
    });
    let names = indexed("wheel_velocity", WHEELS);
    let wheel_velocity = [0, 1, 2, 3].map(|i| {
        b.real(
            &names[i],
            Output,
            "wheel angular velocity relative to the body / max_wheel_speed, plus colored noise",
        )
        .real()
    });
    let goal_angle = b
        .real(
            "goal_angle",
            Output,
            "angle from the forward direction to the active goal, positive = goal on the right",
        )
        .unit("deg")
        // The pose at the start time is the start pose (FMI 2.0 section 2.2.8).
        .calculated_from(&["start_x", "start_y", "start_heading", "goal_square"])
        .real();
    let x = b
        .real("x", Output, "body centre x")
        .calculated_from(&["start_x"])
        .real();
    let y = b
        .real("y", Output, "body centre y (x, y, up right-handed)")
        .calculated_from(&["start_y"])
        .real();
    let heading = b
        .real(
            "heading",
            Output,
            "forward direction, counter-clockwise from +x",
        )
        .unit("deg")
        .calculated_from(&["start_heading"])
        .real();
    let speed = b
        .real("speed", Output, "planar speed of the body centre")
        .real();
    let forward_speed = b
        .real(
            "forward_speed",
            Output,
            "planar velocity along the heading (negative when reversing)",
        )
        .real();
    let yaw_rate = b
        .real(
            "yaw_rate",
            Output,
            "rate of heading, positive = turning left",
        )
        .unit("deg/s")
        .real();
    let names = indexed("wheel_load", WHEELS);
    let wheel_load = [0, 1, 2, 3].map(|i| {
        b.real(&names[i], Output, "normal force of the wheel on the ground")
            .unit("N")
            .real()
    });

    let physics_step = b
        .real(
            "physics_step",
            Parameter,
            "internal physics step; h must be a whole multiple",
        )
        .unit("s")
        .range(limits::PHYSICS_STEP.0, limits::PHYSICS_STEP.1)
        .real_start(d.physics_step);
    let mu = b
        .real(
            "mu",
            Parameter,
            "wheel-ground friction coefficient (tangential force cap mu*N per axis)",
        )
        .range(limits::MU.0, limits::MU.1)
        .real_start(d.mu);
    let slip = b
        .real(
            "slip",
            Parameter,
            "force-dependent slip of the tyres (m/s per N)",
        )
        .range(limits::SLIP.0, limits::SLIP.1)
        .real_start(d.slip);
    let motor_torque = b
        .real("motor_torque", Parameter, "wheel servo torque limit")
        .unit("N.m")
        .range(limits::MOTOR_TORQUE.0, limits::MOTOR_TORQUE.1)
        .real_start(d.motor_torque);
    let max_wheel_speed = b
        .real(
            "max_wheel_speed",
            Parameter,
            "wheel angular velocity at command 1 and sensor scale",
        )
        .unit("rad/s")
        .range(limits::MAX_WHEEL_SPEED.0, limits::MAX_WHEEL_SPEED.1)
        .real_start(d.max_wheel_speed);
    let motor_factor = b
        .real(
            "motor_factor",
            Parameter,
            "gain of the wheel velocity servos (rapier motor factor)",
        )
        .range(limits::MOTOR_FACTOR.0, limits::MOTOR_FACTOR.1)
        .real_start(d.motor_factor);
    let contact_frequency = b
        .real(
            "contact_frequency",
            Parameter,
            "natural frequency of contacts with fixed bodies (softness)",
        )
        .unit("Hz")
        .range(limits::CONTACT_FREQUENCY.0, limits::CONTACT_FREQUENCY.1)
        .real_start(d.contact_frequency);
    let contact_damping_ratio = b
        .real(
            "contact_damping_ratio",
            Parameter,
            "damping ratio of contacts with fixed bodies",
        )
        .range(
            limits::CONTACT_DAMPING_RATIO.0,
            limits::CONTACT_DAMPING_RATIO.1,
        )
        .real_start(d.contact_damping_ratio);
    let arena_size = b
        .real("arena_size", Parameter, "inner side of the square arena")
        .range(limits::ARENA_SIZE.0, limits::ARENA_SIZE.1)
        .real_start(d.arena_size);
    let goal_square = b
        .real(
            "goal_square",
            Parameter,
            "side of the centred square whose corners are the goals",
        )
        .range(limits::GOAL_SQUARE.0, limits::GOAL_SQUARE.1)
        .real_start(d.goal_square);
    let goal_radius = b
        .real(
            "goal_radius",
            Parameter,
            "a goal is reached within this distance of the body centre",
        )
        .range(limits::GOAL_RADIUS.0, limits::GOAL_RADIUS.1)
        .real_start(d.goal_radius);
    let goal_timeout = b
        .real(
            "goal_timeout",
            Parameter,
            "switch to the next goal after this time without reaching it (0 = never)",
        )
        .unit("s")
        .tunable()
        .range(limits::GOAL_TIMEOUT.0, limits::GOAL_TIMEOUT.1)
        .real_start(d.goal_timeout);
    let obstacle_size = b
        .real(
            "obstacle_size",
            Parameter,
            "side of the square obstacle boxes (height 1)",
        )
        .range(limits::OBSTACLE_SIZE.0, limits::OBSTACLE_SIZE.1)
        .real_start(d.obstacle_size);
    let noise = b
        .real("noise", Parameter, "amplitude of the colored sensor noise")
        .tunable()
        .range(limits::NOISE.0, limits::NOISE.1)
        .real_start(d.noise);
    let start_x = b
        .real("start_x", Parameter, "start position x")
        .real_start(d.start_x);
    let start_y = b
        .real("start_y", Parameter, "start position y")
        .real_start(d.start_y);
    let start_heading = b
        .real(
            "start_heading",
            Parameter,
            "start heading, counter-clockwise from +x",
        )
        .unit("deg")
        .real_start(d.start_heading);
    let seed = b
        .integer("seed", Parameter, "seed of the sensor noise")
        .int_start(d.seed as i32);
    let defect_wheel = b
        .integer("defect_wheel", Parameter, "defective wheel 1..4 (0 = none)")
        .range(0.0, 4.0)
        .tunable()
        .int_start(0);
    let solver_substeps = b
        .integer(
            "solver_substeps",
            Parameter,
            "rapier solver substeps per physics step",
        )
        .range(1.0, 64.0)
        .int_start(d.solver_substeps as i32);
    let pgs_iterations = b
        .integer(
            "pgs_iterations",
            Parameter,
            "rapier internal PGS iterations per substep",
        )
        .range(1.0, 64.0)
        .int_start(d.pgs_iterations as i32);
    let goal_index = b.integer("goal_index", Output, "active goal 0..3").int();
    let goals_reached = b
        .integer(
            "goals_reached",
            Output,
            "goals reached in order (cumulative)",
        )
        .int();
    let obstacles = b
        .boolean(
            "obstacles",
            Parameter,
            "boxes at the midpoints of the goal square's sides",
        )
        .tunable()
        .bool_start(false);
    let collision = b
        .boolean(
            "collision",
            Output,
            "the body or a wheel touched a wall or obstacle during the last step",
        )
        .bool();
    let defect_mode = b
        .string(
            "defect_mode",
            Parameter,
            "reversed_wheel (actuator and sensor reversed) or motor_only",
        )
        .tunable()
        .str_start(d.defect_mode.as_str());
    // Declared last: the earlier variables keep their value references.
    let obstacle_offset = b
        .real(
            "obstacle_offset",
            Parameter,
            "shift of the obstacle boxes from the midpoints of the goal square's sides towards the arena centre (0 = on the straight paths)",
        )
        .range(limits::OBSTACLE_OFFSET.0, limits::OBSTACLE_OFFSET.1)
        .real_start(d.obstacle_offset);
    let vars = Vars {
        motor,
        wheel_velocity,
        goal_angle,
        x,
        y,
        heading,
        speed,
        forward_speed,
        yaw_rate,
        wheel_load,
        goal_index,
        goals_reached,
        collision,
        physics_step,
        mu,
        slip,
        motor_torque,
        max_wheel_speed,
        motor_factor,
        contact_frequency,
        contact_damping_ratio,
        arena_size,
        goal_square,
        goal_radius,
        goal_timeout,
        obstacle_size,
        noise,
        start_x,
        start_y,
        start_heading,
        seed,
        defect_wheel,
        solver_substeps,
        pgs_iterations,
        obstacles,
        defect_mode,
        obstacle_offset,
    };
    (b.finish(), vars)
}

fn built() -> &'static (ModelSpec, Vars) {
    static CELL: OnceLock<(ModelSpec, Vars)> = OnceLock::new();
    CELL.get_or_init(build)
}

/// The typed handles of `WheeledRobot`'s variables.
pub fn vars() -> &'static Vars {
    &built().1
}

/// The `WheeledRobot` FMU: a [`WheeledSim`] built at initialization from the parameters.
#[derive(Clone, Serialize, Deserialize)]
pub struct WheeledRobot {
    sim: Option<WheeledSim>,
}

impl WheeledRobot {
    /// The simulation (None before initialization).
    pub fn sim(&self) -> Option<&WheeledSim> {
        self.sim.as_ref()
    }

    /// Reads the parameters from `values`.
    pub fn params_from(values: &Values) -> Result<WheeledParams, ModelError> {
        let v = vars();
        let int = |var: IntVar, name: &str, lo: i32, hi: i32| -> Result<u32, ModelError> {
            let x = values.int(var);
            if x < lo || x > hi {
                Err(ModelError::error(format!(
                    "parameter {name} must be in {lo}..{hi}, got {x}"
                )))
            } else {
                Ok(x as u32)
            }
        };
        let mode = values.str(v.defect_mode);
        let defect_mode = DefectMode::parse(mode).ok_or_else(|| {
            ModelError::error(format!(
                "parameter defect_mode must be reversed_wheel or motor_only, got {mode:?}"
            ))
        })?;
        Ok(WheeledParams {
            physics_step: values.real(v.physics_step),
            mu: values.real(v.mu),
            slip: values.real(v.slip),
            motor_torque: values.real(v.motor_torque),
            max_wheel_speed: values.real(v.max_wheel_speed),
            motor_factor: values.real(v.motor_factor),
            contact_frequency: values.real(v.contact_frequency),
            contact_damping_ratio: values.real(v.contact_damping_ratio),
            solver_substeps: int(v.solver_substeps, "solver_substeps", 1, 64)?,
            pgs_iterations: int(v.pgs_iterations, "pgs_iterations", 1, 64)?,
            arena_size: values.real(v.arena_size),
            goal_square: values.real(v.goal_square),
            goal_radius: values.real(v.goal_radius),
            goal_timeout: values.real(v.goal_timeout),
            obstacles: values.bool(v.obstacles),
            obstacle_size: values.real(v.obstacle_size),
            obstacle_offset: values.real(v.obstacle_offset),
            defect_wheel: int(v.defect_wheel, "defect_wheel", 0, 4)?,
            defect_mode,
            noise: values.real(v.noise),
            // The Integer seed's bit pattern, so negative seeds are distinct seeds too.
            seed: values.int(v.seed) as u32 as u64,
            start_x: values.real(v.start_x),
            start_y: values.real(v.start_y),
            start_heading: values.real(v.start_heading),
        })
    }

    fn write_outputs(sim: &WheeledSim, values: &mut Values) {
        let v = vars();
        let o = sim.outputs();
        for i in 0..WHEELS {
            values.set_real(v.wheel_velocity[i], o.wheel_velocity[i]);
            values.set_real(v.wheel_load[i], o.wheel_load[i]);
        }
        values.set_real(v.goal_angle, o.goal_angle);
        values.set_real(v.x, o.x);
        values.set_real(v.y, o.y);
        values.set_real(v.heading, o.heading);
        values.set_real(v.speed, o.speed);
        values.set_real(v.forward_speed, o.forward_speed);
        values.set_real(v.yaw_rate, o.yaw_rate);
        values.set_int(v.goal_index, o.goal_index);
        values.set_int(v.goals_reached, o.goals_reached);
        values.set_bool(v.collision, o.collision);
    }
}

impl Model for WheeledRobot {
    fn spec() -> &'static ModelSpec {
        &built().0
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.sim.as_ref().map_or(Ok(()), WheeledSim::check_restored)
    }

    fn adopt_foreign(&mut self, _values: &Values) -> Result<Option<String>, String> {
        adopt_rebuilt(self.sim.as_mut().map(WheeledSim::rebuild_world))
    }

    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        // The world depends on parameters the master may still set: built in initialize.
        Ok(WheeledRobot { sim: None })
    }

    fn initialize(
        &mut self,
        _start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let params = Self::params_from(values)?;
        let mut sim = WheeledSim::new(params).map_err(ModelError::error)?;
        let v = vars();
        sim.set_motors(v.motor.map(|m| values.real(m)))
            .map_err(ModelError::error)?;
        Self::write_outputs(&sim, values);
        self.sim = Some(sim);
        Ok(())
    }

    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = vars();
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("do_step before initialization"))?;
        // Tunable parameters: applied to the world before the step.
        let p = Self::params_from(values)?;
        sim.set_obstacles(p.obstacles);
        sim.set_defect(p.defect_wheel, p.defect_mode)
            .map_err(ModelError::error)?;
        sim.set_goal_timeout(p.goal_timeout)
            .map_err(ModelError::error)?;
        sim.set_noise(p.noise).map_err(ModelError::error)?;
        sim.set_motors(v.motor.map(|m| values.real(m)))
            .map_err(ModelError::error)?;
        sim.step(h).map_err(ModelError::error)?;
        Self::write_outputs(sim, values);
        Ok(())
    }
}
