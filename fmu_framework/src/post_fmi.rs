//! The FMI face of post-processing M: `Postprocessing<K>` for any channel count K (shipped:
//! [`Postprocessing4`], [`Postprocessing15`]): `y^R = p y^C + q` with the p, q source chosen
//! by the String parameter `mode`.

use fmi2::{
    Context, Model, ModelError, ModelSpec, PerCount, SpecBuilder, StringEnum, Values, Variables,
};
use serde::{Deserialize, Serialize};

use crate::post::{
    brake_p, goal_reward, goal_state, goal_state7, motor_command, primitive_command, wrap_deg,
    DecisionClock, Mode, Phase, PostParams, QLearner, Ramp, N_BRAKE_ACTIONS, N_PRIMITIVES,
    N_STATES6, N_STATES7,
};
use crate::pre::postprocess;

/// Inputs of Post: the controller's command and the context sensors.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "input")]
pub struct PostInputs {
    /// controller command y^C
    #[fmi(name = "yC", len = n, start = 0.0)]
    pub y_c: Vec<f64>,
    /// robot sensor (wheel velocity: direction of motion)
    #[fmi(name = "xR", len = n, start = 0.0)]
    pub x_r: Vec<f64>,
    /// angle to the goal, deg, positive = goal on the right
    #[fmi(unit = "deg", start = 0.0)]
    pub goal_angle: f64,
    /// index of the active goal
    #[fmi(start = 0)]
    pub goal_index: i32,
    /// schedule mode: true = closed (p=1, q=0), false = open
    #[fmi(start = false)]
    pub trigger: bool,
    /// external mode: p (> 0)
    #[fmi(len = n, start = 1.0)]
    pub p_in: Vec<f64>,
    /// external mode: q
    #[fmi(len = n, start = 0.0)]
    pub q_in: Vec<f64>,
}

/// Outputs of Post. `yR`, `p`, `q` and `state` are computed at initialization from the inputs
/// and the mode's parameters (which ones depends on the mode: declared as depending on every
/// known, FMI 2.0 section 2.2.8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, fmi2::Variables)]
#[fmi(causality = "output")]
pub struct PostOutputs {
    /// motor command to the robot y^R
    #[fmi(name = "yR", len = n, calculated)]
    pub y_r: Vec<f64>,
    /// applied p
    #[fmi(len = n, calculated)]
    pub p: Vec<f64>,
    /// applied q
    #[fmi(len = n, calculated)]
    pub q: Vec<f64>,
    /// learner state (0-based as in the paper), -1 outside learning modes
    #[fmi(calculated)]
    pub state: i32,
    /// action in force (0-based), -1 if none
    #[fmi(start = -1)]
    pub action: i32,
    /// summed reward of the last decision
    #[fmi(start = 0.0)]
    pub reward: f64,
}

/// Locals of Post. The Q tables exist in the 4-channel Post only (the wheeled robot's).
#[derive(Clone, Debug, PartialEq, fmi2::Variables)]
#[fmi(causality = "local")]
pub struct PostLocals {
    /// effective learning rate now
    #[fmi(start = 0.0)]
    pub beta: f64,
    /// effective exploration rate now
    #[fmi(start = 0.0)]
    pub exploration: f64,
    /// decisions made since the start
    #[fmi(start = 0)]
    pub decisions: i32,
    /// schedule: ramp progress (0 closed, 1 open) before smoothing
    #[fmi(start = 0.0)]
    pub ramp_level: f64,
    /// qlearning: Q(state s-1, action a-1)
    #[fmi(name = "Q", start = 0.0, matrix = (if n == 4 { N_STATES6 } else { 0 }, N_BRAKE_ACTIONS))]
    pub q_table: Vec<f64>,
    /// qlearning_primitives: Q(state s-1, primitive a-1)
    #[fmi(name = "Qprim", start = 0.0, matrix = (if n == 4 { N_STATES7 } else { 0 }, N_PRIMITIVES))]
    pub q_prim: Vec<f64>,
}

/// The description and handles of one `Postprocessing<K>`.
pub type PostTable = fmi2::Table<PostInputs, PostOutputs, PostParams, PostLocals>;

fn build(k: usize) -> PostTable {
    let mut sb = SpecBuilder::new(
        &format!("Postprocessing{k}"),
        &format!(
            "Goal-orientation framework, post-processing M with {k} channels: y^R = p y^C + q (Eq. 1); \
             p, q from the parameter mode ({}; the last two replace the command)",
            Mode::VALUES.join(" | ")
        ),
    );
    sb.default_experiment(0.0, 10.0, 0.1);
    fmi2::Table::new(sb, k)
}

/// The table for `K`, built once (see [`crate::pre_fmi::pre_tables`]).
pub fn post_tables<const K: usize>() -> &'static PostTable {
    static TABLES: PerCount<PostTable> = PerCount::new();
    TABLES.get(K, build)
}

/// Post-processing M with `K` channels. See the crate documentation for the modes.
///
/// Timing: a step at communication point t reads y^C(t) and the context sensors at t and
/// writes the y^R (and p, q) that the plant holds over [t, t + h]. The FMU's own time is
/// τ = t − start time; every schedule time (`active_from`, `t_passive_end`, ...) is in τ.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Postprocessing<const K: usize> {
    cfg: PostParams,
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
    beta: f64,
    exploration: f64,
    /// The inputs of the current step.
    inputs: PostInputs,
    /// The outputs being computed (`state` is the learner's state).
    out: PostOutputs,
}

/// Post-processing for the wheeled robot (4 wheels; all modes).
pub type Postprocessing4 = Postprocessing<4>;
/// Post-processing for the hand (15 joints; every mode but the Q-learning ones).
pub type Postprocessing15 = Postprocessing<15>;

impl<const K: usize> Postprocessing<K> {
    fn vars() -> &'static PostTable {
        post_tables::<K>()
    }

    /// The validated configuration (after initialize).
    pub fn config(&self) -> &PostParams {
        &self.cfg
    }

    /// The Q-learner of the learning modes (after initialize).
    pub fn learner(&self) -> Option<&QLearner> {
        self.learner.as_ref()
    }

    fn read_inputs(&mut self, values: &Values) -> Result<(), ModelError> {
        self.inputs
            .try_read_into(values, &Self::vars().inputs)
            .map_err(ModelError::error)
    }

    /// Tolerance for comparing τ with schedule times: absorbs the rounding drift of
    /// accumulated communication points, far below any step size.
    fn tol(&self, h: f64) -> f64 {
        1e-6 * h.min(self.cfg.decision_interval)
    }

    fn learner_state(&self) -> usize {
        let alpha = self.inputs.goal_angle;
        match self.cfg.mode {
            Mode::QLearning => goal_state(alpha, self.inputs.x_r.iter().sum()),
            _ => goal_state7(alpha, &self.inputs.x_r, self.cfg.stall_threshold),
        }
    }

    /// Sets the outputs p, q for the non-learning modes at τ; `advance` moves the ramp by `h`.
    fn plain_pq(&mut self, tau: f64, h: f64, advance: bool) -> Result<(), ModelError> {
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
                    let p = self.inputs.p_in[i];
                    if !(p > 0.0) {
                        return Err(ModelError::error(format!(
                            "input p_in[{}] = {p} must be > 0 (Eq. 1 needs p_i > 0)",
                            i + 1
                        )));
                    }
                    self.out.p[i] = p;
                    self.out.q[i] = self.inputs.q_in[i];
                }
            }
            Mode::Schedule => {
                if advance && active {
                    let open = !self.inputs.trigger;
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
        self.out.p.iter_mut().for_each(|x| *x = p);
        self.out.q.iter_mut().for_each(|x| *x = q);
    }

    /// One control step of a learning mode; sets yR itself.
    fn learning_step(&mut self, values: &Values, tau: f64, h: f64) {
        let v = Self::vars();
        let tol = self.tol(h);
        let alpha = wrap_deg(self.inputs.goal_angle);
        let goal = self.inputs.goal_index;
        let schedule = self.cfg.schedule();
        let phase = schedule.phase(tau, tol);
        let s = self.learner_state();
        self.out.state = s as i32;

        // Reward of the control step that just ended, credited to the decision in force.
        if phase != Phase::Passive && self.action.is_some() {
            let ignore = self.cfg.ignore_goal_switch && goal != self.goal_prev;
            let mut r = goal_reward(alpha, self.alpha_prev, ignore);
            if self.braked_prev {
                r -= self.cfg.brake_penalty;
            }
            self.r_acc += r;
        }

        let enabled = values.bool(v.params.learning_enabled);
        let (beta, expl) = if enabled {
            schedule.rates(tau, tol)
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
                self.out.y_r.copy_from_slice(&self.inputs.y_c);
            }
            (_, Some(a)) => match self.cfg.mode {
                Mode::QLearning => {
                    for i in 0..K {
                        self.out.p[i] = brake_p(a, i, self.cfg.p_brake);
                        self.out.q[i] = 0.0;
                        self.out.y_r[i] = postprocess(self.inputs.y_c[i], self.out.p[i], 0.0);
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
                    self.out.y_r.copy_from_slice(&cmd[..K]);
                }
                _ => unreachable!(),
            },
        }
        self.alpha_prev = alpha;
        self.goal_prev = goal;
    }

    /// Writes the outputs and the locals.
    fn write_common(&mut self, values: &mut Values) {
        let v = Self::vars();
        self.out.action = self.action.map_or(-1, |a| a as i32);
        self.out.reward = self.last_reward;
        self.out.write(values, &v.outputs);
        // The locals straight from the state: a `PostLocals` copy would hold the Q tables twice.
        let l = &v.locals;
        values.set_real(l.beta, self.beta);
        values.set_real(l.exploration, self.exploration);
        values.set_int(l.decisions, self.decisions);
        values.set_real(l.ramp_level, self.ramp.level);
        if let Some(learner) = &self.learner {
            let dst = match self.cfg.mode {
                Mode::QLearning => &l.q_table,
                Mode::QLearningPrimitives => &l.q_prim,
                _ => return,
            };
            for (h, &x) in dst.iter().zip(learner.table()) {
                values.set_real(*h, x);
            }
        }
    }

    fn plain_yr(&mut self) {
        let o = &mut self.out;
        for i in 0..K {
            o.y_r[i] = postprocess(self.inputs.y_c[i], o.p[i], o.q[i]);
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
                if self.action.is_some_and(|a| a >= na)
                    || !(-1..ns as i32).contains(&self.out.state)
                {
                    return Err("the current state or action is outside the Q table".into());
                }
            }
            (None, None) => {}
            _ => return Err("the Q-learner does not match the mode".into()),
        }
        let c = &self.clock;
        if c.anchor != self.cfg.t_passive_end || c.interval != self.cfg.decision_interval {
            return Err("the decision clock does not match the schedule".into());
        }
        let (i, o) = (&self.inputs, &self.out);
        let vectors = [&i.y_c, &i.x_r, &i.p_in, &i.q_in, &o.y_r, &o.p, &o.q];
        if !vectors
            .iter()
            .all(|v| v.len() == K && v.iter().all(|x| x.is_finite()))
        {
            return Err("a channel buffer has the wrong length or a non-finite entry".into());
        }
        let scalars = [
            i.goal_angle,
            o.reward,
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

    fn instantiate(values: &Values, _ctx: &Context) -> Result<Self, ModelError> {
        // Everything at its start value, from the table (`values` holds the start values).
        let t = Self::vars();
        let cfg = PostParams::try_read(values, &t.params).map_err(ModelError::error)?;
        let mut out = PostOutputs::try_read(values, &t.outputs).map_err(ModelError::error)?;
        // Before initialization the outputs are calculated from nothing: the identity.
        out.p.iter_mut().for_each(|p| *p = 1.0);
        out.state = -1;
        Ok(Postprocessing {
            clock: DecisionClock::new(cfg.t_passive_end, cfg.decision_interval),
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
            beta: 0.0,
            exploration: 0.0,
            inputs: PostInputs::try_read(values, &t.inputs).map_err(ModelError::error)?,
            out,
        })
    }

    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        _ctx: &Context,
    ) -> Result<(), ModelError> {
        let cfg = PostParams::try_read(values, &Self::vars().params)
            .map_err(|e| ModelError::error(format!("parameter {e}")))?;
        cfg.validate(K).map_err(ModelError::error)?;
        self.cfg = cfg;
        self.start_time = start_time;
        self.ramp = Ramp { level: 0.0 };
        self.clock = DecisionClock::new(self.cfg.t_passive_end, self.cfg.decision_interval);
        self.learner = self.cfg.mode.table_shape().map(|(ns, na)| {
            // Sign-extending the i32 keeps distinct seeds distinct.
            QLearner::new(ns, na, self.cfg.seed as i64 as u64)
        });
        self.read_inputs(values)?;
        self.alpha_prev = wrap_deg(self.inputs.goal_angle);
        self.goal_prev = self.inputs.goal_index;
        self.braked_prev = false;
        self.r_acc = 0.0;
        self.action = None;
        self.last_reward = 0.0;
        self.decisions = 0;
        self.beta = 0.0;
        self.exploration = 0.0;
        if self.cfg.mode.is_learning() {
            // Outputs at the start time: passive (no decision is made before the first step).
            self.out.state = self.learner_state() as i32;
            self.set_all(1.0, 0.0);
        } else {
            self.out.state = -1;
            self.plain_pq(0.0, 0.0, false)?;
        }
        self.plain_yr();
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
        self.read_inputs(values)?;
        if self.cfg.mode.is_learning() {
            self.learning_step(values, tau, h);
        } else {
            self.plain_pq(tau, h, true)?;
            self.plain_yr();
        }
        self.write_common(values);
        Ok(())
    }
}
