//! Pure post-processing logic (no FMI): the parameters and the p, q source `mode` here; the
//! hand's ramp (`ramp`), the wheeled robot's learning task (`task`: states, reward, action
//! tables), its learning schedule and decision clock (`schedule`) and the Q-learner
//! (`qlearning`) in their own files, re-exported here.

mod qlearning;
mod ramp;
mod schedule;
mod task;

pub use qlearning::QLearner;
pub use ramp::Ramp;
pub use schedule::{DecisionClock, LearningSchedule, Phase};
pub use task::{
    brake_p, goal_reward, goal_state, goal_state7, motor_command, primitive_command, step_reward,
    wrap_deg, BEHIND_DEG, FRONT_DEG, MOTOR_LEVELS, N_BRAKE_ACTIONS, N_MOTOR_ACTIONS, N_PRIMITIVES,
    N_STATES6, N_STATES7, REWARD_DEAD_BAND_DEG, STATE_STALLED,
};

use serde::{Deserialize, Serialize};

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
