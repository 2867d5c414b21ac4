//! The FMI face of the hand: the `Hand` variable table and its [`Model`] hooks over
//! [`HandSim`].

use super::{limits, HandParams, HandSim, N_JOINTS};
use crate::world::adopt_rebuilt;
use fmi2::{
    indexed, BoolVar, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar,
    SpecBuilder, Values,
};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Typed handles of the `Hand` variables (static, not part of the FMU state).
pub struct HandVars {
    pub motor: Vec<RealVar>,
    pub angle: Vec<RealVar>,
    pub object_present: BoolVar,
    pub objects_dropped: IntVar,
    pub objects_placed: IntVar,
    pub physics_step: RealVar,
    pub noise: RealVar,
    pub seed: IntVar,
    pub joint_range: RealVar,
    pub servo_gain: RealVar,
    pub servo_max_speed: RealVar,
    pub servo_torque: RealVar,
    pub solver_substeps: IntVar,
    pub segment_density: RealVar,
    pub drop_start: RealVar,
    pub drops_enabled: BoolVar,
    pub drop_delay: RealVar,
    pub objects_per_trial: IntVar,
    pub hold_time: RealVar,
    pub place_window: RealVar,
    pub ball_radius: RealVar,
    pub ball_mass: RealVar,
    pub drop_height: RealVar,
    pub drop_offset: RealVar,
}

fn build() -> (ModelSpec, HandVars) {
    use Causality::*;
    let d = HandParams::default();
    let mut b = SpecBuilder::new(
        "Hand",
        "Anthropomorphic hand with 15 position-servo joints (rapier3d) onto whose palm spheres are dropped",
    );
    b.default_experiment(0.0, 600.0, 0.1);
    let motor = indexed("motor", N_JOINTS)
        .iter()
        .map(|n| {
            b.real(n, Input, "Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled")
                .real_start(-1.0)
        })
        .collect();
    let angle = indexed("angle", N_JOINTS)
        .iter()
        .map(|n| {
            b.real(
                n,
                Output,
                "Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise",
            )
            // At the start time: straight (-1) plus the first noise sample.
            .calculated_from(&["noise", "seed"])
            .real()
        })
        .collect();
    let object_present = b
        .boolean(
            "object_present",
            Output,
            "A ball is inside the hand's volume (the framework's trigger)",
        )
        .bool_start(false);
    let objects_dropped = b
        .integer("objects_dropped", Output, "Number of balls dropped so far")
        .int_start(0);
    let objects_placed = b
        .integer(
            "objects_placed",
            Output,
            "Number of balls that came to rest on the palm within place_window",
        )
        .int_start(0);
    let physics_step = b
        .real(
            "physics_step",
            Parameter,
            "Internal physics step; h must be a whole multiple",
        )
        .unit("s")
        .range(limits::PHYSICS_STEP.0, limits::PHYSICS_STEP.1)
        .real_start(d.physics_step);
    let noise = b
        .real(
            "noise",
            Parameter,
            "Colored sensor noise amplitude sigma (tau = 0.1)",
        )
        .tunable()
        .range(limits::NOISE.0, limits::NOISE.1)
        .real_start(d.noise);
    let seed = b
        .integer(
            "seed",
            Parameter,
            "Seed of the sensor noise and the drop offsets",
        )
        .int_start(d.seed as i32);
    let joint_range = b
        .real(
            "joint_range",
            Parameter,
            "Joint range from straight (0) to fully curled",
        )
        .unit("deg")
        .range(limits::JOINT_RANGE.0, limits::JOINT_RANGE.1)
        .real_start(d.joint_range_deg);
    let servo_gain = b
        .real(
            "servo_gain",
            Parameter,
            "Position servo: target joint velocity = gain * angle error",
        )
        .unit("1/s")
        .range(limits::SERVO_GAIN.0, limits::SERVO_GAIN.1)
        .real_start(d.servo_gain);
    let servo_max_speed = b
        .real(
            "servo_max_speed",
            Parameter,
            "Largest joint velocity the servo commands",
        )
        .unit("rad/s")
        .range(limits::SERVO_MAX_SPEED.0, limits::SERVO_MAX_SPEED.1)
        .real_start(d.servo_max_speed);
    let servo_torque = b
        .real(
            "servo_torque",
            Parameter,
            "Torque limit of each joint motor",
        )
        .unit("N.m")
        .range(limits::SERVO_TORQUE.0, limits::SERVO_TORQUE.1)
        .real_start(d.servo_torque);
    let solver_substeps = b
        .integer(
            "solver_substeps",
            Parameter,
            "rapier solver substeps per physics step",
        )
        .range(
            limits::SOLVER_SUBSTEPS.0 as f64,
            limits::SOLVER_SUBSTEPS.1 as f64,
        )
        .int_start(d.solver_substeps);
    let segment_density = b
        .real(
            "segment_density",
            Parameter,
            "Density of the finger segments (palm fixed)",
        )
        .range(limits::SEGMENT_DENSITY.0, limits::SEGMENT_DENSITY.1)
        .real_start(d.segment_density);
    let drop_start = b
        .real(
            "drop_start",
            Parameter,
            "Drops begin at this time (the experiments' settle time)",
        )
        .tunable()
        .unit("s")
        .range(limits::TIMES.0, limits::TIMES.1)
        .real_start(d.drop_start);
    let drops_enabled = b
        .boolean("drops_enabled", Parameter, "Whether balls are dropped")
        .tunable()
        .bool_start(d.drops_enabled);
    let drop_delay = b
        .real(
            "drop_delay",
            Parameter,
            "Time the hand must be empty before the next drop",
        )
        .unit("s")
        .range(limits::TIMES.0, limits::TIMES.1)
        .real_start(d.drop_delay);
    let objects_per_trial = b
        .integer(
            "objects_per_trial",
            Parameter,
            "Number of drops in a trial (one run)",
        )
        .range(
            limits::OBJECTS_PER_TRIAL.0 as f64,
            limits::OBJECTS_PER_TRIAL.1 as f64,
        )
        .int_start(d.objects_per_trial);
    let hold_time = b
        .real(
            "hold_time",
            Parameter,
            "A ball is removed this long after its drop",
        )
        .unit("s")
        .range(limits::TIMES.0, limits::TIMES.1)
        .real_start(d.hold_time);
    let place_window = b
        .real(
            "place_window",
            Parameter,
            "A ball counts as placed if at rest on the palm within this time of its drop",
        )
        .unit("s")
        .range(limits::TIMES.0, limits::TIMES.1)
        .real_start(d.place_window);
    let ball_radius = b
        .real("ball_radius", Parameter, "Radius of the dropped sphere")
        .range(limits::BALL_RADIUS.0, limits::BALL_RADIUS.1)
        .real_start(d.ball_radius);
    let ball_mass = b
        .real("ball_mass", Parameter, "Mass of the dropped sphere")
        .range(limits::BALL_MASS.0, limits::BALL_MASS.1)
        .real_start(d.ball_mass);
    let drop_height = b
        .real(
            "drop_height",
            Parameter,
            "Height of the ball's centre above the palm's top face at the drop",
        )
        .range(limits::DROP_HEIGHT.0, limits::DROP_HEIGHT.1)
        .real_start(d.drop_height);
    let drop_offset = b
        .real(
            "drop_offset",
            Parameter,
            "Largest horizontal drop offset from the palm's centre (uniform, x and z)",
        )
        .range(limits::DROP_OFFSET.0, limits::DROP_OFFSET.1)
        .real_start(d.drop_offset);
    let vars = HandVars {
        motor,
        angle,
        object_present,
        objects_dropped,
        objects_placed,
        physics_step,
        noise,
        seed,
        joint_range,
        servo_gain,
        servo_max_speed,
        servo_torque,
        solver_substeps,
        segment_density,
        drop_start,
        drops_enabled,
        drop_delay,
        objects_per_trial,
        hold_time,
        place_window,
        ball_radius,
        ball_mass,
        drop_height,
        drop_offset,
    };
    (b.finish(), vars)
}

static SPEC: OnceLock<(ModelSpec, HandVars)> = OnceLock::new();

/// The `Hand` variable handles.
pub fn vars() -> &'static HandVars {
    &SPEC.get_or_init(build).1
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

    /// The parameters as set in `values`.
    pub fn params_from(values: &Values) -> HandParams {
        let v = vars();
        HandParams {
            physics_step: values.real(v.physics_step),
            noise: values.real(v.noise),
            seed: values.int(v.seed) as i64,
            joint_range_deg: values.real(v.joint_range),
            servo_gain: values.real(v.servo_gain),
            servo_max_speed: values.real(v.servo_max_speed),
            servo_torque: values.real(v.servo_torque),
            solver_substeps: values.int(v.solver_substeps),
            segment_density: values.real(v.segment_density),
            drop_start: values.real(v.drop_start),
            drops_enabled: values.bool(v.drops_enabled),
            drop_delay: values.real(v.drop_delay),
            objects_per_trial: values.int(v.objects_per_trial),
            hold_time: values.real(v.hold_time),
            place_window: values.real(v.place_window),
            ball_radius: values.real(v.ball_radius),
            ball_mass: values.real(v.ball_mass),
            drop_height: values.real(v.drop_height),
            drop_offset: values.real(v.drop_offset),
        }
    }

    fn read_motors(values: &Values) -> [f64; N_JOINTS] {
        let v = vars();
        std::array::from_fn(|i| values.real(v.motor[i]))
    }

    fn write_outputs(sim: &mut HandSim, values: &mut Values) {
        let v = vars();
        let x = sim.sense();
        for (i, &xi) in x.iter().enumerate() {
            values.set_real(v.angle[i], xi);
        }
        values.set_bool(v.object_present, sim.object_present());
        values.set_int(v.objects_dropped, sim.objects_dropped());
        values.set_int(v.objects_placed, sim.objects_placed());
    }

    fn log_events(sim: &mut HandSim, ctx: &Context) {
        for (t, e) in sim.take_events() {
            ctx.log.log("logEvents", &format!("t = {t:.2}: {e:?}"));
        }
    }
}

impl Model for Hand {
    fn spec() -> &'static ModelSpec {
        &SPEC.get_or_init(build).0
    }

    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        Ok(Hand { sim: None })
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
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
        let mut sim = HandSim::new(Self::params_from(values), start_time)?;
        sim.set_motors(&Self::read_motors(values));
        Self::write_outputs(&mut sim, values);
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
        let v = vars();
        sim.set_tunable(
            values.real(v.noise),
            values.real(v.drop_start),
            values.bool(v.drops_enabled),
        )?;
        // Check h before touching the state, so a rejected step leaves the instance as it was.
        sim.steps_in(h)?;
        sim.set_motors(&Self::read_motors(values));
        sim.advance(h)?;
        Self::log_events(sim, ctx);
        Self::write_outputs(sim, values);
        Ok(())
    }
}
