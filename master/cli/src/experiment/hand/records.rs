//! The per-trial records: `placement_<setup>_trial<NN>.json` and
//! `transparency_trial<NN>.json` in `trials/`, and where the files of a trial are.

/// One placement trial (also its record `placement_<setup>_trial<NN>.json`).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementResult {
    pub setup: String,
    pub trial: usize,
    pub dropped: f64,
    pub placed: f64,
    /// The hand's geometry as the plant gave it (its calculated parameters, `joint_range`,
    /// `ball_radius`, by name with the index: `segment_length[1]`): what the replay draws.
    pub geometry: std::collections::BTreeMap<String, f64>,
}

/// The model entry before and after the framework is switched on.
#[derive(Clone, Debug)]
pub struct TransparencyResult {
    pub trial: usize,
    pub before: (f64, f64),
    pub after: (f64, f64),
    pub series: Vec<(f64, f64)>,
}

/// The record `transparency_trial<NN>.json`: the model entry's (mean, std) before and after
/// (its series is in the trial's CSV).
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TransparencyRecord {
    pub(super) trial: usize,
    pub(super) before: (f64, f64),
    pub(super) after: (f64, f64),
}
