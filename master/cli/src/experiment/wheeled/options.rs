//! The options of `master experiment wheeled`, their defaults, and the identity that decides
//! whether parts merge.

use super::setups::SETUPS;
use crate::experiment::{parts, CommonOptions};
use master::{Error, Result};
use serde_json::json;

/// Trials per setup unless `--trials` says otherwise (the paper: 25).
pub const TRIALS: usize = 25;
/// Adaptation phase (s) unless `--adapt` says otherwise.
pub const ADAPT_S: f64 = 60.0;
/// Learning phase (s) unless `--learn` says otherwise.
pub const LEARN_S: f64 = 300.0;
/// Each task (s) unless `--task` says otherwise.
pub const TASK_S: f64 = 600.0;

/// The setups run unless `--setups` says otherwise.
pub fn default_setups() -> Vec<String> {
    SETUPS[..3].iter().map(|s| s.to_string()).collect()
}

/// Options of `master experiment wheeled`.
#[derive(Clone, Debug)]
pub struct WheeledOptions {
    pub common: CommonOptions,
    pub setups: Vec<String>,
    /// Adaptation (framework passive), learning and task durations in seconds.
    pub adapt: f64,
    pub learn: f64,
    pub task: f64,
    /// `goal_timeout` during adaptation and learning (the paper: 50 s).
    pub learn_goal_timeout: f64,
    /// Trace sampling: one CSV row every this many macro steps.
    pub trace_every: u64,
}

impl Default for WheeledOptions {
    fn default() -> Self {
        WheeledOptions {
            common: CommonOptions::defaults("wheeled", TRIALS),
            setups: default_setups(),
            adapt: ADAPT_S,
            learn: LEARN_S,
            task: TASK_S,
            learn_goal_timeout: 50.0,
            trace_every: 5,
        }
    }
}

/// Everything that decides a trial's numbers: parts merge only when these are equal.
pub fn identity(o: &WheeledOptions) -> serde_json::Value {
    let c = &o.common;
    json!({"experiment": "wheeled", "seed": c.seed, "setups": o.setups,
           "overrides": c.overrides, "replace": crate::experiment::replace_identity(&c.replace),
           "adapt_s": o.adapt, "learn_s": o.learn, "task_s": o.task,
           "learn_goal_timeout_s": o.learn_goal_timeout, "trace_every": o.trace_every})
}

pub(super) fn from_identity(v: &serde_json::Value) -> Result<WheeledOptions> {
    let bad = |k: &str| Error::system(format!("part.json: \"{k}\" missing or malformed"));
    let f = |k: &str| v[k].as_f64().ok_or_else(|| bad(k));
    let mut o = WheeledOptions {
        setups: parts::strings(v, "setups")?,
        adapt: f("adapt_s")?,
        learn: f("learn_s")?,
        task: f("task_s")?,
        learn_goal_timeout: f("learn_goal_timeout_s")?,
        trace_every: v["trace_every"]
            .as_u64()
            .ok_or_else(|| bad("trace_every"))?,
        ..WheeledOptions::default()
    };
    o.common.seed = v["seed"].as_u64().ok_or_else(|| bad("seed"))?;
    o.common.overrides = parts::strings(v, "overrides")?;
    Ok(o)
}
