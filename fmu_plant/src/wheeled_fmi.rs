//! The FMI face of the wheeled robot: the `WheeledRobot` FMU over [`WheeledSim`].
//!
//! Its variables are three groups declared in this order: [`WheeledInputs`] (`motor[1..4]`,
//! FL, FR, RL, RR), [`WheeledOutputs`] (`wheel_velocity[1..4]`, `goal_angle`, `x`, `y`,
//! `heading`, `speed`, `forward_speed`, `yaw_rate`, `goal_index`, `goals_reached`, `collision`,
//! `wheel_load[1..4]`), [`WheeledParams`] and the calculated parameters [`WheeledArena`]
//! (`wheels`, `goal_x[1..4]`, `goal_y[1..4]`, `obstacle_x[1..4]`, ..., computed at
//! initialization).

use std::sync::OnceLock;

use crate::wheeled::{WheeledArena, WheeledOutputs, WheeledParams, WheeledSim, WHEELS};
use crate::world::adopt_rebuilt;
use fmi2::{Context, Model, ModelError, ModelSpec, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};

/// The inputs of `WheeledRobot`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct WheeledInputs {
    /// wheel command in [-1, 1] (saturated); FL, FR, RL, RR
    #[fmi(start = 0.0)]
    pub motor: [f64; WHEELS],
}

/// The description and typed handles of `WheeledRobot`: inputs, outputs, parameters and the
/// calculated parameters of the arena ([`WheeledArena`]).
pub type WheeledTable = fmi2::Table<WheeledInputs, WheeledOutputs, WheeledParams, (), WheeledArena>;

fn build() -> WheeledTable {
    let mut b = SpecBuilder::new(
        "WheeledRobot",
        "LpzRobots' Nimm4 four-wheeled robot in a 32 x 32 walled arena with four goals (rapier3d)",
    );
    b.default_experiment(0.0, 600.0, 0.1);
    fmi2::Table::new(b, WHEELS)
}

/// The description and typed handles of `WheeledRobot`'s variables, built once.
pub fn vars() -> &'static WheeledTable {
    static CELL: OnceLock<WheeledTable> = OnceLock::new();
    CELL.get_or_init(build)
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

    /// Reads the parameters from `values`. Their ranges are not checked again: the export
    /// layer did when they were set.
    pub fn params_from(values: &Values) -> Result<WheeledParams, ModelError> {
        WheeledParams::try_read(values, &vars().params)
            .map_err(|e| ModelError::error(format!("parameter {e}")))
    }

    fn motors(values: &Values) -> [f64; WHEELS] {
        WheeledInputs::read(values, &vars().inputs).motor
    }
}

impl Model for WheeledRobot {
    fn spec() -> &'static ModelSpec {
        &vars().spec
    }

    fn check_restored(&self, values: &Values) -> Result<(), String> {
        // A restored store came through no setter, so its parameters get the set-time check
        // here: the steps after it apply the tunable ones unchecked.
        Self::params_from(values)
            .map_err(|e| e.message)?
            .check()
            .map_err(|e| format!("parameter {e}"))?;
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
        params.arena().write(values, &vars().calculated);
        let mut sim = WheeledSim::new(params).map_err(ModelError::error)?;
        sim.set_motors(Self::motors(values))
            .map_err(ModelError::error)?;
        sim.outputs().write(values, &vars().outputs);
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
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("do_step before initialization"))?;
        sim.apply_tunables(&Self::params_from(values)?);
        sim.set_motors(Self::motors(values))
            .map_err(ModelError::error)?;
        sim.step(h).map_err(ModelError::error)?;
        sim.outputs().write(values, &vars().outputs);
        Ok(())
    }
}
