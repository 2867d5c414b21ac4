//! The FMI face of the hand: the `Hand` FMU over [`HandSim`].
//!
//! Its variables are three groups declared in this order: [`HandInputs`] (`motor[1..15]`,
//! position servo commands, −1 = open), [`HandOutputs`] (`angle[1..15]`, normalized joint
//! angles + colored noise, `object_present`, `objects_dropped`, `objects_placed`,
//! `objects_lost`, the ball's `object_in_play` and centre `object_x/y/z`, every segment's pose
//! `segment_x/y/z[1..15]`, `segment_qw/qx/qy/qz[1..15]`), [`HandParams`] and the calculated
//! parameters [`HandGeometry`] (palm, digits, segments). Joints in the order of [`crate::hand`].

use crate::hand::{HandGeometry, HandParams, HandSim, N_JOINTS};
use crate::world::adopt_rebuilt;
use fmi2::{Context, Model, ModelError, ModelSpec, SpecBuilder, Values, Variables};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The inputs of `Hand`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct HandInputs {
    /// Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled
    #[fmi(start = -1.0)]
    pub motor: [f64; N_JOINTS],
}

/// The outputs of `Hand`.
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct HandOutputs {
    /// Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise
    // At the start time: straight (-1) plus the first noise sample.
    #[fmi(calculated_from = ["noise", "seed"])]
    pub angle: [f64; N_JOINTS],
    /// A ball is inside the hand's volume (the framework's trigger)
    #[fmi(start = false)]
    pub object_present: bool,
    /// Number of balls dropped so far
    #[fmi(start = 0)]
    pub objects_dropped: i32,
    /// Number of balls that came to rest on the palm within place_window
    #[fmi(start = 0)]
    pub objects_placed: i32,
    /// Number of balls that fell below the palm (lost)
    #[fmi(start = 0)]
    pub objects_lost: i32,
    /// A ball is in play (dropped and not yet removed)
    #[fmi(start = false)]
    pub object_in_play: bool,
    /// x of the centre of the ball in play (0 when none); the palm spans -0.9..0.9
    #[fmi(start = 0.0)]
    pub object_x: f64,
    /// Height of the centre of the ball in play (0 when none); the palm's top is at 0.15
    #[fmi(start = 0.0)]
    pub object_y: f64,
    /// z of the centre of the ball in play (0 when none); the fingers leave the palm at z = 0.9
    #[fmi(start = 0.0)]
    pub object_z: f64,
    /// x of segment i's proximal joint (the segment's origin; joint order), palm frame y up
    // The poses a replay draws (segments as capsules from the origin along
    // digit_axis * segment_length, turned by the quaternion).
    #[fmi(calculated_from = [])]
    pub segment_x: [f64; N_JOINTS],
    /// y (height) of segment i's proximal joint
    #[fmi(calculated_from = [])]
    pub segment_y: [f64; N_JOINTS],
    /// z of segment i's proximal joint
    #[fmi(calculated_from = [])]
    pub segment_z: [f64; N_JOINTS],
    /// w of segment i's orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)
    #[fmi(calculated_from = [])]
    pub segment_qw: [f64; N_JOINTS],
    /// x of segment i's orientation quaternion
    #[fmi(calculated_from = [])]
    pub segment_qx: [f64; N_JOINTS],
    /// y of segment i's orientation quaternion
    #[fmi(calculated_from = [])]
    pub segment_qy: [f64; N_JOINTS],
    /// z of segment i's orientation quaternion
    #[fmi(calculated_from = [])]
    pub segment_qz: [f64; N_JOINTS],
}

impl HandOutputs {
    /// What `sim` reports now; reading the sensors advances the noise by one sample.
    fn sense(sim: &mut HandSim) -> Self {
        let ball = sim.ball_position();
        let c = ball.unwrap_or([0.0; 3]);
        let poses = sim.segment_poses();
        let pos = |k: usize| poses.map(|p| p.position[k]);
        let rot = |k: usize| poses.map(|p| p.rotation[k]);
        HandOutputs {
            segment_x: pos(0),
            segment_y: pos(1),
            segment_z: pos(2),
            segment_qw: rot(0),
            segment_qx: rot(1),
            segment_qy: rot(2),
            segment_qz: rot(3),
            angle: sim.sense(),
            object_present: sim.object_present(),
            objects_dropped: sim.objects_dropped(),
            objects_placed: sim.objects_placed(),
            objects_lost: sim.objects_lost(),
            object_in_play: ball.is_some(),
            object_x: c[0],
            object_y: c[1],
            object_z: c[2],
        }
    }
}

/// The description and typed handles of `Hand` (static, not part of the FMU state).
pub type HandTable = fmi2::Table<HandInputs, HandOutputs, HandParams, (), HandGeometry>;

fn build() -> HandTable {
    let mut b = SpecBuilder::new(
        "Hand",
        "Anthropomorphic hand with 15 position-servo joints (rapier3d) onto whose palm spheres are dropped",
    );
    b.default_experiment(0.0, 600.0, 0.1);
    fmi2::Table::new(b, N_JOINTS)
}

/// The `Hand` description and variable handles, built once.
pub fn vars() -> &'static HandTable {
    static TABLE: OnceLock<HandTable> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// The FMU `Hand`: the simulation is built at initialization from the parameters.
#[derive(Clone, Serialize, Deserialize)]
pub struct Hand {
    sim: Option<HandSim>,
}

impl Hand {
    /// The simulation (after initialization).
    pub fn sim(&self) -> Option<&HandSim> {
        self.sim.as_ref()
    }

    /// The parameters as set in `values`. Their ranges are not checked again: the export layer
    /// did when they were set.
    pub fn params_from(values: &Values) -> HandParams {
        HandParams::read(values, &vars().params)
    }

    fn read_motors(values: &Values) -> [f64; N_JOINTS] {
        HandInputs::read(values, &vars().inputs).motor
    }

    fn log_events(sim: &mut HandSim, ctx: &Context) {
        for (t, e) in sim.take_events() {
            ctx.log.log("logEvents", &format!("t = {t:.2}: {e:?}"));
        }
    }
}

impl Model for Hand {
    fn spec() -> &'static ModelSpec {
        &vars().spec
    }

    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        Ok(Hand { sim: None })
    }

    fn check_restored(&self, values: &Values) -> Result<(), String> {
        // A restored store came through no setter, so its parameters get the set-time check
        // here: the steps after it apply the tunable ones unchecked.
        Self::params_from(values)
            .check()
            .map_err(|e| format!("parameter {e}"))?;
        self.sim.as_ref().map_or(Ok(()), HandSim::check_restored)
    }

    fn adopt_foreign(&mut self, _values: &Values) -> Result<Option<String>, String> {
        adopt_rebuilt(self.sim.as_mut().map(HandSim::rebuild_world))
    }

    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        HandGeometry::of_hand().write(values, &vars().calculated);
        let mut sim = HandSim::new(Self::params_from(values), start_time)?;
        sim.set_motors(&Self::read_motors(values));
        HandOutputs::sense(&mut sim).write(values, &vars().outputs);
        self.sim = Some(sim);
        Ok(())
    }

    fn do_step(
        &mut self,
        _t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| ModelError::error("Hand: do_step before initialization"))?;
        // Check h before touching the state, so a rejected step leaves the instance as it was.
        sim.steps_in(h)?;
        sim.apply_tunables(&Self::params_from(values));
        sim.set_motors(&Self::read_motors(values));
        sim.advance(h)?;
        Self::log_events(sim, ctx);
        HandOutputs::sense(sim).write(values, &vars().outputs);
        Ok(())
    }
}
