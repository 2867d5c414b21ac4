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
}
