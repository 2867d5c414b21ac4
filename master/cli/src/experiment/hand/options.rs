//! The hand experiment's options, their defaults, and what of them decides a trial's numbers.

use crate::experiment::{parts, CommonOptions};
use master::{Error, Result};
use serde_json::json;

/// The two setups, in the order of the packaged systems `hand_<setup>`.
pub const SETUPS: [&str; 2] = ["framework", "direct"];

/// Placement trials per setup unless `--trials` says otherwise.
pub const TRIALS: usize = 10;
/// Objects dropped per trial unless `--objects` says otherwise.
pub const OBJECTS: usize = 10;
/// Settling time before the first drop (s) unless `--settle` says otherwise.
pub const SETTLE_S: f64 = 300.0;
/// Transparency window (s) unless `--window` says otherwise.
pub const WINDOW_S: f64 = 180.0;

/// Options of `master experiment hand`.
#[derive(Clone, Debug)]
pub struct HandOptions {
    /// Placement trials `first_trial..first_trial + trials` (`--trial-range`) and the rest.
    pub common: CommonOptions,
    /// Objects dropped per trial.
    pub objects: usize,
    /// Settling time before the first drop (s).
    pub settle: f64,
    /// Transparency: length of the window before and after switching the framework on (s).
    pub window: f64,
    /// Transparency: measured in trials `0..transparency_trials` (those of them that run).
    pub transparency_trials: usize,
    /// Transparency: the 1-based channel k of `A[k,k]` (6 = the index finger's distal joint).
    pub channel: usize,
}

impl Default for HandOptions {
    fn default() -> Self {
        HandOptions {
            common: CommonOptions::defaults("hand", TRIALS),
            objects: OBJECTS,
            settle: SETTLE_S,
            window: WINDOW_S,
            transparency_trials: 3,
            channel: 6,
        }
    }
}

/// The controller's model entry the transparency check follows: `ctrl.A[k,k]`.
pub(super) fn model_entry(o: &HandOptions) -> String {
    format!("ctrl.A[{k},{k}]", k = o.channel)
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &HandOptions) -> serde_json::Value {
    let c = &o.common;
    json!({"experiment": "hand", "seed": c.seed, "objects": o.objects, "settle_s": o.settle,
           "window_s": o.window, "transparency_trials": o.transparency_trials,
           "channel": o.channel, "overrides": c.overrides,
           "replace": crate::experiment::replace_identity(&c.replace)})
}

pub(super) fn from_identity(v: &serde_json::Value) -> Result<HandOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let u = |k: &str| v[k].as_u64().ok_or_else(|| bad(k));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    let mut o = HandOptions {
        objects: u("objects")? as usize,
        settle: f("settle_s")?,
        window: f("window_s")?,
        transparency_trials: u("transparency_trials")? as usize,
        channel: u("channel")? as usize,
        ..HandOptions::default()
    };
    o.common.seed = u("seed")?;
    o.common.overrides = parts::strings(v, "overrides")?;
    Ok(o)
}

/// The transparency trials that a run of `o`'s placement trials includes.
pub(super) fn transparency_trials(o: &HandOptions) -> std::ops::Range<usize> {
    let c = &o.common;
    c.first_trial
        ..(c.first_trial + c.trials)
            .min(o.transparency_trials)
            .max(c.first_trial)
}
