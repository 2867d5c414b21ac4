//! The Q-learner: one-step Q-learning on a table, ε-greedy with random tie break, seeded
//! `Pcg64` (its stream is part of the FMU state).

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

/// One-step Q-learning with an ε-greedy policy and random tie break.
///
/// `Q(s,a) += β (r + γ max_a' Q(s',a') − Q(s,a))`; Q starts at 0. [`QLearner::decide`] does the
/// update for the previous decision and picks the next action in one call, which is how the
/// framework uses it (one call per decision, with the reward summed since the last one).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct QLearner {
    n_states: usize,
    n_actions: usize,
    q: Vec<f64>,
    rng: Pcg64,
    last: Option<(usize, usize)>,
}

impl QLearner {
    /// A learner with all-zero Q table; the RNG is `Pcg64::seed_from_u64(seed)`.
    pub fn new(n_states: usize, n_actions: usize, seed: u64) -> Self {
        QLearner {
            n_states,
            n_actions,
            q: vec![0.0; n_states * n_actions],
            rng: Pcg64::seed_from_u64(seed),
            last: None,
        }
    }

    /// Checks a learner decoded from untrusted bytes against its table shape: table size,
    /// finite values, the last (state, action) inside the table.
    pub fn check(&self, n_states: usize, n_actions: usize) -> Result<(), String> {
        if self.n_states != n_states
            || self.n_actions != n_actions
            || self.q.len() != n_states * n_actions
        {
            return Err("the Q table has the wrong shape".into());
        }
        if !self.q.iter().all(|q| q.is_finite()) {
            return Err("the Q table holds a non-finite value".into());
        }
        if self
            .last
            .is_some_and(|(s, a)| s >= n_states || a >= n_actions)
        {
            return Err("the last state or action is outside the Q table".into());
        }
        Ok(())
    }

    pub fn n_states(&self) -> usize {
        self.n_states
    }

    pub fn n_actions(&self) -> usize {
        self.n_actions
    }

    /// `Q(s, a)`.
    pub fn q(&self, s: usize, a: usize) -> f64 {
        self.q[s * self.n_actions + a]
    }

    /// The whole table, row-major by state.
    pub fn table(&self) -> &[f64] {
        &self.q
    }

    /// The previous decision `(s, a)`, if any.
    pub fn last(&self) -> Option<(usize, usize)> {
        self.last
    }

    /// `max_a Q(s, a)`.
    pub fn max_q(&self, s: usize) -> f64 {
        self.q[s * self.n_actions..(s + 1) * self.n_actions]
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// The one-step Q-learning update of `(s, a)` with reward `r` and successor `s_next`.
    pub fn update(&mut self, s: usize, a: usize, r: f64, s_next: usize, beta: f64, gamma: f64) {
        let target = r + gamma * self.max_q(s_next);
        let i = s * self.n_actions + a;
        self.q[i] += beta * (target - self.q[i]);
    }

    /// ε-greedy choice in state `s`: with probability `exploration` a uniformly random action,
    /// else a greedy one, ties broken uniformly at random. Always draws the exploration number
    /// first, so the random stream does not depend on the table's contents.
    pub fn select(&mut self, s: usize, exploration: f64) -> usize {
        let u: f64 = self.rng.random();
        if u < exploration {
            return self.rng.random_range(0..self.n_actions);
        }
        let row = &self.q[s * self.n_actions..(s + 1) * self.n_actions];
        let best = row.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let ties = row.iter().filter(|&&v| v == best).count();
        let mut pick = if ties > 1 {
            self.rng.random_range(0..ties)
        } else {
            0
        };
        for (a, &v) in row.iter().enumerate() {
            if v == best {
                if pick == 0 {
                    return a;
                }
                pick -= 1;
            }
        }
        unreachable!("the maximum is in the row")
    }

    /// One decision in state `s`: if `learn` and there is a previous decision, update it with
    /// the reward `r` collected since then (successor `s`); then select and remember the next
    /// action.
    pub fn decide(
        &mut self,
        s: usize,
        r: f64,
        beta: f64,
        gamma: f64,
        exploration: f64,
        learn: bool,
    ) -> usize {
        if learn {
            if let Some((ps, pa)) = self.last {
                self.update(ps, pa, r, s, beta, gamma);
            }
        }
        let a = self.select(s, exploration);
        self.last = Some((s, a));
        a
    }
}
