//! The `master` program on top of the master library: the command line ([`cli`]) and the
//! paper's experiments ([`experiment`]: the wheeled robot and the hand, their sweeps, merges of
//! trial parts, reports and figures). The library knows FMUs and systems; what a goal, a hand
//! or a Q-table is, only this package knows.

pub mod cli;
pub mod experiment;
pub mod logging;
pub mod signals;
pub mod table;
