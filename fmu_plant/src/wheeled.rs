//! The four-wheeled robot (LpzRobots' Nimm4) as a plain (FMI-free) simulation: the robot in a
//! walled arena with four goals, on rapier3d with the wheel–ground model of docs/design.md §5.5.
//! [`WheeledSim`] is what tests and benches use without FMI; `crate::wheeled_fmi` is its FMI
//! face (the `WheeledRobot` FMU).
//!
//! World frame: rapier's Y is up, the arena lies in the X–Z plane. The planar coordinates reported
//! as `x`, `y` are `x = X`, `y = −Z`, so `(x, y, up)` is right-handed and headings are counter-
//! clockwise from +x seen from above (a left turn has a positive yaw rate).

// Per-wheel parallel arrays read clearer indexed.
#![allow(clippy::needless_range_loop)]

mod params;

pub use params::{
    DefectMode, WheeledArena, WheeledArenaVars, WheeledParams, WheeledParamsVars, GOALS, OBSTACLES,
};

use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

use crate::noise::ColoredNoise;
use crate::world::World;

/// Number of wheels, ordered front-left, front-right, rear-left, rear-right.
pub const WHEELS: usize = 4;
/// Capsule body radius (Nimm4 at size 1).
pub const BODY_RADIUS: f32 = 0.25;
/// Capsule cylinder length.
pub const BODY_LENGTH: f32 = 0.4;
/// Body mass.
pub const BODY_MASS: f32 = 8.0;
/// Height of the body centre above ground at rest.
pub const BODY_HEIGHT: f32 = 0.3;
/// Wheel (sphere) radius.
pub const WHEEL_RADIUS: f32 = 1.0 / 6.0;
/// Wheel mass.
pub const WHEEL_MASS: f32 = 1.0;
/// Wheel centres in the body frame (X forward, Y up, Z right, i.e. −Z is the robot's left).
pub const WHEEL_OFFSETS: [[f32; 3]; WHEELS] = [
    [0.2, -0.133, -0.30],
    [0.2, -0.133, 0.30],
    [-0.2, -0.133, -0.30],
    [-0.2, -0.133, 0.30],
];
/// Axle in the body frame about which a positive rotation rolls the wheel forward (+X).
const AXLE: Vector = Vector::new(0.0, 0.0, -1.0);
const GRAVITY: f32 = 9.81;
/// Wall height (the capsule's top is at 0.55).
const WALL_HEIGHT: f32 = 1.0;
const WALL_THICKNESS: f32 = 0.5;
/// Obstacle box height.
const OBSTACLE_HEIGHT: f32 = 1.0;
/// Contact points closer than this count as touching for `collision` (the speculative margin
/// is 0.02; a resting contact sits at about −0.005).
const TOUCH_DISTANCE: f32 = 0.005;

/// What the plant reports after a step; the fields not skipped are the FMU's outputs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct WheeledOutputs {
    /// wheel angular velocity relative to the body / max_wheel_speed, plus colored noise
    // About the wheel's (possibly reversed) axle.
    pub wheel_velocity: [f64; WHEELS],
    /// The same without noise.
    #[fmi(skip)]
    pub wheel_velocity_true: [f64; WHEELS],
    /// angle from the forward direction to the active goal, positive = goal on the right
    // In (−180, 180]. The pose at the start time is the start pose (FMI 2.0 section 2.2.8).
    #[fmi(
        unit = "deg",
        calculated_from = ["start_x", "start_y", "start_heading", "goal_square"]
    )]
    pub goal_angle: f64,
    /// body centre x
    #[fmi(calculated_from = ["start_x"])]
    pub x: f64,
    /// body centre y (x, y, up right-handed)
    #[fmi(calculated_from = ["start_y"])]
    pub y: f64,
    /// forward direction, counter-clockwise from +x
    // In (−180, 180].
    #[fmi(unit = "deg", calculated_from = ["start_heading"])]
    pub heading: f64,
    /// planar speed of the body centre
    pub speed: f64,
    /// planar velocity along the heading (negative when reversing)
    pub forward_speed: f64,
    /// rate of heading, positive = turning left
    #[fmi(unit = "deg/s")]
    pub yaw_rate: f64,
    /// active goal 0..3
    pub goal_index: i32,
    /// goals reached in order (cumulative)
    pub goals_reached: i32,
    /// the body or a wheel touched a wall or obstacle during the last step
    pub collision: bool,
    /// normal force of the wheel on the ground
    #[fmi(unit = "N")]
    pub wheel_load: [f64; WHEELS],
    /// body centre height above the ground
    #[fmi(calculated_from = [])]
    pub z: f64,
    /// body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)
    // The pose a replay draws, with x, y, z and wheel_angle.
    #[fmi(calculated_from = ["start_heading"])]
    pub orientation: [f64; 4],
    /// rotation of the wheel relative to the body about its axle, positive rolling forward as
    /// built (a reversed wheel turns backwards for a positive command)
    // In (−180, 180].
    #[fmi(unit = "deg")]
    pub wheel_angle: [f64; WHEELS],
    /// Vertical component of the body's up axis (1 = upright).
    #[fmi(skip)]
    pub uprightness: f64,
}

/// Handles into the rapier sets.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Handles {
    body: RigidBodyHandle,
    body_collider: ColliderHandle,
    wheels: [RigidBodyHandle; WHEELS],
    wheel_colliders: [ColliderHandle; WHEELS],
    wheel_joints: [ImpulseJointHandle; WHEELS],
    ground_joints: [ImpulseJointHandle; WHEELS],
    ground_collider: ColliderHandle,
    /// Walls then obstacles: the colliders that count for `collision`.
    walls: [ColliderHandle; 4],
    obstacles: [ColliderHandle; 4],
}

/// The wheeled-robot simulation, usable without FMI. `Clone` and serde give a snapshot that
/// continues bit-identically.
#[derive(Clone, Serialize, Deserialize)]
pub struct WheeledSim {
    params: WheeledParams,
    phys: World,
    h: Handles,
    /// Commands held over a communication step, saturated to [−1, 1].
    motors: [f64; WHEELS],
    /// Wheel axle in the body frame as mounted (flipped for a reversed wheel).
    axles: [Vector; WHEELS],
    /// Command sign (−1 for the `motor_only` defect).
    command_sign: [f32; WHEELS],
    /// Normal force per wheel from the last physics step (N).
    loads: [f32; WHEELS],
    applied_defect: (u32, DefectMode),
    applied_obstacles: bool,
    time: f64,
    physics_steps: u64,
    goal_index: usize,
    goals_reached: i32,
    goal_since: f64,
    collision: bool,
    noise: ColoredNoise,
    outputs: WheeledOutputs,
}

fn planar(v: Vector) -> [f64; 2] {
    [v.x as f64, -(v.z as f64)]
}

fn world_point(x: f64, y: f64, height: f32) -> Vector {
    Vector::new(x as f32, height, -(y as f32))
}

/// The wheel axles in the body frame as mounted and the command signs, for the defective
/// `wheel` (0 = none, 1..4) in `mode`.
fn defect_axles(wheel: u32, mode: DefectMode) -> ([Vector; WHEELS], [f32; WHEELS]) {
    let mut axles = [AXLE; WHEELS];
    let mut sign = [1.0f32; WHEELS];
    if wheel > 0 {
        let k = wheel as usize - 1;
        match mode {
            DefectMode::ReversedWheel => axles[k] = -AXLE,
            DefectMode::MotorOnly => sign[k] = -1.0,
        }
    }
    (axles, sign)
}

/// Wraps an angle in degrees into (−180, 180].
pub fn wrap_deg(a: f64) -> f64 {
    let mut r = a % 360.0;
    if r <= -180.0 {
        r += 360.0;
    } else if r > 180.0 {
        r -= 360.0;
    }
    r
}

impl WheeledSim {
    /// Checks a simulation restored from bytes against a freshly built one of the same
    /// parameters: valid parameters, the same integration settings, the same bodies,
    /// colliders and joints under the same handles, plausible poses and velocities. A forged state
    /// that fails this is rejected before rapier ever steps it.
    pub fn check_restored(&self) -> Result<(), String> {
        let fresh = WheeledSim::new(self.params.clone())?;
        let (a, b) = (&self.phys, &fresh.phys);
        if a.params != b.params || a.gravity != b.gravity {
            return Err("integration parameters differ from the model's".into());
        }
        if self.h != fresh.h {
            return Err("body, collider or joint handles differ from the model's".into());
        }
        if a.bodies.len() != b.bodies.len()
            || a.colliders.len() != b.colliders.len()
            || a.impulse_joints.len() != b.impulse_joints.len()
            || a.multibody_joints.iter().count() != 0
        {
            return Err("the world's bodies, colliders or joints differ from the model's".into());
        }
        for (handle, _) in b.bodies.iter() {
            let m = a.motion(handle)?;
            if m.pose.translation.length() > 10.0 * self.params.arena_size as f32 {
                return Err("a body is far outside the arena".into());
            }
        }
        for (handle, _) in b.colliders.iter() {
            if a.colliders.get(handle).is_none() {
                return Err("a collider of the model is missing".into());
            }
        }
        for (handle, _) in b.impulse_joints.iter() {
            if a.impulse_joints.get(handle).is_none() {
                return Err("a joint of the model is missing".into());
            }
        }
        if !(self.time.is_finite()
            && self.goal_since.is_finite()
            && self.goal_index < 4
            && self.motors.iter().all(|m| m.abs() <= 1.0)
            && self.loads.iter().all(|l| l.is_finite() && *l >= 0.0))
        {
            return Err("time, goal index, motor commands or wheel loads out of range".into());
        }
        // What the world was built with must be what the bookkeeping says was applied.
        if self.applied_defect != (self.params.defect_wheel, self.params.defect_mode)
            || self.applied_obstacles != self.params.obstacles
            || self.axles != fresh.axles
            || self.command_sign != fresh.command_sign
        {
            return Err("the applied defect or obstacle switch is inconsistent".into());
        }
        self.noise.check(WHEELS, self.params.noise)
    }

    /// Replaces the world of a simulation restored from bytes that this process did not write:
    /// rapier's internal bookkeeping (solver and island indices) cannot be validated, and a
    /// forged index there aborts the process. The new world is built from the parameters and
    /// takes over the bodies' poses, velocities and applied forces; contacts are found again
    /// in the next step, without the old contact impulses to warm-start from. Call after
    /// [`WheeledSim::check_restored`] accepted the simulation.
    pub fn rebuild_world(&mut self) -> Result<(), String> {
        let mut fresh = WheeledSim::new(self.params.clone())?;
        let dynamic = std::iter::once(self.h.body).chain(self.h.wheels);
        fresh.phys.copy_motion(&self.phys, dynamic)?;
        self.phys = fresh.phys;
        Ok(())
    }

    /// Builds the world at the start pose. Fails with a message naming a bad parameter.
    pub fn new(params: WheeledParams) -> Result<Self, String> {
        params.validate()?;
        let ip = integration_parameters(&params);
        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut joints = ImpulseJointSet::new();
        let (ground_collider, walls, obstacles) = build_arena(&params, &mut bodies, &mut colliders);
        let (axles, command_sign) = defect_axles(params.defect_wheel, params.defect_mode);
        let (body, body_collider, wheels, wheel_colliders, wheel_joints, ground_joints) =
            build_robot(&params, &axles, &mut bodies, &mut colliders, &mut joints);
        let mut phys = World::new(Vector::new(0.0, -GRAVITY, 0.0), ip);
        phys.bodies = bodies;
        phys.colliders = colliders;
        phys.impulse_joints = joints;
        let h = Handles {
            body,
            body_collider,
            wheels,
            wheel_colliders,
            wheel_joints,
            ground_joints,
            ground_collider,
            walls,
            obstacles,
        };
        let noise = ColoredNoise::new(WHEELS, params.noise, params.noise_seed());
        let mut sim = WheeledSim {
            applied_defect: (params.defect_wheel, params.defect_mode),
            applied_obstacles: params.obstacles,
            params,
            phys,
            h,
            motors: [0.0; WHEELS],
            axles,
            command_sign,
            loads: [0.0; WHEELS],
            time: 0.0,
            physics_steps: 0,
            goal_index: 0,
            goals_reached: 0,
            goal_since: 0.0,
            collision: false,
            noise,
            outputs: WheeledOutputs::default(),
        };
        sim.update_outputs(false);
        Ok(sim)
    }

    /// The parameters in use (tunable ones as last applied).
    pub fn params(&self) -> &WheeledParams {
        &self.params
    }

    /// Outputs after the last step (or at the start).
    pub fn outputs(&self) -> &WheeledOutputs {
        &self.outputs
    }

    /// Simulated time since the start (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Physics steps done so far.
    pub fn physics_steps(&self) -> u64 {
        self.physics_steps
    }

    /// Sets the four motor commands (held until changed). Values outside [−1, 1] are saturated;
    /// a non-finite value is rejected with a message naming `motor[i]`.
    pub fn set_motors(&mut self, m: [f64; WHEELS]) -> Result<(), String> {
        for (i, v) in m.iter().enumerate() {
            if !v.is_finite() {
                return Err(format!("input motor[{}] is not finite ({v})", i + 1));
            }
        }
        self.motors = m.map(|v| v.clamp(-1.0, 1.0));
        Ok(())
    }

    /// The obstacle boxes as the physics world holds them: planar centre, planar side lengths
    /// (x, y) and whether the collider is enabled. The plant's variables (`obstacle_x[i]`, ...)
    /// must describe these colliders; the tests hold one against the other.
    pub fn obstacle_colliders(&self) -> [([f64; 2], [f64; 2], bool); 4] {
        self.h.obstacles.map(|c| {
            let col = &self.phys.colliders[c];
            let half = col
                .shape()
                .as_cuboid()
                .map(|b| b.half_extents)
                .unwrap_or_default();
            (
                planar(col.translation()),
                [2.0 * half.x as f64, 2.0 * half.z as f64],
                col.is_enabled(),
            )
        })
    }

    /// Switches the obstacles on or off (takes effect at once).
    pub fn set_obstacles(&mut self, on: bool) {
        if on != self.applied_obstacles {
            for c in self.h.obstacles {
                if let Some(col) = self.phys.colliders.get_mut(c) {
                    col.set_enabled(on);
                }
            }
            self.applied_obstacles = on;
            self.params.obstacles = on;
        }
    }

    /// Sets the defective wheel (0 = none, 1..4) and the defect mode; the world is updated at
    /// once (a reversed wheel gets its joint axis flipped).
    pub fn set_defect(&mut self, wheel: u32, mode: DefectMode) -> Result<(), String> {
        self.checked(|p| {
            p.defect_wheel = wheel;
            p.defect_mode = mode;
        })?;
        self.apply_defect(wheel, mode);
        Ok(())
    }

    /// Goal timeout (s, 0 = never); tunable.
    pub fn set_goal_timeout(&mut self, t: f64) -> Result<(), String> {
        self.checked(|p| p.goal_timeout = t)?;
        self.params.goal_timeout = t;
        Ok(())
    }

    /// Noise amplitude σ; tunable.
    pub fn set_noise(&mut self, sigma: f64) -> Result<(), String> {
        self.checked(|p| p.noise = sigma)?;
        self.apply_noise(sigma);
        Ok(())
    }

    /// Applies the tunable parameters of `p` (obstacles, defect, goal timeout, noise) to the
    /// world. Unchecked: the FMU's export layer checked their ranges when they were set, and
    /// the plain API's setters check before they get here.
    pub(crate) fn apply_tunables(&mut self, p: &WheeledParams) {
        self.set_obstacles(p.obstacles);
        self.apply_defect(p.defect_wheel, p.defect_mode);
        self.params.goal_timeout = p.goal_timeout;
        self.apply_noise(p.noise);
    }

    /// Whether the parameters with `change` applied still pass [`WheeledParams::check`].
    fn checked(&self, change: impl FnOnce(&mut WheeledParams)) -> Result<(), String> {
        let mut p = self.params.clone();
        change(&mut p);
        p.check().map_err(|e| format!("parameter {e}"))
    }

    fn apply_noise(&mut self, sigma: f64) {
        self.params.noise = sigma;
        self.noise.set_sigma(sigma);
    }

    fn apply_defect(&mut self, wheel: u32, mode: DefectMode) {
        if (wheel, mode) == self.applied_defect {
            return;
        }
        let (axles, sign) = defect_axles(wheel, mode);
        for i in 0..WHEELS {
            if axles[i] != self.axles[i] {
                // The wheel's own frame turns only about the axle, so the axle is the same
                // vector in body and wheel coordinates.
                if let Some(j) = self
                    .phys
                    .impulse_joints
                    .get_mut(self.h.wheel_joints[i], true)
                {
                    j.data.set_local_axis1(axles[i]);
                    j.data.set_local_axis2(axles[i]);
                }
            }
        }
        self.axles = axles;
        self.command_sign = sign;
        self.applied_defect = (wheel, mode);
        self.params.defect_wheel = wheel;
        self.params.defect_mode = mode;
    }

    /// Number of whole physics steps in a communication step `h`, or an error if `h` is not a
    /// whole multiple of `physics_step` (relative tolerance 1e-9).
    pub fn steps_for(&self, h: f64) -> Result<u64, String> {
        let dt = self.params.physics_step;
        let n = (h / dt).round();
        if !(h.is_finite() && h > 0.0) || n < 1.0 || ((n * dt - h).abs() > 1e-9 * h) {
            return Err(format!(
                "communication step {h} is not a whole multiple of physics_step {dt}"
            ));
        }
        Ok(n as u64)
    }

    /// One communication step of length `h`: whole physics steps with the motors held, then one
    /// noise sample on the wheel sensors and the outputs.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let n = self.steps_for(h)?;
        self.collision = false;
        for _ in 0..n {
            self.physics_step();
        }
        self.update_outputs(true);
        Ok(())
    }

    /// One physics step (no noise sample, outputs not refreshed).
    pub fn physics_step(&mut self) {
        let dt = self.phys.params.dt;
        let mu = self.params.mu as f32;
        let speed = self.params.max_wheel_speed as f32;
        for i in 0..WHEELS {
            let w = &self.phys.bodies[self.h.wheels[i]];
            let wc = w.translation();
            let wrot = *w.rotation();
            // The tyre acts at the contact point straight below the wheel centre.
            let contact = wc - Vector::new(0.0, WHEEL_RADIUS, 0.0);
            let local2 = wrot.inverse();
            let limit = mu * self.loads[i];
            if let Some(j) = self
                .phys
                .impulse_joints
                .get_mut(self.h.ground_joints[i], false)
            {
                j.data.set_local_frame1(Pose::from_translation(contact));
                j.data
                    .set_local_frame2(Pose::from_parts(local2 * (contact - wc), local2));
                j.data.set_motor_max_force(JointAxis::LinX, limit);
                j.data.set_motor_max_force(JointAxis::LinZ, limit);
            }
            let target = self.command_sign[i] * self.motors[i] as f32 * speed;
            if let Some(j) = self
                .phys
                .impulse_joints
                .get_mut(self.h.wheel_joints[i], false)
            {
                j.data
                    .set_motor_velocity(JointAxis::AngX, target, self.params.motor_factor as f32);
            }
        }
        self.phys.step();
        self.physics_steps += 1;
        self.time = self.physics_steps as f64 * self.params.physics_step;

        // Wheel loads from this step's contact impulses (used by the next step's tyre limit).
        for i in 0..WHEELS {
            self.loads[i] = self
                .phys
                .narrow_phase
                .contact_pair(self.h.wheel_colliders[i], self.h.ground_collider)
                .map_or(0.0, |p| p.total_impulse_magnitude() / dt);
        }
        if self.touching_obstacle() {
            self.collision = true;
        }
        self.update_goal();
    }

    fn touching_obstacle(&self) -> bool {
        let np = &self.phys.narrow_phase;
        let robot = std::iter::once(self.h.body_collider).chain(self.h.wheel_colliders);
        // Disabled obstacle colliders keep their narrow-phase pairs: only count enabled ones.
        let n_obstacles = if self.applied_obstacles { 4 } else { 0 };
        for rc in robot {
            for oc in self
                .h
                .walls
                .iter()
                .chain(self.h.obstacles[..n_obstacles].iter())
            {
                if let Some(p) = np.contact_pair(rc, *oc) {
                    if let Some((_, c)) = p.find_deepest_contact() {
                        if c.dist < TOUCH_DISTANCE {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }

    fn update_goal(&mut self) {
        let p = planar(self.phys.bodies[self.h.body].translation());
        let g = self.params.goal(self.goal_index);
        let d = ((p[0] - g[0]).powi(2) + (p[1] - g[1]).powi(2)).sqrt();
        if d < self.params.goal_radius {
            self.goals_reached += 1;
            self.goal_index = (self.goal_index + 1) % 4;
            self.goal_since = self.time;
        } else if self.params.goal_timeout > 0.0
            && self.time - self.goal_since >= self.params.goal_timeout - 1e-9
        {
            self.goal_index = (self.goal_index + 1) % 4;
            self.goal_since = self.time;
        }
    }

    fn update_outputs(&mut self, sample_noise: bool) {
        let b = &self.phys.bodies[self.h.body];
        let rot = *b.rotation();
        let pos = planar(b.translation());
        let fwd = planar(rot * Vector::X);
        let heading = fwd[1].atan2(fwd[0]).to_degrees();
        let v = planar(b.linvel());
        let body_w = b.angvel();
        let mut wv = [0.0; WHEELS];
        for i in 0..WHEELS {
            let ww = self.phys.bodies[self.h.wheels[i]].angvel();
            let axle = rot * self.axles[i];
            wv[i] = ((ww - body_w).dot(axle) / self.params.max_wheel_speed as f32) as f64;
        }
        let mut noisy = wv;
        if sample_noise {
            self.noise.apply(&mut noisy);
        }
        let g = self.params.goal(self.goal_index);
        let bearing = (g[1] - pos[1]).atan2(g[0] - pos[0]).to_degrees();
        let fl = (fwd[0] * fwd[0] + fwd[1] * fwd[1]).sqrt().max(1e-12);
        let wheel_angle = std::array::from_fn(|i| {
            // The wheel's rotation relative to the body is one about the axle: its
            // quaternion's vector part lies along it.
            let rel = rot.inverse() * *self.phys.bodies[self.h.wheels[i]].rotation();
            let s = Vector::new(rel.x, rel.y, rel.z).dot(AXLE);
            wrap_deg((2.0 * s.atan2(rel.w) as f64).to_degrees())
        });
        let height = b.translation().y as f64;
        // (X, Y, Z) of rapier to (x, y, up) = (X, −Z, Y): a proper rotation, so the quaternion's
        // vector part maps like a vector.
        let orientation = [rot.w, rot.x, -rot.z, rot.y].map(|c| c as f64);
        self.outputs = WheeledOutputs {
            wheel_velocity: noisy,
            wheel_velocity_true: wv,
            goal_angle: wrap_deg(heading - bearing),
            x: pos[0],
            y: pos[1],
            heading: wrap_deg(heading),
            speed: (v[0] * v[0] + v[1] * v[1]).sqrt(),
            forward_speed: (v[0] * fwd[0] + v[1] * fwd[1]) / fl,
            yaw_rate: (body_w.y as f64).to_degrees(),
            goal_index: self.goal_index as i32,
            goals_reached: self.goals_reached,
            collision: self.collision,
            wheel_load: self.loads.map(|l| l as f64),
            z: height,
            orientation,
            wheel_angle,
            uprightness: (rot * Vector::Y).y as f64,
        };
    }

    /// Applies a sideways force (N, towards the robot's right) at the body centre for the next
    /// physics steps (until cleared with 0); used to measure lateral creep.
    pub fn set_lateral_push(&mut self, force: f64) {
        let b = &mut self.phys.bodies[self.h.body];
        let right = *b.rotation() * Vector::Z;
        b.reset_forces(true);
        if force != 0.0 {
            b.add_force(right * force as f32, true);
        }
    }
}

/// The solver's settings. Every field pinned: a rapier default that changes must not change
/// our results.
fn integration_parameters(params: &WheeledParams) -> IntegrationParameters {
    let dt = params.physics_step as f32;
    IntegrationParameters {
        dt,
        min_ccd_dt: dt / 100.0,
        contact_softness: SpringCoefficients::new(30.0, 10.0),
        static_contact_softness: SpringCoefficients::new(
            params.contact_frequency as f32,
            params.contact_damping_ratio as f32,
        ),
        warmstart_coefficient: 1.0,
        length_unit: 1.0,
        normalized_allowed_linear_error: 0.005,
        normalized_max_corrective_velocity: 3.0,
        normalized_prediction_distance: 0.02,
        normalized_max_linear_velocity: 400.0,
        num_solver_iterations: params.solver_substeps as usize,
        num_internal_pgs_iterations: params.pgs_iterations as usize,
        num_internal_stabilization_iterations: 1,
        max_ccd_substeps: 1,
        contact_clustering: true,
        // Recycled pairs keep stale contact data; the wheel loads must be fresh every step.
        contact_recycling: false,
        normalized_contact_recycle_distance: 0.05,
        friction_in_bias_pass: false,
        warmstart_joints: false,
        friction_model: FrictionModel::Simplified,
        // Soft bodies are not used.
        ..IntegrationParameters::default()
    }
}

/// Ground, walls and the obstacle boxes (enabled by `obstacles`), on one fixed body: the
/// ground's collider, the walls', the obstacles'.
fn build_arena(
    params: &WheeledParams,
    bodies: &mut RigidBodySet,
    colliders: &mut ColliderSet,
) -> (ColliderHandle, [ColliderHandle; 4], [ColliderHandle; 4]) {
    let fixed = bodies.insert(RigidBodyBuilder::fixed());
    let half = (params.arena_size / 2.0) as f32;
    let ground_collider = colliders.insert_with_parent(
        ColliderBuilder::cuboid(half + 2.0, 0.5, half + 2.0)
            .translation(Vector::new(0.0, -0.5, 0.0))
            .friction(0.0)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0),
        fixed,
        bodies,
    );
    let t = WALL_THICKNESS / 2.0;
    let wall_defs = [
        (
            Vector::new(half + t, WALL_HEIGHT / 2.0, 0.0),
            Vector::new(t, WALL_HEIGHT / 2.0, half + 2.0 * t),
        ),
        (
            Vector::new(-half - t, WALL_HEIGHT / 2.0, 0.0),
            Vector::new(t, WALL_HEIGHT / 2.0, half + 2.0 * t),
        ),
        (
            Vector::new(0.0, WALL_HEIGHT / 2.0, half + t),
            Vector::new(half + 2.0 * t, WALL_HEIGHT / 2.0, t),
        ),
        (
            Vector::new(0.0, WALL_HEIGHT / 2.0, -half - t),
            Vector::new(half + 2.0 * t, WALL_HEIGHT / 2.0, t),
        ),
    ];
    let walls = wall_defs.map(|(pos, he)| {
        colliders.insert_with_parent(
            ColliderBuilder::cuboid(he.x, he.y, he.z)
                .translation(pos)
                .friction(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
            fixed,
            bodies,
        )
    });
    let os = (params.obstacle_size / 2.0) as f32;
    let obstacles = [0, 1, 2, 3].map(|i| {
        let c = params.obstacle_centre(i);
        colliders.insert_with_parent(
            ColliderBuilder::cuboid(os, OBSTACLE_HEIGHT / 2.0, os)
                .translation(world_point(c[0], c[1], OBSTACLE_HEIGHT / 2.0))
                .friction(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0)
                .enabled(params.obstacles),
            fixed,
            bodies,
        )
    });

    (ground_collider, walls, obstacles)
}

/// The body, its wheels on revolute joints about `axles`, and each wheel's "tyre" joint to a
/// fixed anchor, at the start pose: handles in that order.
#[allow(clippy::type_complexity)]
fn build_robot(
    params: &WheeledParams,
    axles: &[Vector; WHEELS],
    bodies: &mut RigidBodySet,
    colliders: &mut ColliderSet,
    joints: &mut ImpulseJointSet,
) -> (
    RigidBodyHandle,
    ColliderHandle,
    [RigidBodyHandle; WHEELS],
    [ColliderHandle; WHEELS],
    [ImpulseJointHandle; WHEELS],
    [ImpulseJointHandle; WHEELS],
) {
    // Body: capsule along the driving direction (local X).
    let rot = Rotation::from_rotation_y(params.start_heading.to_radians() as f32);
    let centre = world_point(params.start_x, params.start_y, BODY_HEIGHT);
    let body = bodies.insert(
        RigidBodyBuilder::dynamic()
            .pose(Pose::from_parts(centre, rot))
            .can_sleep(false),
    );
    let body_collider = colliders.insert_with_parent(
        ColliderBuilder::capsule_x(BODY_LENGTH / 2.0, BODY_RADIUS)
            .mass(BODY_MASS)
            .friction(0.0)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0),
        body,
        bodies,
    );

    // The fixed body the wheel–ground "tyre" joints pull against; no collider.
    let ground_anchor = bodies.insert(RigidBodyBuilder::fixed());

    let mut wheels = [body; WHEELS];
    let mut wheel_colliders = [body_collider; WHEELS];
    let mut wheel_joints = Vec::with_capacity(WHEELS);
    let mut ground_joints = Vec::with_capacity(WHEELS);
    for i in 0..WHEELS {
        let off = Vector::from_array(WHEEL_OFFSETS[i]);
        let wc = centre + rot * off;
        let w = bodies.insert(
            RigidBodyBuilder::dynamic()
                .pose(Pose::from_parts(wc, rot))
                .can_sleep(false),
        );
        let c = colliders.insert_with_parent(
            ColliderBuilder::ball(WHEEL_RADIUS)
                .mass(WHEEL_MASS)
                .friction(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
            w,
            bodies,
        );
        let wj = RevoluteJointBuilder::new(axles[i])
            .local_anchor1(off)
            .local_anchor2(Vector::ZERO)
            .contacts_enabled(false)
            .motor_velocity(0.0, params.motor_factor as f32)
            .motor_max_force(params.motor_torque as f32);
        wheel_joints.push(joints.insert(body, w, wj, true));
        let damping = (1.0 / params.slip) as f32;
        let gj = GenericJointBuilder::new(JointAxesMask::empty())
            .contacts_enabled(false)
            .motor_model(JointAxis::LinX, MotorModel::ForceBased)
            .motor_model(JointAxis::LinZ, MotorModel::ForceBased)
            .motor_velocity(JointAxis::LinX, 0.0, damping)
            .motor_velocity(JointAxis::LinZ, 0.0, damping)
            .motor_max_force(JointAxis::LinX, 0.0)
            .motor_max_force(JointAxis::LinZ, 0.0);
        ground_joints.push(joints.insert(ground_anchor, w, gj, true));
        wheels[i] = w;
        wheel_colliders[i] = c;
    }

    (
        body,
        body_collider,
        wheels,
        wheel_colliders,
        wheel_joints.try_into().unwrap(),
        ground_joints.try_into().unwrap(),
    )
}
