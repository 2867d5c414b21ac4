//! The four-wheeled robot (LpzRobots' Nimm4) as the `WheeledRobot` FMU.
//!
//! [`WheeledSim`] is the plain simulation (tests and benches use it without FMI);
//! [`WheeledRobot`] wraps it as an [`fmi2::Model`]. Variables follow the name contract:
//! inputs `motor[1..4]` (FL, FR, RL, RR); outputs `wheel_velocity[1..4]`, `goal_angle`, `x`, `y`,
//! `heading`, `speed`, `forward_speed`, `yaw_rate`, `goal_index`, `goals_reached`, `collision`,
//! `wheel_load[1..4]`.

mod fmi;
mod params;
mod sim;

pub use fmi::{vars, Vars, WheeledRobot};
pub use params::{limits, DefectMode, WheeledParams};
pub use sim::{
    wrap_deg, WheeledOutputs, WheeledSim, BODY_HEIGHT, WHEELS, WHEEL_OFFSETS, WHEEL_RADIUS,
};
