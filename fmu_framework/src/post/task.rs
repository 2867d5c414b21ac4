//! The wheeled robot's learning task (paper, Sec. 5.1): the states from the goal angle and the
//! direction of motion, the reward of a control step, and the action tables (brakes,
//! primitives, direct motor commands).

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
