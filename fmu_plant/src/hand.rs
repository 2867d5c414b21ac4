//! The 15-joint hand (docs/design.md §5.7, §5.8, §9.4; paper section 4) as a plain Rust
//! simulation: rapier3d world, position servos, sensors, and the object-dropping environment.
//! `crate::hand_fmi` is its FMI face (the `Hand` FMU). Joint order: thumb (proximal, middle,
//! distal), then index, middle, ring and little finger, each proximal to distal.
//!
//! Geometry (y up, units of LpzRobots' hand scene): a fixed palm box 1.8 × 0.3 × 1.8 centred at
//! the origin (top face at y = 0.15); four fingers leave the palm's front edge (z = +0.9) along
//! +z at x = −0.675, −0.225, 0.225, 0.675 (index … little, from the thumb side); the thumb leaves
//! the palm's −x edge at z = −0.3 along −x. Every digit has three capsule segments of radius 0.2
//! (proximal 0.7, middle 0.6, distal 0.5 joint-to-joint; thumb 0.6, 0.5, 0.5) on revolute
//! multibody joints whose axis is `direction × up`, so a positive angle curls the digit up and
//! back over the palm. Joint range 0 (straight, open) to 72°. Hand parts never collide with
//! each other, only with the ball. Gravity −9.81 along y.
//!
//! Environment: one ball at a time. It is dropped (centre `drop_height` above the palm's top,
//! uniform ±`drop_offset` in x and z) in the first physics step at which no ball is in play,
//! drops are enabled, fewer than `objects_per_trial` were dropped, t ≥ `drop_start` and the hand
//! has been empty for `drop_delay` (the run starts empty). It counts as placed once it has been
//! at rest (speed < [`REST_SPEED`] for [`REST_DURATION`]) on the palm (centre over the palm,
//! lowest point within [`ON_PALM_TOLERANCE`] of its top) within `place_window` of the drop; it
//! is removed `hold_time` after the drop, or as soon as its centre is below the palm's bottom.

mod params;

pub use params::{HandParams, HandParamsVars};

use rand_pcg::rand_core::{RngCore, SeedableRng};
use rand_pcg::Pcg64;
use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

use crate::noise::ColoredNoise;
use crate::world::{World, MAX_ANGULAR_SPEED};

/// Number of joints (thumb 3, four fingers × 3).
pub const N_JOINTS: usize = 15;
/// Half extents of the palm box (1.8 × 0.3 × 1.8).
pub const PALM_HALF: [f32; 3] = [0.9, 0.15, 0.9];
/// Height of the palm's top face.
pub const PALM_TOP: f32 = PALM_HALF[1];
/// Radius of every finger segment.
pub const SEGMENT_RADIUS: f32 = 0.2;
/// Extra horizontal margin (beyond the palm's footprint) of the volume in which a ball counts
/// as "in the hand" (`object_present`): a finger's radius plus a little, so a ball held against
/// the curled fingers at the palm's edge still counts.
pub const HAND_VOLUME_MARGIN: f32 = 0.3;
/// Height above the palm's top face (of the ball centre) up to which a ball is "in the hand":
/// a ball resting on curled fingers still counts, a falling one from 2.5 above does not.
pub const HAND_VOLUME_HEIGHT: f32 = 1.5;
/// A ball is at rest when its speed stays below this (units/s) ...
pub const REST_SPEED: f32 = 0.05;
/// ... for this long (s); a moment of zero speed at the turning point of a bounce is not rest.
pub const REST_DURATION: f64 = 0.3;
/// Tolerance of "on the palm": the ball's lowest point at most this far above the palm's top.
pub const ON_PALM_TOLERANCE: f32 = 0.05;
/// Damping factor of the joint velocity motors (acceleration-based model): large, so the motor
/// is a stiff velocity servo whose only bound is its torque limit (at 1e3 the velocity row is
/// still soft, cfm = 1/(dt·factor) = 0.1).
const MOTOR_FACTOR: f32 = 1.0e5;

/// The ball currently in play.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Ball {
    body: RigidBodyHandle,
    drop_time: f64,
    /// How long the ball has been at rest on the palm without interruption (s).
    rest_time: f64,
    placed: bool,
}

/// What happened to a ball (for logging).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BallEvent {
    /// A ball was dropped (its number, 1-based).
    Dropped(i32),
    /// The ball came to rest on the palm in time.
    Placed,
    /// The ball fell below the palm and was removed.
    FellOff,
    /// The ball was removed after `hold_time`.
    Removed,
}

/// Collision groups: hand parts touch only balls (the digits' capsules overlap at their joints
/// and the first segments overlap the palm, so hand-hand contacts must never be generated).
const HAND_GROUP: Group = Group::GROUP_1;
const BALL_GROUP: Group = Group::GROUP_2;

/// The hand simulation. `Clone` and serde give a snapshot that continues bit-identically.
#[derive(Clone, Serialize, Deserialize)]
pub struct HandSim {
    params: HandParams,
    world: World,
    /// Joint handles in output order (thumb proximal..distal, index, middle, ring, little).
    joints: Vec<MultibodyJointHandle>,
    /// Motor commands in [−1, 1], held over a communication step.
    motor: [f64; N_JOINTS],
    noise: ColoredNoise,
    /// Drop offsets; separate from the noise stream so changing `noise` leaves the drops alone.
    drop_rng: Pcg64,
    start_time: f64,
    steps: u64,
    ball: Option<Ball>,
    /// Since when the hand has been without a ball.
    empty_since: f64,
    dropped: i32,
    placed: i32,
    /// Balls that fell below the palm (lost), placed or not.
    lost: i32,
    #[serde(skip)]
    events: Vec<(f64, BallEvent)>,
}

/// Where each digit (thumb, index, middle, ring, little) leaves the palm, palm-local.
pub const DIGIT_BASES: [[f32; 3]; 5] = [
    [-PALM_HALF[0], 0.0, -0.3],
    [-0.675, 0.0, PALM_HALF[2]],
    [-0.225, 0.0, PALM_HALF[2]],
    [0.225, 0.0, PALM_HALF[2]],
    [0.675, 0.0, PALM_HALF[2]],
];
/// The direction each straight digit extends along; its joints turn about `axis × up`.
pub const DIGIT_AXES: [[f32; 3]; 5] = [
    [-1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, 1.0],
    [0.0, 0.0, 1.0],
];
/// Joint-to-joint length of each digit's segments, proximal to distal.
pub const SEGMENT_LENGTHS: [[f32; 3]; 5] = [
    [0.6, 0.5, 0.5],
    [0.7, 0.6, 0.5],
    [0.7, 0.6, 0.5],
    [0.7, 0.6, 0.5],
    [0.7, 0.6, 0.5],
];

/// The hand's geometry as the FMU's calculated parameters (what a replay draws it from): the
/// constants above, nothing else.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "calculated_parameter")]
pub struct HandGeometry {
    /// Palm box side along x (centred at the origin)
    #[fmi(calculated_from = [])]
    pub palm_size_x: f64,
    /// Palm box thickness (y is up; the top face is at palm_size_y / 2)
    #[fmi(calculated_from = [])]
    pub palm_size_y: f64,
    /// Palm box side along z (the fingers leave the +z edge)
    #[fmi(calculated_from = [])]
    pub palm_size_z: f64,
    /// x of the point where digit i leaves the palm (thumb, index, middle, ring, little)
    #[fmi(calculated_from = [])]
    pub digit_base_x: [f64; 5],
    /// y of the point where digit i leaves the palm
    #[fmi(calculated_from = [])]
    pub digit_base_y: [f64; 5],
    /// z of the point where digit i leaves the palm
    #[fmi(calculated_from = [])]
    pub digit_base_z: [f64; 5],
    /// x of the direction of straight digit i (its joints turn about axis x up)
    #[fmi(calculated_from = [])]
    pub digit_axis_x: [f64; 5],
    /// y of the direction of straight digit i
    #[fmi(calculated_from = [])]
    pub digit_axis_y: [f64; 5],
    /// z of the direction of straight digit i
    #[fmi(calculated_from = [])]
    pub digit_axis_z: [f64; 5],
    /// Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)
    #[fmi(calculated_from = [])]
    pub segment_length: [f64; N_JOINTS],
    /// Radius of the capsule of every segment
    #[fmi(calculated_from = [])]
    pub segment_radius: f64,
}

impl HandGeometry {
    /// The geometry the simulation is built from.
    pub fn of_hand() -> HandGeometry {
        let col = |a: &[[f32; 3]; 5], k: usize| a.map(|v| v[k] as f64);
        let mut segment_length = [0.0; N_JOINTS];
        for (s, l) in segment_length
            .iter_mut()
            .zip(SEGMENT_LENGTHS.iter().flatten())
        {
            *s = *l as f64;
        }
        HandGeometry {
            palm_size_x: 2.0 * PALM_HALF[0] as f64,
            palm_size_y: 2.0 * PALM_HALF[1] as f64,
            palm_size_z: 2.0 * PALM_HALF[2] as f64,
            digit_base_x: col(&DIGIT_BASES, 0),
            digit_base_y: col(&DIGIT_BASES, 1),
            digit_base_z: col(&DIGIT_BASES, 2),
            digit_axis_x: col(&DIGIT_AXES, 0),
            digit_axis_y: col(&DIGIT_AXES, 1),
            digit_axis_z: col(&DIGIT_AXES, 2),
            segment_length,
            segment_radius: SEGMENT_RADIUS as f64,
        }
    }
}

/// The pose of one body in the palm's frame (y up): the position of its origin (a segment's
/// proximal joint, the ball's centre) and its orientation as a unit quaternion (w, x, y, z).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BodyPose {
    /// x, y (up), z of the body's origin.
    pub position: [f64; 3],
    /// w, x, y, z of its orientation.
    pub rotation: [f64; 4],
}

fn v3(a: [f32; 3]) -> Vector {
    Vector::new(a[0], a[1], a[2])
}

/// A ball of the parameters' size and mass at `centre`, at rest.
fn insert_ball(world: &mut World, p: &HandParams, centre: Vector) -> RigidBodyHandle {
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(centre)
            .can_sleep(false),
    );
    world.colliders.insert_with_parent(
        ColliderBuilder::ball(p.ball_radius as f32)
            .mass(p.ball_mass as f32)
            .collision_groups(InteractionGroups::new(
                BALL_GROUP,
                HAND_GROUP,
                InteractionTestMode::And,
            )),
        body,
        &mut world.bodies,
    );
    body
}

impl HandSim {
    /// Builds the hand at rest (all joints straight) at `start_time`. Fails on invalid parameters.
    pub fn new(params: HandParams, start_time: f64) -> Result<HandSim, String> {
        params.validate()?;
        let ip = IntegrationParameters {
            dt: params.physics_step as f32,
            num_solver_iterations: params.solver_substeps as usize,
            ..IntegrationParameters::default()
        };
        let mut world = World::new(Vector::new(0.0, -9.81, 0.0), ip);
        let hand_groups = InteractionGroups::new(HAND_GROUP, BALL_GROUP, InteractionTestMode::And);
        let palm = world.bodies.insert(RigidBodyBuilder::fixed());
        world.colliders.insert_with_parent(
            ColliderBuilder::cuboid(PALM_HALF[0], PALM_HALF[1], PALM_HALF[2])
                .collision_groups(hand_groups),
            palm,
            &mut world.bodies,
        );
        let range = params.joint_range() as f32;
        let mut joints = Vec::with_capacity(N_JOINTS);
        for ((root, dir), lengths) in DIGIT_BASES.iter().zip(DIGIT_AXES).zip(SEGMENT_LENGTHS) {
            let dir = v3(dir);
            // Curling axis: a positive rotation about direction × up lifts the tip.
            let axis = dir.cross(Vector::Y);
            let mut parent = palm;
            let mut anchor = v3(*root);
            let mut pos = v3(*root);
            for &len in &lengths {
                let body = world.bodies.insert(
                    RigidBodyBuilder::dynamic()
                        .translation(pos)
                        .can_sleep(false),
                );
                world.colliders.insert_with_parent(
                    ColliderBuilder::capsule_from_endpoints(
                        Vector::ZERO,
                        dir * len,
                        SEGMENT_RADIUS,
                    )
                    .density(params.segment_density as f32)
                    .collision_groups(hand_groups),
                    body,
                    &mut world.bodies,
                );
                let joint = RevoluteJointBuilder::new(axis)
                    .local_anchor1(anchor)
                    .local_anchor2(Vector::ZERO)
                    .limits([0.0, range])
                    .motor_velocity(0.0, MOTOR_FACTOR)
                    .motor_max_force(params.servo_torque as f32)
                    .contacts_enabled(false);
                let handle = world
                    .multibody_joints
                    .insert(parent, body, joint, true)
                    .ok_or("internal error: the hand's joint tree could not be built")?;
                joints.push(handle);
                parent = body;
                anchor = dir * len;
                pos += dir * len;
            }
        }
        let seed = params.seed as u64;
        Ok(HandSim {
            noise: ColoredNoise::new(N_JOINTS, params.noise, seed),
            // A different stream than the noise's, derived from the same seed.
            drop_rng: Pcg64::seed_from_u64(seed ^ 0x6a09_e667_f3bc_c908),
            params,
            world,
            joints,
            motor: [-1.0; N_JOINTS],
            start_time,
            steps: 0,
            ball: None,
            empty_since: start_time,
            dropped: 0,
            placed: 0,
            lost: 0,
            events: Vec::new(),
        })
    }

    /// Checks a simulation restored from bytes against a freshly built one of the same
    /// parameters: valid parameters, the same integration settings, joints and bodies under
    /// the same handles (plus the ball in play), counters and times in range. A forged state
    /// that fails this is rejected before rapier ever steps it.
    pub fn check_restored(&self) -> Result<(), String> {
        let fresh = HandSim::new(self.params.clone(), self.start_time)?;
        let (a, b) = (&self.world, &fresh.world);
        if a.params != b.params || a.gravity != b.gravity {
            return Err("integration parameters differ from the model's".into());
        }
        if self.joints != fresh.joints {
            return Err("joint handles differ from the model's".into());
        }
        let balls = usize::from(self.ball.is_some());
        if a.bodies.len() != b.bodies.len() + balls
            || a.colliders.len() != b.colliders.len() + balls
            || !a.impulse_joints.is_empty()
        {
            return Err("the world's bodies, colliders or joints differ from the model's".into());
        }
        for (handle, _) in b.bodies.iter() {
            a.motion(handle)?;
        }
        for &j in &self.joints {
            let (mb, link) = a
                .multibody_joints
                .get(j)
                .ok_or("a joint of the model is missing")?;
            let angle = mb
                .link(link)
                .ok_or("a joint link is missing")?
                .joint
                .coords()[3];
            if !(angle.is_finite() && angle.abs() <= 4.0 * std::f32::consts::PI) {
                return Err("a joint angle is not finite or out of range".into());
            }
        }
        if let Some(ball) = &self.ball {
            a.motion(ball.body)?;
            if !(ball.drop_time.is_finite() && ball.rest_time.is_finite() && ball.rest_time >= 0.0)
            {
                return Err("the ball's times are out of range".into());
            }
        }
        let p = &self.params;
        if !(self.start_time.is_finite()
            && self.time().is_finite()
            && self.empty_since.is_finite()
            && self.motor.iter().all(|m| m.abs() <= 1.0)
            && (0..=p.objects_per_trial).contains(&self.dropped)
            && (0..=self.dropped).contains(&self.placed))
        {
            return Err("times, motor commands or ball counters out of range".into());
        }
        self.noise.check(N_JOINTS, p.noise)
    }

    /// Replaces the world of a simulation restored from bytes that this process did not write:
    /// rapier's internal bookkeeping (solver and island indices, multibody assembly) cannot be
    /// validated, and a forged index there aborts the process. The new world is built from
    /// the parameters and takes over the joint angles and velocities and the ball's motion;
    /// contacts are found again in the next step, without the old impulses to warm-start
    /// from. Call after [`HandSim::check_restored`] accepted the simulation.
    pub fn rebuild_world(&mut self) -> Result<(), String> {
        let mut fresh = HandSim::new(self.params.clone(), self.start_time)?;
        let w = &mut fresh.world;
        for &j in &self.joints {
            let (mb, link) = self.world.multibody_joints.get(j).ok_or("joint missing")?;
            let l = mb.link(link).ok_or("joint link missing")?;
            let angle = l.joint.coords()[3];
            let speed = mb
                .generalized_velocity()
                .get(l.assembly_id())
                .copied()
                .filter(|v| v.abs() <= MAX_ANGULAR_SPEED)
                .ok_or("a joint velocity is missing or implausible")?;
            let (fmb, flink) = w.multibody_joints.get_mut(j).ok_or("joint missing")?;
            let fl = fmb.link_mut(flink).ok_or("joint link missing")?;
            // A fresh joint is at angle 0.
            fl.joint.apply_displacement(&[angle]);
            let id = fl.assembly_id();
            fmb.generalized_velocity_mut()[id] = speed;
        }
        for &j in &self.joints {
            let (mb, _) = w.multibody_joints.get_mut(j).ok_or("joint missing")?;
            mb.forward_kinematics(&w.bodies, false);
            mb.update_rigid_bodies(&mut w.bodies, true);
        }
        if let Some(ball) = &mut self.ball {
            let m = self.world.motion(ball.body)?;
            let body = insert_ball(w, &self.params, m.pose.translation);
            w.set_motion(body, &m)?;
            ball.body = body;
        }
        self.world = fresh.world;
        Ok(())
    }

    /// The parameters in use.
    pub fn params(&self) -> &HandParams {
        &self.params
    }

    /// Changes the tunable parameters (`noise`, `drop_start`, `drops_enabled`) between steps.
    pub fn set_tunable(
        &mut self,
        noise: f64,
        drop_start: f64,
        drops_enabled: bool,
    ) -> Result<(), String> {
        let mut p = self.params.clone();
        p.noise = noise;
        p.drop_start = drop_start;
        p.drops_enabled = drops_enabled;
        p.check().map_err(|e| format!("parameter {e}"))?;
        self.apply_tunables(&p);
        Ok(())
    }

    /// Applies the tunable parameters of `p` (`noise`, `drop_start`, `drops_enabled`).
    /// Unchecked: the FMU's export layer checked their ranges when they were set, and
    /// [`HandSim::set_tunable`] checks before it gets here.
    pub(crate) fn apply_tunables(&mut self, p: &HandParams) {
        self.params.noise = p.noise;
        self.params.drop_start = p.drop_start;
        self.params.drops_enabled = p.drops_enabled;
        self.noise.set_sigma(p.noise);
    }

    /// Sets the motor commands, saturated to [−1, 1] (−1 = open / straight, +1 = fully curled).
    /// A NaN command counts as −1 (open); the FMU layer rejects NaN before it gets here.
    pub fn set_motors(&mut self, motor: &[f64]) {
        assert_eq!(
            motor.len(),
            N_JOINTS,
            "HandSim::set_motors: need {N_JOINTS} commands"
        );
        for (m, &x) in self.motor.iter_mut().zip(motor) {
            *m = if x.is_nan() { -1.0 } else { x.clamp(-1.0, 1.0) };
        }
    }

    /// Current simulated time.
    pub fn time(&self) -> f64 {
        self.start_time + self.steps as f64 * self.params.physics_step
    }

    /// Number of physics steps done.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Number of whole physics steps in a communication step `h`; an error if `h` is not a
    /// positive whole multiple of the physics step.
    pub fn steps_in(&self, h: f64) -> Result<u64, String> {
        let dt = self.params.physics_step;
        let n = (h / dt).round();
        if !(h.is_finite() && n >= 1.0 && (h - n * dt).abs() <= 1e-6 * dt) {
            return Err(format!(
                "communication step h = {h} is not a whole multiple of physics_step = {dt}"
            ));
        }
        Ok(n as u64)
    }

    /// Advances by the communication step `h` (whole physics steps, motors held).
    pub fn advance(&mut self, h: f64) -> Result<(), String> {
        let n = self.steps_in(h)?;
        for _ in 0..n {
            self.physics_step();
        }
        Ok(())
    }

    /// One physics step: environment (drop), servos, physics, ball bookkeeping.
    pub fn physics_step(&mut self) {
        let t = self.time();
        self.maybe_drop(t);
        let range = self.params.joint_range();
        let gain = self.params.servo_gain;
        let vmax = self.params.servo_max_speed;
        for (i, &h) in self.joints.iter().enumerate() {
            let (mb, link) = self.world.multibody_joints.get_mut(h).expect("hand joint");
            let link = mb.link_mut(link).expect("hand link");
            let angle = link.joint.coords()[3] as f64;
            let target = (self.motor[i] + 1.0) * 0.5 * range;
            let vel = (gain * (target - angle)).clamp(-vmax, vmax);
            link.joint
                .data
                .set_motor_velocity(JointAxis::AngX, vel as f32, MOTOR_FACTOR);
        }
        self.world.step();
        self.steps += 1;
        let t = self.time();
        self.update_ball(t);
    }

    fn maybe_drop(&mut self, t: f64) {
        let p = self.params.clone();
        if self.ball.is_some()
            || !p.drops_enabled
            || self.dropped >= p.objects_per_trial
            || t < p.drop_start - 1e-9
            || t - self.empty_since < p.drop_delay - 1e-9
        {
            return;
        }
        let d = p.drop_offset;
        let ox = d * self.uniform();
        let oz = d * self.uniform();
        let y = PALM_TOP as f64 + p.drop_height;
        let body = insert_ball(
            &mut self.world,
            &p,
            Vector::new(ox as f32, y as f32, oz as f32),
        );
        self.ball = Some(Ball {
            body,
            drop_time: t,
            rest_time: 0.0,
            placed: false,
        });
        self.dropped += 1;
        self.events.push((t, BallEvent::Dropped(self.dropped)));
    }

    /// Uniform in [−1, 1) from one `u64` (by hand, so a `rand` upgrade cannot change the bits).
    fn uniform(&mut self) -> f64 {
        let u = (self.drop_rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        2.0 * u - 1.0
    }

    fn update_ball(&mut self, t: f64) {
        let Some(ball) = self.ball.as_mut() else {
            return;
        };
        let rb = &self.world.bodies[ball.body];
        let c = rb.translation();
        let speed = rb.linvel().length();
        let r = self.params.ball_radius as f32;
        let fell_off = c.y < -PALM_HALF[1];
        let expired = t - ball.drop_time >= self.params.hold_time - 1e-9;
        if !ball.placed {
            let over_palm = c.x.abs() <= PALM_HALF[0] && c.z.abs() <= PALM_HALF[2];
            let on_palm = over_palm && c.y - r - PALM_TOP <= ON_PALM_TOLERANCE;
            let in_window = t - ball.drop_time <= self.params.place_window + 1e-9;
            if in_window && on_palm && speed < REST_SPEED {
                ball.rest_time += self.params.physics_step;
                if ball.rest_time >= REST_DURATION - 1e-9 {
                    ball.placed = true;
                    self.placed += 1;
                    self.events.push((t, BallEvent::Placed));
                }
            } else {
                ball.rest_time = 0.0;
            }
        }
        if fell_off || expired {
            let body = ball.body;
            let w = &mut self.world;
            w.bodies.remove(
                body,
                &mut w.islands,
                &mut w.colliders,
                &mut w.impulse_joints,
                &mut w.multibody_joints,
                &mut w.soft_bodies,
                true,
            );
            self.ball = None;
            self.empty_since = t;
            if fell_off {
                self.lost += 1;
            }
            self.events.push((
                t,
                if fell_off {
                    BallEvent::FellOff
                } else {
                    BallEvent::Removed
                },
            ));
        }
    }

    /// Joint angles (rad), noise-free, in output order.
    pub fn joint_angles(&self) -> [f64; N_JOINTS] {
        let mut out = [0.0; N_JOINTS];
        for (o, &h) in out.iter_mut().zip(&self.joints) {
            let (mb, link) = self.world.multibody_joints.get(h).expect("hand joint");
            *o = mb.link(link).expect("hand link").joint.coords()[3] as f64;
        }
        out
    }

    /// Normalized joint angles in [−1, 1] (−1 = straight/open), noise-free.
    pub fn normalized_angles(&self) -> [f64; N_JOINTS] {
        let range = self.params.joint_range();
        self.joint_angles().map(|a| 2.0 * a / range - 1.0)
    }

    /// The sensor values: normalized angles plus colored noise. Advances the noise by one sample
    /// (LpzRobots adds one noise sample per sensor reading, i.e. per communication step).
    pub fn sense(&mut self) -> [f64; N_JOINTS] {
        let mut x = self.normalized_angles();
        self.noise.apply(&mut x);
        x
    }

    /// Centre of the ball in play, if any.
    pub fn ball_position(&self) -> Option<[f64; 3]> {
        self.ball.as_ref().map(|b| {
            let c = self.world.bodies[b.body].translation();
            [c.x as f64, c.y as f64, c.z as f64]
        })
    }

    /// The pose of every segment in joint order (noise-free).
    pub fn segment_poses(&self) -> [BodyPose; N_JOINTS] {
        let mut out = [BodyPose::default(); N_JOINTS];
        for (o, &h) in out.iter_mut().zip(&self.joints) {
            let (mb, link) = self.world.multibody_joints.get(h).expect("hand joint");
            let body = mb.link(link).expect("hand link").rigid_body_handle();
            let rb = &self.world.bodies[body];
            let (c, q) = (rb.translation(), rb.rotation());
            *o = BodyPose {
                position: [c.x as f64, c.y as f64, c.z as f64],
                rotation: [q.w as f64, q.x as f64, q.y as f64, q.z as f64],
            };
        }
        out
    }

    /// Whether a ball is inside the hand's volume: over the palm's footprint widened by
    /// [`HAND_VOLUME_MARGIN`], from the palm's bottom up to [`HAND_VOLUME_HEIGHT`] above its top.
    /// This is the framework's trigger (`object_present`).
    pub fn object_present(&self) -> bool {
        self.ball_position().is_some_and(|c| {
            let m = HAND_VOLUME_MARGIN as f64;
            c[0].abs() <= PALM_HALF[0] as f64 + m
                && c[2].abs() <= PALM_HALF[2] as f64 + m
                && c[1] >= -(PALM_HALF[1] as f64)
                && c[1] <= (PALM_TOP + HAND_VOLUME_HEIGHT) as f64
        })
    }

    /// Whether the ball in play has been counted as placed.
    pub fn ball_placed(&self) -> bool {
        self.ball.as_ref().is_some_and(|b| b.placed)
    }

    /// Number of balls dropped so far.
    pub fn objects_dropped(&self) -> i32 {
        self.dropped
    }

    /// Number of balls placed so far.
    pub fn objects_placed(&self) -> i32 {
        self.placed
    }

    /// Number of balls that fell below the palm so far.
    pub fn objects_lost(&self) -> i32 {
        self.lost
    }

    /// Ball events since the last call (time, event), oldest first; not part of the state.
    pub fn take_events(&mut self) -> Vec<(f64, BallEvent)> {
        std::mem::take(&mut self.events)
    }
}
