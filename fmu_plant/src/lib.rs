//! Robot plant FMUs simulated with rapier3d: `WheeledRobot` (LpzRobots' Nimm4 in its arena) and
//! `Hand` (15 position-servo joints onto which objects are dropped).

pub mod hand;
pub mod noise;
mod param_range;
pub mod wheeled;
mod world;

fmi2::export_fmus!(wheeled::WheeledRobot, hand::Hand);
