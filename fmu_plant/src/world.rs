//! The rapier world both plants simulate: every set rapier steps, cloneable and serializable
//! so that it is the plant's FMU state.

use rapier3d::prelude::*;
use serde::{Deserialize, Serialize};

/// `PhysicsPipeline` holds only per-step workspace: it is neither cloned nor serialized, a
/// restored state gets a fresh one and continues bit-identically.
pub(crate) struct Pipeline(PhysicsPipeline);

impl Default for Pipeline {
    fn default() -> Self {
        Pipeline(PhysicsPipeline::new())
    }
}

impl Clone for Pipeline {
    fn clone(&self) -> Self {
        Pipeline::default()
    }
}

/// All rapier state of a plant's world.
#[derive(Clone, Serialize, Deserialize)]
pub(crate) struct World {
    pub gravity: Vector,
    pub params: IntegrationParameters,
    pub islands: IslandManager,
    pub broad_phase: BroadPhaseBvh,
    pub narrow_phase: NarrowPhase,
    pub bodies: RigidBodySet,
    pub colliders: ColliderSet,
    pub impulse_joints: ImpulseJointSet,
    pub multibody_joints: MultibodyJointSet,
    /// Always empty (the robots have no soft bodies): not part of the serialized state, so a
    /// forged state cannot smuggle particles in (found by fuzzing: a forged set aborted rapier).
    #[serde(skip)]
    pub soft_bodies: SoftBodySet,
    pub ccd: CCDSolver,
    #[serde(skip)]
    pipeline: Pipeline,
}

impl World {
    /// An empty world with this gravity (m/s², y up) and these integration parameters.
    pub fn new(gravity: Vector, params: IntegrationParameters) -> World {
        World {
            gravity,
            params,
            islands: IslandManager::new(),
            broad_phase: BroadPhaseBvh::new(),
            narrow_phase: NarrowPhase::new(),
            bodies: RigidBodySet::new(),
            colliders: ColliderSet::new(),
            impulse_joints: ImpulseJointSet::new(),
            multibody_joints: MultibodyJointSet::new(),
            soft_bodies: SoftBodySet::new(),
            ccd: CCDSolver::new(),
            pipeline: Pipeline::default(),
        }
    }

    /// One physics step of `params.dt`.
    pub fn step(&mut self) {
        self.pipeline.0.step(
            self.gravity,
            &self.params,
            &mut self.islands,
            &mut self.broad_phase,
            &mut self.narrow_phase,
            &mut self.bodies,
            &mut self.colliders,
            &mut self.impulse_joints,
            &mut self.multibody_joints,
            &mut self.soft_bodies,
            &mut self.ccd,
            &(),
            &(),
        );
    }

    /// Copies the motion of the bodies `handles` from `from`, a world decoded from untrusted
    /// bytes, into the same handles of this freshly built one ([`World::motion`]).
    pub fn copy_motion(
        &mut self,
        from: &World,
        handles: impl IntoIterator<Item = RigidBodyHandle>,
    ) -> Result<(), String> {
        for h in handles {
            let m = from.motion(h)?;
            self.set_motion(h, &m)?;
        }
        Ok(())
    }

    /// The motion of body `h`, checked: finite, a unit rotation. Only public,
    /// generation-checked accessors are used, so an untrusted world's internal bookkeeping
    /// (which cannot be validated) is never read.
    pub fn motion(&self, h: RigidBodyHandle) -> Result<BodyMotion, String> {
        let b = self.bodies.get(h).ok_or("a body of the model is missing")?;
        let m = BodyMotion {
            pose: *b.position(),
            linvel: b.linvel(),
            angvel: b.angvel(),
            force: b.user_force(),
            torque: b.user_torque(),
        };
        let vectors = [m.pose.translation, m.linvel, m.angvel, m.force, m.torque];
        if !(vectors.iter().all(|v| v.is_finite()) && m.pose.rotation.is_finite()) {
            return Err("a body has a non-finite pose, velocity or force".into());
        }
        // Finite is not enough: a forged 1e38 overflows inside the solver (found by fuzzing).
        if m.linvel.length() > MAX_SPEED
            || m.angvel.length() > MAX_ANGULAR_SPEED
            || m.force.length().max(m.torque.length()) > MAX_FORCE
        {
            return Err("a body has an implausible velocity or applied force".into());
        }
        if (m.pose.rotation.length() - 1.0).abs() > 1e-3 {
            return Err("a body's rotation is not a unit quaternion".into());
        }
        Ok(m)
    }

    /// Puts body `h` into motion `m` (pose, velocities, user force and torque).
    pub fn set_motion(&mut self, h: RigidBodyHandle, m: &BodyMotion) -> Result<(), String> {
        let b = self
            .bodies
            .get_mut(h)
            .ok_or("internal error: body missing")?;
        b.set_position(m.pose, true);
        b.set_linvel(m.linvel, true);
        b.set_angvel(m.angvel, true);
        b.reset_forces(true);
        b.reset_torques(true);
        b.add_force(m.force, true);
        b.add_torque(m.torque, true);
        Ok(())
    }
}

/// Plausibility bounds of a restored state, far beyond anything the plants reach (the
/// wheeled robot drives at 2.5 m/s, wheels spin at 15 rad/s, the hand's servos at 5 rad/s).
pub(crate) const MAX_SPEED: f32 = 1e3;
/// See [`MAX_SPEED`]; rad/s, also for joint velocities.
pub(crate) const MAX_ANGULAR_SPEED: f32 = 1e4;
/// See [`MAX_SPEED`]; N and N·m of user forces and torques.
pub(crate) const MAX_FORCE: f32 = 1e7;

/// What [`World::motion`] reads of a rigid body.
pub(crate) struct BodyMotion {
    pub pose: Pose,
    pub linvel: Vector,
    pub angvel: Vector,
    pub force: Vector,
    pub torque: Vector,
}

/// `Model::adopt_foreign` of a plant: `rebuild` is the world rebuild of the simulation, `None`
/// before initialization (nothing to rebuild).
pub(crate) fn adopt_rebuilt(rebuild: Option<Result<(), String>>) -> Result<Option<String>, String> {
    match rebuild {
        Some(r) => r.map(|()| Some(REBUILT_NOTE.into())),
        None => Ok(None),
    }
}

/// The note of a plant state restored from bytes this process did not write.
const REBUILT_NOTE: &str = "the state was not serialized by this process, so \
    rapier's internal bookkeeping in it cannot be trusted: the physics world was rebuilt from \
    the bodies' poses, velocities and joint coordinates (contact impulses are not carried \
    over); the continuation is physically the same but not bit-identical to the original's";
