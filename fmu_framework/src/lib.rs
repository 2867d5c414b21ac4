//! The goal-orientation framework FMUs: Preprocessing (N) and Postprocessing (M).
//!
//! The paper's "wires" between robot and controller are cut and two FMUs are plugged in
//! (Gauss–Seidel order Pre → controller(s) → Post → plant, see docs/design.md §1):
//!
//! - [`Preprocessing4`] / [`Preprocessing15`] (N): `xC[i] = (xR[i] − b_i q_i) / p_i` (Eq. 3) with
//!   the p, q that Post applied over the last step, or the general Eq. 2 (`general = true`);
//!   model G (`b`, or the matrix `B`) is learned online from the start ([`pre::ModelG`]).
//! - [`Postprocessing4`] / [`Postprocessing15`] (M): `yR[i] = p_i yC[i] + q_i` (Eq. 1) with p, q
//!   from the String parameter `mode` ([`MODES`]): `identity`, `fixed`, `external`,
//!   `schedule` (the hand), `qlearning` (the wheeled robot, Sec. 5.1) and, for the conclusion's
//!   thought experiments, `qlearning_primitives` and `qlearning_motor`, which replace the
//!   controller's command by the learner's action.
//!
//! Each model is its logic beside its FMI face (see `fmi2::variables` for the layout): [`pre`]
//! and [`post`] are usable without FMI (their parameter structs [`PreParams`], [`PostParams`]
//! declare the FMUs' parameters); [`pre_fmi`] and [`post_fmi`] are the FMU models
//! `Preprocessing<K>` and `Postprocessing<K>`, exported for K = 4 and 15 and for every count in
//! `GOS_FMU_CHANNELS` (`cargo xtask fmus --channels 3,7`; see `build.rs`). The Q-learning
//! modes need K = 4 (the wheeled robot): another count refuses them at initialization.
//!
//! # Decisions (not in the paper; see the item docs for details)
//!
//! - Time: every schedule time (`active_from`, `t_passive_end`, `t_decay_start`, `t_learn_end`,
//!   the decision grid) is the FMU's own time τ = t − start time. Comparisons allow 1e-6 of a
//!   step for the float drift of accumulated communication points; decision times are
//!   `t_passive_end + n · decision_interval` (products, no drift).
//! - Model G: `eps_b` = 0.01 ([`pre::DEFAULT_EPS_B`]); learns in every `do_step` (not in
//!   initialize) from the current `xR` and the `yR` input; `learn_b` (tunable) switches it.
//!   Eq. 2 falls back to Eq. 3 (with `b_i = B_ii`) when its denominator is tiny
//!   ([`pre::GENERAL_DEN_ABS`]); the local `fallbacks` counts that.
//! - States: ±5° belong to the side states, ±175° to "behind", a wheel-velocity sum of 0 is
//!   "forward" ([`post::goal_state`]). Output `state` and `action` are 0-based like the
//!   paper's s0..s5; `Q[s,a]` is 1-based (`Q[s+1,a+1]` = Q(s, a)). `action` is −1 while no
//!   decision is in force (passive phase, non-learning modes); `state` is −1 outside the learning modes.
//! - Reward: per control step, −1 if the goal moved to a side (on the wrapped angle difference),
//!   −`brake_penalty` (0.3, a magnitude) if the action in force over that step brakes; the goal
//!   jump is ignored in a step where `goal_index` changed (`ignore_goal_switch`); summed over the
//!   steps since the last decision; the output `reward` is that sum at the last decision.
//! - `learning_enabled = false` freezes the table and acts greedily (β = exploration = 0).
//! - Hand ramp: smoothstep of a linear progress, `ramp_time` 2 s ([`post::Ramp`]).
//! - Thought experiments: `stall_threshold` 0.1, `turn_ratio` 0.2
//!   ([`post::primitive_command`], [`post::motor_command`]); passive before
//!   `t_passive_end` (the controller's command passes through).
//! - Locals `Q[s,a]` (6 × 16) and `Qprim[s,a]` (7 × 6) exist in the 4-channel Post only; the
//!   1792-entry table of `qlearning_motor` is in the FMU state but not exposed as variables.

// Negated comparisons (`!(p > 0.0)`) are deliberate: they also reject NaN. Index loops over
// parallel per-channel arrays read closer to the equations than zipped iterators.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]

pub mod post;
pub mod post_fmi;
pub mod pre;
pub mod pre_fmi;

pub use post::{Mode, PostParams, MODES};
pub use post_fmi::{Postprocessing, Postprocessing15, Postprocessing4};
pub use pre::PreParams;
pub use pre_fmi::{Preprocessing, Preprocessing15, Preprocessing4};

include!(concat!(env!("OUT_DIR"), "/exported_fmus.rs"));
