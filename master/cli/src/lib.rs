//! The `master` program on top of the master library: the command line ([`cli`]) and the
//! paper's experiments ([`experiment`]: the wheeled robot and the hand, their sweeps, merges of
//! trial parts, reports and figures). The library knows FMUs and systems; what a goal, a hand
//! or a Q-table is, only this package knows. The result pages (experiment index, replays, signal
//! viewer) are in [`pages`].

pub mod cli;
pub mod experiment;
pub mod isolate_args;
pub mod layout;
pub mod logging;
pub mod pages;
pub mod run_args;
pub mod signals;
pub mod table;
