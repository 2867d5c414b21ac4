//! The 15-joint hand (SPEC 4.3, 9.3; paper section 4) as the FMU `Hand`.
//!
//! [`HandSim`] is the plain simulation (usable without FMI); [`Hand`] implements
//! [`fmi2::Model`] over it. Inputs `motor[1..15]` (position servo commands, −1 = open),
//! outputs `angle[1..15]` (normalized joint angles + colored noise), `object_present`,
//! `objects_dropped`, `objects_placed`. Joint order: thumb (proximal, middle, distal), then
//! index, middle, ring and little finger, each proximal to distal.

mod fmi;
mod params;
mod sim;

pub use fmi::{vars, Hand, HandVars};
pub use params::{limits, HandParams};
pub use sim::{
    BallEvent, HandSim, HAND_VOLUME_HEIGHT, HAND_VOLUME_MARGIN, N_JOINTS, ON_PALM_TOLERANCE,
    PALM_HALF, PALM_TOP, REST_DURATION, REST_SPEED, SEGMENT_RADIUS,
};
