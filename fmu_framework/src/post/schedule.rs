//! When the learner learns and decides: the learning schedule (passive, learning with decaying
//! rates, greedy) and the decision clock, both in the FMU's own time τ.

use serde::{Deserialize, Serialize};

/// The learning schedule of Sec. 5.1, in the FMU's own time τ (seconds since its start time):
/// passive before `t_passive_end`; learning at `beta0`, `exploration0` until `t_decay_start`;
/// both fall linearly to 0 at `t_learn_end`; afterwards greedy, no learning.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearningSchedule {
    pub t_passive_end: f64,
    pub t_decay_start: f64,
    pub t_learn_end: f64,
    pub beta0: f64,
    pub exploration0: f64,
}

/// Phase of the [`LearningSchedule`] at some time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Framework passive (p = 1), no decisions.
    Passive,
    /// Deciding and learning.
    Learning,
    /// Deciding greedily, no learning.
    Greedy,
}

impl LearningSchedule {
    /// The phase at τ. `tol` absorbs float drift of accumulated communication points: a time
    /// within `tol` below a border counts as having reached it.
    pub fn phase(&self, tau: f64, tol: f64) -> Phase {
        if tau + tol < self.t_passive_end {
            Phase::Passive
        } else if tau + tol < self.t_learn_end {
            Phase::Learning
        } else {
            Phase::Greedy
        }
    }

    /// `(β, exploration)` at τ (0, 0 when passive or greedy).
    pub fn rates(&self, tau: f64, tol: f64) -> (f64, f64) {
        match self.phase(tau, tol) {
            Phase::Passive | Phase::Greedy => (0.0, 0.0),
            Phase::Learning => {
                if tau <= self.t_decay_start {
                    (self.beta0, self.exploration0)
                } else {
                    // t_decay_start < τ < t_learn_end here, so the span is > 0.
                    let f = ((self.t_learn_end - tau) / (self.t_learn_end - self.t_decay_start))
                        .clamp(0.0, 1.0);
                    (self.beta0 * f, self.exploration0 * f)
                }
            }
        }
    }
}

/// Decides when decisions are due: at `anchor + n · interval`, n = 0, 1, ... The due times are
/// products, never sums, so no drift accumulates; a step that jumps over several due times
/// decides once and skips the missed ones.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecisionClock {
    pub anchor: f64,
    pub interval: f64,
    /// Index of the next due time.
    pub next: u64,
}

impl DecisionClock {
    /// A clock whose first decision is due at `anchor`.
    pub fn new(anchor: f64, interval: f64) -> Self {
        DecisionClock {
            anchor,
            interval,
            next: 0,
        }
    }

    /// The next due time.
    pub fn next_time(&self) -> f64 {
        self.anchor + self.next as f64 * self.interval
    }

    /// True (and advances) if a decision is due at τ; `tol` as in [`LearningSchedule::phase`].
    pub fn due(&mut self, tau: f64, tol: f64) -> bool {
        if tau + tol >= self.next_time() {
            let n = ((tau + tol - self.anchor) / self.interval).floor();
            self.next = (n.max(0.0) as u64 + 1).max(self.next + 1);
            true
        } else {
            false
        }
    }
}
