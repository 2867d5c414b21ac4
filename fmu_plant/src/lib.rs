//! Robot plant FMUs simulated with rapier3d: `WheeledRobot` (LpzRobots' Nimm4 in its arena) and
//! `Hand` (15 position-servo joints onto which objects are dropped).
//!
//! Each model is its plain simulation (`wheeled`, `hand`: usable without FMI) beside its FMI
//! face (`wheeled_fmi`, `hand_fmi`), following the layout of `fmi2::variables`.

pub mod hand;
pub mod hand_fmi;
pub mod noise;
pub mod wheeled;
pub mod wheeled_fmi;
mod world;

fmi2::export_fmus!(wheeled_fmi::WheeledRobot, hand_fmi::Hand);
