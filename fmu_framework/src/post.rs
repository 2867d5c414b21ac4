//! Pure post-processing logic (no FMI): the hand's ramp, the wheeled robot's Q-learner, its
//! states, reward, learning schedule, decision clock and action tables.

use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

/// Half-width of the "goal in front" sector, degrees (paper, Sec. 5.1).
pub const FRONT_DEG: f64 = 5.0;
/// Border of the "goal behind" sector, degrees (paper, Sec. 5.1).
pub const BEHIND_DEG: f64 = 175.0;
/// Dead band of the reward: the goal only "moves to a side" beyond ±6° (paper, Sec. 5.1).
pub const REWARD_DEAD_BAND_DEG: f64 = 6.0;

/// Number of states of the framework's learner (`qlearning`).
pub const N_STATES6: usize = 6;
/// Number of states of the thought-experiment learners (six plus "stalled").
pub const N_STATES7: usize = 7;
/// Brake actions of `qlearning`: bit i set ⇒ wheel i (0-based) braked.
pub const N_BRAKE_ACTIONS: usize = 16;
/// Predefined primitives of `qlearning_primitives`.
pub const N_PRIMITIVES: usize = 6;
/// Direct motor actions of `qlearning_motor`: four levels per wheel, four wheels.
pub const N_MOTOR_ACTIONS: usize = 256;
/// The four per-wheel levels of `qlearning_motor`, indexed by the wheel's two action bits.
pub const MOTOR_LEVELS: [f64; 4] = [-1.0, -0.5, 0.5, 1.0];
/// Index of the "stalled" state in the seven-state set.
pub const STATE_STALLED: usize = 6;

/// Wraps an angle into (−180°, 180°].
pub fn wrap_deg(a: f64) -> f64 {
    let mut w = a % 360.0;
    if w > 180.0 {
        w -= 360.0;
    } else if w <= -180.0 {
        w += 360.0;
    }
    w
}

/// The paper's six states from the goal angle `alpha` (deg, positive = goal on the right) and
/// `direction_sum` (sum of the measured wheel velocities):
///
/// | state | α (after wrapping into (−180, 180]) | direction |
/// |---|---|---|
/// | 0 goal left | −175 < α ≤ −5 | any |
/// | 1 front, forward | −5 < α < 5 | sum ≥ 0 |
/// | 2 front, backward | −5 < α < 5 | sum < 0 |
/// | 3 goal right | 5 ≤ α < 175 | any |
/// | 4 behind, forward | α ≥ 175 or α ≤ −175 | sum ≥ 0 |
/// | 5 behind, backward | α ≥ 175 or α ≤ −175 | sum < 0 |
///
/// Borders (every value belongs to exactly one state, mirror-symmetric): ±5° belong to the side
/// states (the goal is no longer "directly" in front), ±175° to the behind states, and a
/// direction sum of exactly 0 counts as forward.
pub fn goal_state(alpha: f64, direction_sum: f64) -> usize {
    let a = wrap_deg(alpha);
    let forward = direction_sum >= 0.0;
    if a.abs() >= BEHIND_DEG {
        if forward {
            4
        } else {
            5
        }
    } else if a <= -FRONT_DEG {
        0
    } else if a >= FRONT_DEG {
        3
    } else if forward {
        1
    } else {
        2
    }
}

/// The seven states of the thought experiments: [`goal_state`] plus state 6 "stalled" (mean
/// `|x^R|` strictly below `stall_threshold`), which takes precedence.
pub fn goal_state7(alpha: f64, x_r: &[f64], stall_threshold: f64) -> usize {
    let n = x_r.len().max(1) as f64;
    let mean_abs = x_r.iter().map(|x| x.abs()).sum::<f64>() / n;
    if mean_abs < stall_threshold {
        STATE_STALLED
    } else {
        goal_state(alpha, x_r.iter().sum())
    }
}

/// The goal part of the reward of one control step: −1 if the goal moved to a side
/// (α < −6° and α < α_prev, or α > 6° and α > α_prev), else 0. `α < α_prev` is evaluated on
/// the wrapped difference `wrap(α − α_prev) < 0`, which equals the paper's rule except when the
/// goal crosses the ±180° seam behind the robot (there the literal rule sees a 358° jump).
/// With `ignore` (a goal switch in this step) the angle jump is not judged: 0.
pub fn goal_reward(alpha: f64, alpha_prev: f64, ignore: bool) -> f64 {
    if ignore {
        return 0.0;
    }
    let a = wrap_deg(alpha);
    let d = wrap_deg(alpha - alpha_prev);
    if (a < -REWARD_DEAD_BAND_DEG && d < 0.0) || (a > REWARD_DEAD_BAND_DEG && d > 0.0) {
        -1.0
    } else {
        0.0
    }
}

/// The full reward of one control step: [`goal_reward`] minus `brake_penalty` if any brake was
/// applied during the step.
pub fn step_reward(
    alpha: f64,
    alpha_prev: f64,
    ignore: bool,
    braked: bool,
    brake_penalty: f64,
) -> f64 {
    goal_reward(alpha, alpha_prev, ignore) - if braked { brake_penalty } else { 0.0 }
}

/// `p` of wheel `i` under brake action `a` (bit i set ⇒ braked at `p_brake`, else 1).
#[inline]
pub fn brake_p(action: usize, wheel: usize, p_brake: f64) -> f64 {
    if action >> wheel & 1 == 1 {
        p_brake
    } else {
        1.0
    }
}

/// The command of primitive `a` (wheels front-left, front-right, rear-left, rear-right);
/// the slower side of a turn runs at `turn_ratio` of the faster one:
///
/// | a | primitive | command |
/// |---|---|---|
/// | 0 | straight ahead | ( 1,  1,  1,  1) |
/// | 1 | straight back | (−1, −1, −1, −1) |
/// | 2 | forwards, turn left | ( r,  1,  r,  1) |
/// | 3 | forwards, turn right | ( 1,  r,  1,  r) |
/// | 4 | backwards, turn left | (−1, −r, −1, −r) |
/// | 5 | backwards, turn right | (−r, −1, −r, −1) |
///
/// "Turn left" means the heading rotates to the left (counter-clockwise seen from above) in
/// both directions of travel: skid steering yaws towards the slower side when driving forwards
/// and towards the faster side when driving backwards.
pub fn primitive_command(a: usize, turn_ratio: f64) -> [f64; 4] {
    let r = turn_ratio;
    match a {
        0 => [1.0, 1.0, 1.0, 1.0],
        1 => [-1.0, -1.0, -1.0, -1.0],
        2 => [r, 1.0, r, 1.0],
        3 => [1.0, r, 1.0, r],
        4 => [-1.0, -r, -1.0, -r],
        5 => [-r, -1.0, -r, -1.0],
        _ => panic!("primitive {a} out of range"),
    }
}

/// The command of direct motor action `a` (0..256): wheel i gets
/// `MOTOR_LEVELS[(a >> 2i) & 3]`, i.e. −1, −0.5, 0.5, 1.
pub fn motor_command(a: usize) -> [f64; 4] {
    assert!(a < N_MOTOR_ACTIONS, "motor action {a} out of range");
    let mut c = [0.0; 4];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = MOTOR_LEVELS[(a >> (2 * i)) & 3];
    }
    c
}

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

/// The hand's opening ramp: a level λ ∈ [0, 1] that moves at `1 / ramp_time` per second
/// towards 1 while the hand should be open and towards 0 otherwise; the applied shape is the
/// smoothstep `S(λ) = 3λ² − 2λ³` (the paper's "smooth ramp function"), so
/// `p = (1 − S(λ)) + S(λ) p_open`, `q = S(λ) q_open`, and a reversal mid-ramp stays continuous.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ramp {
    /// λ.
    pub level: f64,
}

impl Ramp {
    /// Advances λ by a step of `h` seconds towards `open` (1) or closed (0).
    /// `ramp_time = 0` jumps. Values within 1e-9 of an end snap to it, so the ends are reached
    /// exactly after `ramp_time / h` steps despite rounding.
    pub fn advance(&mut self, open: bool, h: f64, ramp_time: f64) {
        let target = if open { 1.0 } else { 0.0 };
        if ramp_time <= 0.0 {
            self.level = target;
            return;
        }
        let d = h / ramp_time;
        let l = if open { self.level + d } else { self.level - d };
        self.level = if l >= 1.0 - 1e-9 {
            1.0
        } else if l <= 1e-9 {
            0.0
        } else {
            l
        };
    }

    /// `S(λ)`.
    pub fn shape(&self) -> f64 {
        let l = self.level;
        l * l * (3.0 - 2.0 * l)
    }

    /// `(p, q)` for the current level.
    pub fn pq(&self, p_open: f64, q_open: f64) -> (f64, f64) {
        let s = self.shape();
        // Written as a convex combination so the ends are exact: S = 1 gives p_open itself.
        ((1.0 - s) + s * p_open, s * q_open)
    }
}

/// The p, q source of Post: the String parameter `mode`, one value per variant (the derive
/// makes its texts, `parse`, `as_str`, the set-time refusal and the description's list).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, fmi2::StringEnum)]
pub enum Mode {
    /// p = 1, q = 0.
    Identity,
    /// p = `p0`, q = `q0` on every channel (from `active_from`).
    Fixed,
    /// p = `p_in[i]`, q = `q_in[i]`.
    External,
    /// The hand's ramp to `p_open`, `q_open` while `trigger` is false (from `active_from`).
    Schedule,
    /// The wheeled robot's Q-learner on brake actions (Sec. 5.1).
    #[fmi(name = "qlearning")]
    QLearning,
    /// Thought experiment: Q-learning on six predefined primitives, replacing the controller.
    #[fmi(name = "qlearning_primitives")]
    QLearningPrimitives,
    /// Thought experiment: Q-learning on 256 direct motor actions, replacing the controller.
    #[fmi(name = "qlearning_motor")]
    QLearningMotor,
}

/// The values of the String parameter `mode` (those of [`Mode`]).
pub const MODES: &[&str] = <Mode as fmi2::StringEnum>::VALUES;

impl Mode {
    /// Parses a `mode` value.
    pub fn parse(s: &str) -> Option<Mode> {
        <Mode as fmi2::StringEnum>::parse(s)
    }

    /// The `mode` value that parses to this mode.
    pub fn as_str(self) -> &'static str {
        <Mode as fmi2::StringEnum>::as_str(&self)
    }

    /// One of the three Q-learning modes.
    pub fn is_learning(self) -> bool {
        matches!(
            self,
            Mode::QLearning | Mode::QLearningPrimitives | Mode::QLearningMotor
        )
    }

    /// `(states, actions)` of a learning mode.
    pub fn table_shape(self) -> Option<(usize, usize)> {
        match self {
            Mode::QLearning => Some((N_STATES6, N_BRAKE_ACTIONS)),
            Mode::QLearningPrimitives => Some((N_STATES7, N_PRIMITIVES)),
            Mode::QLearningMotor => Some((N_STATES7, N_MOTOR_ACTIONS)),
            _ => None,
        }
    }
}

/// Parameters of Post (M), declared once for the plain API and the FMUs (the doc comments are
/// the model description's; the defaults are those of the paper's wheeled robot, Sec. 5.1, and
/// of the hand's ramp). Read at initialization; `learning_enabled` is tunable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "parameter", default)]
pub struct PostParams {
    /// p, q source
    #[fmi(start = Mode::Identity)]
    pub mode: Mode,
    /// fixed mode: p
    #[fmi(start = 1.0, gt = 0.0)]
    pub p0: f64,
    /// fixed mode: q
    #[fmi(start = 0.0)]
    pub q0: f64,
    /// fixed/schedule: passive (p=1, q=0) before this time since start
    #[fmi(start = 0.0, unit = "s")]
    pub active_from: f64,
    /// schedule: ramp duration
    #[fmi(start = 2.0, unit = "s", min = 0.0)]
    pub ramp_time: f64,
    /// schedule: p while open
    #[fmi(start = 0.4, gt = 0.0)]
    pub p_open: f64,
    /// schedule: q while open
    #[fmi(start = -0.4)]
    pub q_open: f64,
    /// qlearning: p of a braked wheel
    #[fmi(start = 0.5, gt = 0.0)]
    pub p_brake: f64,
    /// qlearning: magnitude subtracted from the reward in a step with a brake (0.3 gives -0.3)
    #[fmi(start = 0.3, min = 0.0)]
    pub brake_penalty: f64,
    /// ignore the angle jump in a step where goal_index changes
    #[fmi(start = true)]
    pub ignore_goal_switch: bool,
    /// seed of the learner's Pcg64
    #[fmi(start = 1)]
    pub seed: i32,
    /// Q-learning rate beta before the decay
    #[fmi(start = 0.1, min = 0.0, max = 1.0)]
    pub beta0: f64,
    /// discount factor
    #[fmi(start = 0.9, min = 0.0, lt = 1.0)]
    pub gamma: f64,
    /// exploration rate before the decay
    #[fmi(start = 0.5, min = 0.0, max = 1.0)]
    pub exploration0: f64,
    /// time between decisions
    #[fmi(start = 0.2, unit = "s", gt = 0.0)]
    pub decision_interval: f64,
    /// end of the passive phase (time since start)
    #[fmi(start = 60.0, unit = "s")]
    pub t_passive_end: f64,
    /// beta and exploration start to fall (time since start)
    #[fmi(start = 210.0, unit = "s")]
    pub t_decay_start: f64,
    /// beta and exploration reach 0; greedy afterwards (time since start)
    #[fmi(start = 360.0, unit = "s")]
    pub t_learn_end: f64,
    /// false freezes the learner: greedy, no updates (tunable)
    #[fmi(start = true, tunable)]
    pub learning_enabled: bool,
    /// qlearning_primitives/motor: stalled if mean |xR| is below
    #[fmi(start = 0.1, min = 0.0)]
    pub stall_threshold: f64,
    /// qlearning_primitives: inner side's command relative to the outer side
    #[fmi(start = 0.2, min = -1.0, lt = 1.0)]
    pub turn_ratio: f64,
}

impl PostParams {
    /// The learning schedule of these parameters.
    pub fn schedule(&self) -> LearningSchedule {
        LearningSchedule {
            t_passive_end: self.t_passive_end,
            t_decay_start: self.t_decay_start,
            t_learn_end: self.t_learn_end,
            beta0: self.beta0,
            exploration0: self.exploration0,
        }
    }

    /// Checks every parameter for `k` channels (at initialization, and of a restored state):
    /// the declared ranges (which the export layer already checked at set time), then the
    /// rules between parameters; the message names the first bad one.
    pub fn validate(&self, k: usize) -> Result<(), String> {
        self.check().map_err(|e| format!("parameter {e}"))?;
        let s = self;
        if !(s.t_passive_end <= s.t_decay_start) {
            return Err(format!(
                "parameters t_passive_end = {} and t_decay_start = {} are out of order \
                 (need t_passive_end <= t_decay_start <= t_learn_end)",
                s.t_passive_end, s.t_decay_start
            ));
        }
        if !(s.t_decay_start <= s.t_learn_end) {
            return Err(format!(
                "parameters t_decay_start = {} and t_learn_end = {} are out of order \
                 (need t_passive_end <= t_decay_start <= t_learn_end)",
                s.t_decay_start, s.t_learn_end
            ));
        }
        if self.mode.is_learning() && k != 4 {
            return Err(format!(
                "parameter mode = \"{}\" needs k = 4 channels (the wheeled robot, Postprocessing4); \
                 this FMU has {k}",
                self.mode.as_str()
            ));
        }
        Ok(())
    }
}
