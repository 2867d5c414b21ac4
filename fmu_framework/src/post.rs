//! The post-processing FMU M (`Postprocessing4`, `Postprocessing15`): `y^R = p y^C + q` with
//! the p, q source chosen by the String parameter `mode`.

use crate::per_k::PerK;

use fmi2::{
    indexed, BoolVar, Causality, Context, IntVar, Model, ModelError, ModelSpec, RealVar,
    SpecBuilder, StrVar, Values,
};
use serde::{Deserialize, Serialize};

use crate::post_logic::{
    brake_p, goal_reward, goal_state, goal_state7, motor_command, primitive_command, wrap_deg,
    DecisionClock, LearningSchedule, Phase, QLearner, Ramp, N_BRAKE_ACTIONS, N_MOTOR_ACTIONS,
    N_PRIMITIVES, N_STATES6, N_STATES7,
};
use crate::pre_logic::postprocess;

/// The values of the String parameter `mode`.
pub const MODES: [&str; 7] = [
    "identity",
    "fixed",
    "external",
    "schedule",
    "qlearning",
    "qlearning_primitives",
    "qlearning_motor",
];

/// The p, q source of Post.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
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
    QLearning,
    /// Thought experiment: Q-learning on six predefined primitives, replacing the controller.
    QLearningPrimitives,
    /// Thought experiment: Q-learning on 256 direct motor actions, replacing the controller.
    QLearningMotor,
}

impl Mode {
    /// Parses a `mode` value.
    pub fn parse(s: &str) -> Option<Mode> {
        Some(match s {
            "identity" => Mode::Identity,
            "fixed" => Mode::Fixed,
            "external" => Mode::External,
            "schedule" => Mode::Schedule,
            "qlearning" => Mode::QLearning,
            "qlearning_primitives" => Mode::QLearningPrimitives,
            "qlearning_motor" => Mode::QLearningMotor,
            _ => return None,
        })
    }

    /// The `mode` value that parses to this mode.
    pub fn as_str(self) -> &'static str {
        match self {
            Mode::Identity => "identity",
            Mode::Fixed => "fixed",
            Mode::External => "external",
            Mode::Schedule => "schedule",
            Mode::QLearning => "qlearning",
            Mode::QLearningPrimitives => "qlearning_primitives",
            Mode::QLearningMotor => "qlearning_motor",
        }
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

/// Value references of one `Postprocessing<K>`.
#[derive(Debug)]
pub struct PostVars {
    // Inputs.
    pub y_c: Vec<RealVar>,
    pub x_r: Vec<RealVar>,
    pub goal_angle: RealVar,
    pub goal_index: IntVar,
    pub trigger: BoolVar,
    pub p_in: Vec<RealVar>,
    pub q_in: Vec<RealVar>,
    // Outputs.
    pub y_r: Vec<RealVar>,
    pub p: Vec<RealVar>,
    pub q: Vec<RealVar>,
    pub state: IntVar,
    pub action: IntVar,
    pub reward: RealVar,
    // Parameters.
    pub mode: StrVar,
    pub p0: RealVar,
    pub q0: RealVar,
    pub active_from: RealVar,
    pub ramp_time: RealVar,
    pub p_open: RealVar,
    pub q_open: RealVar,
    pub p_brake: RealVar,
    pub brake_penalty: RealVar,
    pub ignore_goal_switch: BoolVar,
    pub seed: IntVar,
    pub beta0: RealVar,
    pub gamma: RealVar,
    pub exploration0: RealVar,
    pub decision_interval: RealVar,
    pub t_passive_end: RealVar,
    pub t_decay_start: RealVar,
    pub t_learn_end: RealVar,
    pub learning_enabled: BoolVar,
    pub stall_threshold: RealVar,
    pub turn_ratio: RealVar,
    // Locals.
    pub beta: RealVar,
    pub exploration: RealVar,
    pub decisions: IntVar,
    pub ramp_level: RealVar,
    /// `Q[s,a]` (K = 4 only), row-major 6 × 16.
    pub q_table: Vec<RealVar>,
    /// `Qprim[s,a]` (K = 4 only), row-major 7 × 6.
    pub q_prim: Vec<RealVar>,
}

/// The static tables of one `K`.
pub struct PostTables {
    pub spec: ModelSpec,
    pub vars: PostVars,
}

fn build(k: usize) -> PostTables {
    use Causality::{Input, Local, Output, Parameter};
    let mut sb = SpecBuilder::new(
        &format!("Postprocessing{k}"),
        &format!(
            "Goal-orientation framework, post-processing M with {k} channels: y^R = p y^C + q (Eq. 1); \
             p, q from mode identity | fixed | external | schedule | qlearning (| qlearning_primitives | \
             qlearning_motor, which replace the command)"
        ),
    );
    sb.default_experiment(0.0, 10.0, 0.1);
    let reals =
        |sb: &mut SpecBuilder, base: &str, c: Causality, d: &str, start: f64| -> Vec<RealVar> {
            indexed(base, k)
                .iter()
                .map(|n| sb.real(n, c, d).real_start(start))
                .collect()
        };
    let y_c = reals(&mut sb, "yC", Input, "controller command y^C", 0.0);
    let x_r = reals(
        &mut sb,
        "xR",
        Input,
        "robot sensor (wheel velocity: direction of motion)",
        0.0,
    );
    let goal_angle = sb
        .real(
            "goal_angle",
            Input,
            "angle to the goal, deg, positive = goal on the right",
        )
        .unit("deg")
        .real_start(0.0);
    let goal_index = sb
        .integer("goal_index", Input, "index of the active goal")
        .int_start(0);
    let trigger = sb
        .boolean(
            "trigger",
            Input,
            "schedule mode: true = closed (p=1, q=0), false = open",
        )
        .bool_start(false);
    let p_in = reals(&mut sb, "p_in", Input, "external mode: p (> 0)", 1.0);
    let q_in = reals(&mut sb, "q_in", Input, "external mode: q", 0.0);
    // Computed at initialization from the inputs and the mode's parameters (which ones
    // depends on the mode: declared as depending on every known, FMI 2.0 section 2.2.8).
    let calculated = |sb: &mut SpecBuilder, base: &str, d: &str| -> Vec<RealVar> {
        indexed(base, k)
            .iter()
            .map(|n| sb.real(n, Output, d).calculated().real())
            .collect()
    };
    let y_r = calculated(&mut sb, "yR", "motor command to the robot y^R");
    let p = calculated(&mut sb, "p", "applied p");
    let q = calculated(&mut sb, "q", "applied q");
    let state = sb
        .integer(
            "state",
            Output,
            "learner state (0-based as in the paper), -1 outside learning modes",
        )
        .calculated()
        .int();
    let action = sb
        .integer("action", Output, "action in force (0-based), -1 if none")
        .int_start(-1);
    let reward = sb
        .real("reward", Output, "summed reward of the last decision")
        .real_start(0.0);

    let mode = sb
        .string("mode", Parameter, "p, q source: identity, fixed, external, schedule, qlearning, qlearning_primitives, qlearning_motor")
        .str_start("identity");
    let p0 = sb
        .real("p0", Parameter, "fixed mode: p (> 0)")
        .real_start(1.0);
    let q0 = sb.real("q0", Parameter, "fixed mode: q").real_start(0.0);
    let active_from = sb
        .real(
            "active_from",
            Parameter,
            "fixed/schedule: passive (p=1, q=0) before this time since start",
        )
        .unit("s")
        .real_start(0.0);
    let ramp_time = sb
        .real("ramp_time", Parameter, "schedule: ramp duration (>= 0)")
        .unit("s")
        .real_start(2.0);
    let p_open = sb
        .real("p_open", Parameter, "schedule: p while open (> 0)")
        .real_start(0.4);
    let q_open = sb
        .real("q_open", Parameter, "schedule: q while open")
        .real_start(-0.4);
    let p_brake = sb
        .real("p_brake", Parameter, "qlearning: p of a braked wheel (> 0)")
        .real_start(0.5);
    let brake_penalty = sb
        .real(
            "brake_penalty",
            Parameter,
            "qlearning: magnitude subtracted from the reward in a step with a brake (>= 0)",
        )
        .real_start(0.3);
    let ignore_goal_switch = sb
        .boolean(
            "ignore_goal_switch",
            Parameter,
            "ignore the angle jump in a step where goal_index changes",
        )
        .bool_start(true);
    let seed = sb
        .integer("seed", Parameter, "seed of the learner's Pcg64")
        .int_start(1);
    let beta0 = sb
        .real(
            "beta0",
            Parameter,
            "Q-learning rate beta before the decay, in [0, 1]",
        )
        .real_start(0.1);
    let gamma = sb
        .real("gamma", Parameter, "discount factor, in [0, 1)")
        .real_start(0.9);
    let exploration0 = sb
        .real(
            "exploration0",
            Parameter,
            "exploration rate before the decay, in [0, 1]",
        )
        .real_start(0.5);
    let decision_interval = sb
        .real(
            "decision_interval",
            Parameter,
            "time between decisions (> 0)",
        )
        .unit("s")
        .real_start(0.2);
    let t_passive_end = sb
        .real(
            "t_passive_end",
            Parameter,
            "end of the passive phase (time since start)",
        )
        .unit("s")
        .real_start(60.0);
    let t_decay_start = sb
        .real(
            "t_decay_start",
            Parameter,
            "beta and exploration start to fall (time since start)",
        )
        .unit("s")
        .real_start(210.0);
    let t_learn_end = sb
        .real(
            "t_learn_end",
            Parameter,
            "beta and exploration reach 0; greedy afterwards (time since start)",
        )
        .unit("s")
        .real_start(360.0);
    let learning_enabled = sb
        .boolean(
            "learning_enabled",
            Parameter,
            "false freezes the learner: greedy, no updates (tunable)",
        )
        .tunable()
        .bool_start(true);
    let stall_threshold = sb
        .real(
            "stall_threshold",
            Parameter,
            "qlearning_primitives/motor: stalled if mean |xR| is below (>= 0)",
        )
        .real_start(0.1);
    let turn_ratio = sb
        .real(
            "turn_ratio",
            Parameter,
            "qlearning_primitives: inner side's command relative to the outer side, in [-1, 1)",
        )
        .real_start(0.2);

    let beta = sb
        .real("beta", Local, "effective learning rate now")
        .real_start(0.0);
    let exploration = sb
        .real("exploration", Local, "effective exploration rate now")
        .real_start(0.0);
    let decisions = sb
        .integer("decisions", Local, "decisions made since the start")
        .int_start(0);
    let ramp_level = sb
        .real(
            "ramp_level",
            Local,
            "schedule: ramp progress (0 closed, 1 open) before smoothing",
        )
        .real_start(0.0);
    let mut q_table = Vec::new();
    let mut q_prim = Vec::new();
    if k == 4 {
        for s in 1..=N_STATES6 {
            for a in 1..=N_BRAKE_ACTIONS {
                q_table.push(
                    sb.real(
                        &format!("Q[{s},{a}]"),
                        Local,
                        "qlearning: Q(state s-1, action a-1)",
                    )
                    .real_start(0.0),
                );
            }
        }
        for s in 1..=N_STATES7 {
            for a in 1..=N_PRIMITIVES {
                q_prim.push(
                    sb.real(
                        &format!("Qprim[{s},{a}]"),
                        Local,
                        "qlearning_primitives: Q(state s-1, primitive a-1)",
                    )
                    .real_start(0.0),
                );
            }
        }
    }
    PostTables {
        spec: sb.finish(),
        vars: PostVars {
            y_c,
            x_r,
            goal_angle,
            goal_index,
            trigger,
            p_in,
            q_in,
            y_r,
            p,
            q,
            state,
            action,
            reward,
            mode,
            p0,
            q0,
            active_from,
            ramp_time,
            p_open,
            q_open,
            p_brake,
            brake_penalty,
            ignore_goal_switch,
            seed,
            beta0,
            gamma,
            exploration0,
            decision_interval,
            t_passive_end,
            t_decay_start,
            t_learn_end,
            learning_enabled,
            stall_threshold,
            turn_ratio,
            beta,
            exploration,
            decisions,
            ramp_level,
            q_table,
            q_prim,
        },
    }
}

/// The tables for `K`, built once (see [`crate::pre::pre_tables`]).
pub fn post_tables<const K: usize>() -> &'static PostTables {
    static TABLES: PerK<PostTables> = PerK::new();
    TABLES.get(K, build)
}

/// The validated fixed parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PostConfig {
    pub mode: Mode,
    pub p0: f64,
    pub q0: f64,
    pub active_from: f64,
    pub ramp_time: f64,
    pub p_open: f64,
    pub q_open: f64,
    pub p_brake: f64,
    pub brake_penalty: f64,
    pub ignore_goal_switch: bool,
    pub gamma: f64,
    pub schedule: LearningSchedule,
    pub decision_interval: f64,
    pub stall_threshold: f64,
    pub turn_ratio: f64,
}

fn err(msg: String) -> ModelError {
    ModelError::error(msg)
}

impl PostConfig {
    /// Reads and validates the parameters for `k` channels; the message names the parameter.
    pub fn from_values(v: &PostVars, values: &Values, k: usize) -> Result<PostConfig, ModelError> {
        let mode_s = values.str(v.mode);
        let mode = Mode::parse(mode_s).ok_or_else(|| {
            err(format!(
                "parameter mode = \"{mode_s}\" is unknown; valid modes: {}",
                MODES.join(", ")
            ))
        })?;
        let r = |h: RealVar| values.real(h);
        let cfg = PostConfig {
            mode,
            p0: r(v.p0),
            q0: r(v.q0),
            active_from: r(v.active_from),
            ramp_time: r(v.ramp_time),
            p_open: r(v.p_open),
            q_open: r(v.q_open),
            p_brake: r(v.p_brake),
            brake_penalty: r(v.brake_penalty),
            ignore_goal_switch: values.bool(v.ignore_goal_switch),
            gamma: r(v.gamma),
            schedule: LearningSchedule {
                t_passive_end: r(v.t_passive_end),
                t_decay_start: r(v.t_decay_start),
                t_learn_end: r(v.t_learn_end),
                beta0: r(v.beta0),
                exploration0: r(v.exploration0),
            },
            decision_interval: r(v.decision_interval),
            stall_threshold: r(v.stall_threshold),
            turn_ratio: r(v.turn_ratio),
        };
        cfg.validate(k).map_err(err)?;
        Ok(cfg)
    }

    /// Checks every parameter for `k` channels (at initialization, and of a restored state);
    /// the message names the first bad one.
    pub fn validate(&self, k: usize) -> Result<(), String> {
        let positive = |name: &str, x: f64| -> Result<(), String> {
            if x > 0.0 && x.is_finite() {
                Ok(())
            } else {
                Err(format!("parameter {name} = {x} must be > 0"))
            }
        };
        let nonneg = |name: &str, x: f64, why: &str| -> Result<(), String> {
            if x >= 0.0 {
                Ok(())
            } else {
                Err(format!("parameter {name} = {x} must be >= 0{why}"))
            }
        };
        let in_range =
            |name: &str, x: f64, lo: f64, hi: f64, hi_open: bool| -> Result<(), String> {
                let ok = x >= lo && if hi_open { x < hi } else { x <= hi };
                if ok {
                    Ok(())
                } else {
                    let close = if hi_open { ")" } else { "]" };
                    Err(format!(
                        "parameter {name} = {x} must be in [{lo}, {hi}{close}"
                    ))
                }
            };
        positive("p0", self.p0)?;
        nonneg("ramp_time", self.ramp_time, "")?;
        positive("p_open", self.p_open)?;
        positive("p_brake", self.p_brake)?;
        nonneg(
            "brake_penalty",
            self.brake_penalty,
            " (it is the magnitude subtracted: 0.3 gives -0.3)",
        )?;
        in_range("gamma", self.gamma, 0.0, 1.0, true)?;
        in_range("beta0", self.schedule.beta0, 0.0, 1.0, false)?;
        in_range("exploration0", self.schedule.exploration0, 0.0, 1.0, false)?;
        positive("decision_interval", self.decision_interval)?;
        nonneg("stall_threshold", self.stall_threshold, "")?;
        in_range("turn_ratio", self.turn_ratio, -1.0, 1.0, true)?;
        let s = &self.schedule;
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

impl Default for PostConfig {
    fn default() -> Self {
        PostConfig {
            mode: Mode::Identity,
            p0: 1.0,
            q0: 0.0,
            active_from: 0.0,
            ramp_time: 2.0,
            p_open: 0.4,
            q_open: -0.4,
            p_brake: 0.5,
            brake_penalty: 0.3,
            ignore_goal_switch: true,
            gamma: 0.9,
            schedule: LearningSchedule {
                t_passive_end: 60.0,
                t_decay_start: 210.0,
                t_learn_end: 360.0,
                beta0: 0.1,
                exploration0: 0.5,
            },
            decision_interval: 0.2,
            stall_threshold: 0.1,
            turn_ratio: 0.2,
        }
    }
}

/// Post-processing M with `K` channels. See the crate documentation for the modes.
///
/// Timing: a step at communication point t reads y^C(t) and the context sensors at t and
/// writes the y^R (and p, q) that the plant holds over [t, t + h]. The FMU's own time is
/// τ = t − start time; every schedule time (`active_from`, `t_passive_end`, ...) is in τ.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Postprocessing<const K: usize> {
    cfg: PostConfig,
    start_time: f64,
    ramp: Ramp,
    learner: Option<QLearner>,
    clock: DecisionClock,
    alpha_prev: f64,
    goal_prev: i32,
    /// A brake was applied over the step that just ended (brake penalty of the next reward).
    braked_prev: bool,
    /// Reward summed over the control steps since the last decision.
    r_acc: f64,
    /// The action in force (decided by the learner), if any.
    action: Option<usize>,
    last_reward: f64,
    decisions: i32,
    state: i32,
    beta: f64,
    exploration: f64,
    // Per-step scratch.
    y_c: Vec<f64>,
    x_r: Vec<f64>,
    p: Vec<f64>,
    q: Vec<f64>,
}

/// Post-processing for the wheeled robot (4 wheels; all modes).
pub type Postprocessing4 = Postprocessing<4>;
/// Post-processing for the hand (15 joints; every mode but the Q-learning ones).
pub type Postprocessing15 = Postprocessing<15>;

impl<const K: usize> Postprocessing<K> {
    fn vars() -> &'static PostVars {
        &post_tables::<K>().vars
    }

    /// The validated configuration (after initialize).
    pub fn config(&self) -> &PostConfig {
        &self.cfg
    }

    /// The Q-learner of the learning modes (after initialize).
    pub fn learner(&self) -> Option<&QLearner> {
        self.learner.as_ref()
    }

    fn read_inputs(&mut self, values: &Values) {
        let v = Self::vars();
        for i in 0..K {
            self.y_c[i] = values.real(v.y_c[i]);
            self.x_r[i] = values.real(v.x_r[i]);
        }
    }

    /// Tolerance for comparing τ with schedule times: absorbs the rounding drift of
    /// accumulated communication points, far below any step size.
    fn tol(&self, h: f64) -> f64 {
        1e-6 * h.min(self.cfg.decision_interval)
    }

    fn learner_state(&self, values: &Values) -> usize {
        let v = Self::vars();
        let alpha = values.real(v.goal_angle);
        match self.cfg.mode {
            Mode::QLearning => goal_state(alpha, self.x_r.iter().sum()),
            _ => goal_state7(alpha, &self.x_r, self.cfg.stall_threshold),
        }
    }

    /// Sets `self.p`, `self.q` for the non-learning modes at τ; `advance` moves the ramp by `h`.
    fn plain_pq(
        &mut self,
        values: &Values,
        tau: f64,
        h: f64,
        advance: bool,
    ) -> Result<(), ModelError> {
        let v = Self::vars();
        let tol = self.tol(h.max(f64::MIN_POSITIVE));
        let active = tau + tol >= self.cfg.active_from;
        match self.cfg.mode {
            Mode::Identity => self.set_all(1.0, 0.0),
            Mode::Fixed => {
                if active {
                    self.set_all(self.cfg.p0, self.cfg.q0)
                } else {
                    self.set_all(1.0, 0.0)
                }
            }
            Mode::External => {
                for i in 0..K {
                    let p = values.real(v.p_in[i]);
                    if !(p > 0.0) {
                        return Err(ModelError::error(format!(
                            "input p_in[{}] = {p} must be > 0 (Eq. 1 needs p_i > 0)",
                            i + 1
                        )));
                    }
                    self.p[i] = p;
                    self.q[i] = values.real(v.q_in[i]);
                }
            }
            Mode::Schedule => {
                if advance && active {
                    let open = !values.bool(v.trigger);
                    self.ramp.advance(open, h, self.cfg.ramp_time);
                }
                let (p, q) = self.ramp.pq(self.cfg.p_open, self.cfg.q_open);
                self.set_all(p, q);
            }
            _ => unreachable!("learning modes are handled in learning_step"),
        }
        Ok(())
    }

    fn set_all(&mut self, p: f64, q: f64) {
        self.p.iter_mut().for_each(|x| *x = p);
        self.q.iter_mut().for_each(|x| *x = q);
    }

    /// One control step of a learning mode; writes yR itself.
    fn learning_step(&mut self, values: &mut Values, tau: f64, h: f64) {
        let v = Self::vars();
        let tol = self.tol(h);
        let alpha = wrap_deg(values.real(v.goal_angle));
        let goal = values.int(v.goal_index);
        let phase = self.cfg.schedule.phase(tau, tol);
        let s = self.learner_state(values);
        self.state = s as i32;

        // Reward of the control step that just ended, credited to the decision in force.
        if phase != Phase::Passive && self.action.is_some() {
            let ignore = self.cfg.ignore_goal_switch && goal != self.goal_prev;
            let mut r = goal_reward(alpha, self.alpha_prev, ignore);
            if self.braked_prev {
                r -= self.cfg.brake_penalty;
            }
            self.r_acc += r;
        }

        let enabled = values.bool(v.learning_enabled);
        let (beta, expl) = if enabled {
            self.cfg.schedule.rates(tau, tol)
        } else {
            (0.0, 0.0)
        };
        self.beta = beta;
        self.exploration = expl;

        if phase != Phase::Passive && self.clock.due(tau, tol) {
            let learn = enabled && phase == Phase::Learning;
            let learner = self
                .learner
                .as_mut()
                .expect("learning modes have a learner");
            let a = learner.decide(s, self.r_acc, beta, self.cfg.gamma, expl, learn);
            self.action = Some(a);
            self.last_reward = self.r_acc;
            self.r_acc = 0.0;
            self.decisions = self.decisions.saturating_add(1);
        }

        self.braked_prev = false;
        match (phase, self.action) {
            (Phase::Passive, _) | (_, None) => {
                self.set_all(1.0, 0.0);
                for i in 0..K {
                    values.set_real(v.y_r[i], self.y_c[i]);
                }
            }
            (_, Some(a)) => match self.cfg.mode {
                Mode::QLearning => {
                    for i in 0..K {
                        self.p[i] = brake_p(a, i, self.cfg.p_brake);
                        self.q[i] = 0.0;
                        values.set_real(v.y_r[i], postprocess(self.y_c[i], self.p[i], 0.0));
                    }
                    self.braked_prev = a != 0;
                }
                Mode::QLearningPrimitives | Mode::QLearningMotor => {
                    let cmd = if self.cfg.mode == Mode::QLearningPrimitives {
                        primitive_command(a, self.cfg.turn_ratio)
                    } else {
                        motor_command(a)
                    };
                    self.set_all(1.0, 0.0);
                    for i in 0..K {
                        values.set_real(v.y_r[i], cmd[i]);
                    }
                }
                _ => unreachable!(),
            },
        }
        self.alpha_prev = alpha;
        self.goal_prev = goal;
    }

    fn write_common(&self, values: &mut Values) {
        let v = Self::vars();
        for i in 0..K {
            values.set_real(v.p[i], self.p[i]);
            values.set_real(v.q[i], self.q[i]);
        }
        values.set_int(v.state, self.state);
        values.set_int(v.action, self.action.map_or(-1, |a| a as i32));
        values.set_real(v.reward, self.last_reward);
        values.set_real(v.beta, self.beta);
        values.set_real(v.exploration, self.exploration);
        values.set_int(v.decisions, self.decisions);
        values.set_real(v.ramp_level, self.ramp.level);
        if let Some(l) = &self.learner {
            let dst = match self.cfg.mode {
                Mode::QLearning => &v.q_table,
                Mode::QLearningPrimitives => &v.q_prim,
                _ => return,
            };
            for (h, &x) in dst.iter().zip(l.table()) {
                values.set_real(*h, x);
            }
        }
    }

    fn write_plain_yr(&self, values: &mut Values) {
        let v = Self::vars();
        for i in 0..K {
            values.set_real(v.y_r[i], postprocess(self.y_c[i], self.p[i], self.q[i]));
        }
    }
}

impl<const K: usize> Model for Postprocessing<K> {
    fn spec() -> &'static ModelSpec {
        &post_tables::<K>().spec
    }

    fn check_restored(&self, _values: &Values) -> Result<(), String> {
        self.cfg.validate(K)?;
        match (self.cfg.mode.table_shape(), &self.learner) {
            (Some((ns, na)), Some(l)) => {
                l.check(ns, na)?;
                if self.action.is_some_and(|a| a >= na) || !(-1..ns as i32).contains(&self.state) {
                    return Err("the current state or action is outside the Q table".into());
                }
            }
            (None, None) => {}
            _ => return Err("the Q-learner does not match the mode".into()),
        }
        let c = &self.clock;
        if c.anchor != self.cfg.schedule.t_passive_end || c.interval != self.cfg.decision_interval {
            return Err("the decision clock does not match the schedule".into());
        }
        let vectors = [&self.y_c, &self.x_r, &self.p, &self.q];
        if !vectors
            .iter()
            .all(|v| v.len() == K && v.iter().all(|x| x.is_finite()))
        {
            return Err("a channel buffer has the wrong length or a non-finite entry".into());
        }
        let scalars = [
            self.start_time,
            self.alpha_prev,
            self.r_acc,
            self.last_reward,
            self.beta,
            self.exploration,
        ];
        if !(scalars.iter().all(|x| x.is_finite())
            && (0.0..=1.0).contains(&self.ramp.level)
            && self.decisions >= 0)
        {
            return Err("times, rates, rewards or the ramp level are out of range".into());
        }
        Ok(())
    }

    fn instantiate(_values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        let cfg = PostConfig::default();
        Ok(Postprocessing {
            clock: DecisionClock::new(cfg.schedule.t_passive_end, cfg.decision_interval),
            cfg,
            start_time: 0.0,
            ramp: Ramp { level: 0.0 },
            learner: None,
            alpha_prev: 0.0,
            goal_prev: 0,
            braked_prev: false,
            r_acc: 0.0,
            action: None,
            last_reward: 0.0,
            decisions: 0,
            state: -1,
            beta: 0.0,
            exploration: 0.0,
            y_c: vec![0.0; K],
            x_r: vec![0.0; K],
            p: vec![1.0; K],
            q: vec![0.0; K],
        })
    }

    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let v = Self::vars();
        self.cfg = PostConfig::from_values(v, values, K)?;
        self.start_time = start_time;
        self.ramp = Ramp { level: 0.0 };
        self.clock =
            DecisionClock::new(self.cfg.schedule.t_passive_end, self.cfg.decision_interval);
        self.learner = self.cfg.mode.table_shape().map(|(ns, na)| {
            // Sign-extending the i32 keeps distinct seeds distinct.
            QLearner::new(ns, na, values.int(v.seed) as i64 as u64)
        });
        self.alpha_prev = wrap_deg(values.real(v.goal_angle));
        self.goal_prev = values.int(v.goal_index);
        self.braked_prev = false;
        self.r_acc = 0.0;
        self.action = None;
        self.last_reward = 0.0;
        self.decisions = 0;
        self.beta = 0.0;
        self.exploration = 0.0;
        self.read_inputs(values);
        if self.cfg.mode.is_learning() {
            // Outputs at the start time: passive (no decision is made before the first step).
            self.state = self.learner_state(values) as i32;
            self.set_all(1.0, 0.0);
            self.write_plain_yr(values);
        } else {
            self.state = -1;
            self.plain_pq(values, 0.0, 0.0, false)?;
            self.write_plain_yr(values);
        }
        self.write_common(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let tau = t - self.start_time;
        self.read_inputs(values);
        if self.cfg.mode.is_learning() {
            self.learning_step(values, tau, h);
        } else {
            self.plain_pq(values, tau, h, true)?;
            self.write_plain_yr(values);
        }
        self.write_common(values);
        Ok(())
    }
}
