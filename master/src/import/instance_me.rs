//! FMI 2.0 Model Exchange (section 3): an ME instance that the rest of the master steps like a
//! Co-Simulation one. `do_step(t, h)` integrates from t to t + h with the chosen solver and
//! handles the events on the way: time events (`nextEventTime`), state events (a sign change of
//! an event indicator, located by the solver's root finding), step events
//! (`fmi2CompletedIntegratorStep`) and `terminateSimulation`.

use super::me_bdf::{Callbacks, History, V};
use super::{Instance, Result};
use crate::error::{Error, TerminatedBy};
use crate::import::functions::Fmi2MeFunctions;
use crate::import::functions3::Fmi3MeFunctions;
use diffsol::BdfState;
use fmi2_abi::*;
use std::rc::Rc;

/// Which of an FMU's interfaces an instance uses (SSP 1.0's `implementation`, fmpy's
/// `fmi_type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InterfaceType {
    CoSimulation,
    ModelExchange,
}

impl InterfaceType {
    /// `CoSimulation` or `ModelExchange`, as FMI and SSP spell them.
    pub fn from_name(s: &str) -> Option<InterfaceType> {
        match s {
            "CoSimulation" => Some(InterfaceType::CoSimulation),
            "ModelExchange" => Some(InterfaceType::ModelExchange),
            _ => None,
        }
    }
}

/// The integration method of a Model Exchange instance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Solver {
    /// Variable-step, variable-order BDF (the `diffsol` crate), with the event indicators'
    /// roots located by its root finding and the Jacobian from the FMU's directional
    /// derivatives where it provides them; fmpy's and the CLI's name for it is `cvode`.
    #[default]
    Bdf,
    /// Fixed-step explicit Euler with fmpy's `Euler` call sequence: one step per
    /// communication step (cut at time events), state events at the step's end.
    Euler,
}

impl Solver {
    /// `cvode`/`bdf` or `euler` (any case), as fmpy's `solver=` names them.
    pub fn from_name(s: &str) -> Option<Solver> {
        match s.to_ascii_lowercase().as_str() {
            "cvode" | "bdf" => Some(Solver::Bdf),
            "euler" => Some(Solver::Euler),
            _ => None,
        }
    }

    pub(super) fn name(self) -> &'static str {
        match self {
            Solver::Bdf => "BDF (diffsol)",
            Solver::Euler => "Euler",
        }
    }
}

/// How a Model Exchange instance is integrated.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeOptions {
    /// The solver; the variable-step one's relative tolerance is the instance's tolerance
    /// ([`Instance::set_tolerance`]; 1e-5 if none, as fmpy), its absolute tolerances that
    /// times each state's nominal (as fmpy's CVode).
    pub solver: Solver,
    /// `fmi2NewDiscreteStates` calls of one event before it is an error.
    pub max_event_iterations: usize,
    /// fmpy's `record_events`: a run of one FMU records a row just before and just after
    /// each event, at its time, besides the rows of the communication points (the CLI and
    /// Python default it to true, as fmpy). Rows of a system are its communication points
    /// only: its Model Exchange components record no event rows.
    pub record_events: bool,
}

impl Default for MeOptions {
    fn default() -> Self {
        MeOptions {
            solver: Solver::Bdf,
            max_event_iterations: 1000,
            record_events: false,
        }
    }
}

/// The Model Exchange calls of one FMI version (FMI 2.0 section 3.2, FMI 3.0 section 3.2),
/// behind which the one integrator below works. The vector, time and mode calls have the
/// same C signatures in both versions; the event iteration's and the completed step's differ.
#[derive(Clone, Copy)]
pub(super) struct MeCalls {
    enter_event_mode: me2::EnterEventModeFn,
    enter_continuous_time_mode: me2::EnterContinuousTimeModeFn,
    pub(super) set_time: me2::SetTimeFn,
    pub(super) set_continuous_states: me2::SetContinuousStatesFn,
    pub(super) get_derivatives: me2::GetVectorFn,
    pub(super) get_event_indicators: me2::GetVectorFn,
    pub(super) get_continuous_states: me2::GetVectorFn,
    pub(super) get_nominals_of_continuous_states: me2::GetVectorFn,
    version: MeVersion,
    pub(super) names: &'static MeNames,
}

#[derive(Clone, Copy)]
enum MeVersion {
    Fmi2 {
        new_discrete_states: me2::NewDiscreteStatesFn,
        completed_integrator_step: me2::CompletedIntegratorStepFn,
    },
    Fmi3 {
        update_discrete_states: fmi2_abi::fmi3::functions::UpdateDiscreteStatesFn,
        completed_integrator_step: fmi2_abi::fmi3::functions::CompletedIntegratorStepFn,
        counts: [(
            fmi2_abi::fmi3::functions::GetNumberOfContinuousStatesFn,
            &'static str,
        ); 2],
    },
}

/// The names of a version's calls (for errors) and how its terminateSimulation is reported.
pub(super) struct MeNames {
    enter_event_mode: &'static str,
    new_discrete_states: &'static str,
    enter_continuous_time_mode: &'static str,
    completed_integrator_step: &'static str,
    pub(super) set_time: &'static str,
    pub(super) set_continuous_states: &'static str,
    pub(super) get_derivatives: &'static str,
    pub(super) get_event_indicators: &'static str,
    pub(super) get_continuous_states: &'static str,
    pub(super) get_nominals_of_continuous_states: &'static str,
    terminated_in_event: TerminatedBy,
    terminated_in_step: TerminatedBy,
}

const NAMES2: MeNames = MeNames {
    enter_event_mode: "fmi2EnterEventMode",
    new_discrete_states: "fmi2NewDiscreteStates",
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode",
    completed_integrator_step: "fmi2CompletedIntegratorStep",
    set_time: "fmi2SetTime",
    set_continuous_states: "fmi2SetContinuousStates",
    get_derivatives: "fmi2GetDerivatives",
    get_event_indicators: "fmi2GetEventIndicators",
    get_continuous_states: "fmi2GetContinuousStates",
    get_nominals_of_continuous_states: "fmi2GetNominalsOfContinuousStates",
    terminated_in_event: TerminatedBy::Fmi2NewDiscreteStates,
    terminated_in_step: TerminatedBy::Fmi2CompletedIntegratorStep,
};

const NAMES3: MeNames = MeNames {
    enter_event_mode: "fmi3EnterEventMode",
    new_discrete_states: "fmi3UpdateDiscreteStates",
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode",
    completed_integrator_step: "fmi3CompletedIntegratorStep",
    set_time: "fmi3SetTime",
    set_continuous_states: "fmi3SetContinuousStates",
    get_derivatives: "fmi3GetContinuousStateDerivatives",
    get_event_indicators: "fmi3GetEventIndicators",
    get_continuous_states: "fmi3GetContinuousStates",
    get_nominals_of_continuous_states: "fmi3GetNominalsOfContinuousStates",
    terminated_in_event: TerminatedBy::Fmi3UpdateDiscreteStates,
    terminated_in_step: TerminatedBy::Fmi3CompletedIntegratorStep,
};

/// What one call of the event iteration reported (`fmi2EventInfo`, or the out arguments of
/// `fmi3UpdateDiscreteStates`). The solver restarts after every event, so the nominals and
/// values of the states are read anew whether or not they changed.
#[derive(Clone, Copy, Default)]
struct Discrete {
    needed: bool,
    terminate: bool,
    next: Option<f64>,
}

impl MeCalls {
    /// The FMI 2.0 calls.
    pub(super) fn fmi2(f: Fmi2MeFunctions) -> MeCalls {
        MeCalls {
            enter_event_mode: f.enter_event_mode,
            enter_continuous_time_mode: f.enter_continuous_time_mode,
            set_time: f.set_time,
            set_continuous_states: f.set_continuous_states,
            get_derivatives: f.get_derivatives,
            get_event_indicators: f.get_event_indicators,
            get_continuous_states: f.get_continuous_states,
            get_nominals_of_continuous_states: f.get_nominals_of_continuous_states,
            version: MeVersion::Fmi2 {
                new_discrete_states: f.new_discrete_states,
                completed_integrator_step: f.completed_integrator_step,
            },
            names: &NAMES2,
        }
    }

    /// The FMI 3.0 calls.
    pub(super) fn fmi3(f: Fmi3MeFunctions) -> MeCalls {
        MeCalls {
            enter_event_mode: f.enter_event_mode,
            enter_continuous_time_mode: f.enter_continuous_time_mode,
            set_time: f.set_time,
            set_continuous_states: f.set_continuous_states,
            get_derivatives: f.get_continuous_state_derivatives,
            get_event_indicators: f.get_event_indicators,
            get_continuous_states: f.get_continuous_states,
            get_nominals_of_continuous_states: f.get_nominals_of_continuous_states,
            version: MeVersion::Fmi3 {
                update_discrete_states: f.update_discrete_states,
                completed_integrator_step: f.completed_integrator_step,
                counts: [
                    (
                        f.get_number_of_continuous_states,
                        "fmi3GetNumberOfContinuousStates",
                    ),
                    (
                        f.get_number_of_event_indicators,
                        "fmi3GetNumberOfEventIndicators",
                    ),
                ],
            },
            names: &NAMES3,
        }
    }

    /// `fmi2NewDiscreteStates` or `fmi3UpdateDiscreteStates`.
    ///
    /// # Safety
    /// `c` is a valid instance of this version in Event Mode.
    unsafe fn update_discrete_states(&self, c: Fmi2Component) -> (RawStatus, Discrete) {
        match self.version {
            MeVersion::Fmi2 {
                new_discrete_states,
                ..
            } => {
                let mut info = Fmi2EventInfo::default();
                let s = new_discrete_states(c, &mut info);
                let d = Discrete {
                    needed: info.new_discrete_states_needed != FMI2_FALSE,
                    terminate: info.terminate_simulation != FMI2_FALSE,
                    next: (info.next_event_time_defined != FMI2_FALSE)
                        .then_some(info.next_event_time),
                };
                (s, d)
            }
            MeVersion::Fmi3 {
                update_discrete_states,
                ..
            } => {
                let (mut needed, mut terminate, mut nominals, mut values, mut defined) =
                    (0u8, 0u8, 0u8, 0u8, 0u8);
                let mut next = 0.0;
                let s = update_discrete_states(
                    c,
                    &mut needed,
                    &mut terminate,
                    &mut nominals,
                    &mut values,
                    &mut defined,
                    &mut next,
                );
                let d = Discrete {
                    needed: needed != 0,
                    terminate: terminate != 0,
                    next: (defined != 0).then_some(next),
                };
                (s, d)
            }
        }
    }

    /// `fmi2CompletedIntegratorStep` or `fmi3CompletedIntegratorStep`: status, enterEventMode,
    /// terminateSimulation.
    ///
    /// # Safety
    /// `c` is a valid instance of this version in Continuous-Time Mode.
    unsafe fn completed_integrator_step(
        &self,
        c: Fmi2Component,
        no_prior: bool,
    ) -> (RawStatus, bool, bool) {
        match self.version {
            MeVersion::Fmi2 {
                completed_integrator_step,
                ..
            } => {
                let (mut enter, mut terminate) = (FMI2_FALSE, FMI2_FALSE);
                let s = completed_integrator_step(
                    c,
                    no_prior as Fmi2Boolean,
                    &mut enter,
                    &mut terminate,
                );
                (s, enter != FMI2_FALSE, terminate != FMI2_FALSE)
            }
            MeVersion::Fmi3 {
                completed_integrator_step,
                ..
            } => {
                let (mut enter, mut terminate) = (0u8, 0u8);
                let s = completed_integrator_step(c, no_prior as u8, &mut enter, &mut terminate);
                (s, enter != 0, terminate != 0)
            }
        }
    }
}

use fmi2_abi::functions::model_exchange as me2;

/// The integrator's side of a Model Exchange instance.
pub(super) struct Me {
    pub(super) f: MeCalls,
    opts: MeOptions,
    pub(super) nx: usize,
    /// Event indicators at the end of the last step (or event).
    pub(super) z: Vec<f64>,
    z_new: Vec<f64>,
    pub(super) next_event: Option<f64>,
    needs_completed_step: bool,
    /// The BDF, kept across communication steps; `None` after an event: the next step
    /// starts afresh from the FMU's states.
    pub(super) bdf: Option<History>,
    /// The BDF's callbacks, made at the first BDF step.
    pub(super) callbacks: Option<Rc<Callbacks>>,
    /// Nothing but the states and time changes the derivatives in Continuous-Time Mode (no
    /// inputs: FMI 2.0 3.2.3 allows setting only continuous inputs there), so the BDF may
    /// step past a communication point and interpolate there, as CVode's CV_NORMAL in fmpy.
    pub(super) no_inputs: bool,
    /// The stop time given to `fmi2SetupExperiment`: the BDF never steps past it.
    pub(super) stop: Option<f64>,
    /// The nominals of the states, read once after each event.
    pub(super) nominals: Option<Vec<f64>>,
    /// Solver histories kept for FMU states ([`MeMark::solver`]), the newest last.
    saved: Vec<(u64, Kept)>,
    next_id: u64,
    /// The variables of event rows (Real, Integer, Boolean) and the rows taken since the
    /// last [`Instance::take_event_rows`]; `None`: no event rows.
    events: Option<([Vec<u32>; 3], Vec<EventRow>)>,
}

/// The values of an instance's recorded variables at an event (see
/// [`MeOptions::record_events`]), in the order of [`Instance::record_events`]' references.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EventRow {
    pub time: f64,
    pub real: Vec<f64>,
    pub integer: Vec<i128>,
    pub boolean: Vec<i32>,
}

/// A saved BDF history and the time of the FMU's states it gave: its own time, or an earlier
/// one where it was interpolated.
type Kept = (BdfState<V>, f64);

/// How many solver histories an instance keeps for its FMU states; restoring an older one
/// restarts the solver (a result within the tolerance, not bit for bit).
const KEPT_HISTORIES: usize = 64;

/// What an FMU state of a Model Exchange instance carries besides the FMU's own state: the
/// next time event and the solver's history.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct MeMark {
    next_event: Option<f64>,
    /// Key of the solver history in `Me::saved` (0: none).
    solver: u64,
}

impl MeMark {
    /// Its size appended to serialized FMU bytes.
    pub(super) const BYTES: usize = 17;

    pub(super) fn to_bytes(self) -> [u8; Self::BYTES] {
        let mut b = [0u8; Self::BYTES];
        b[0] = self.next_event.is_some() as u8;
        b[1..9].copy_from_slice(&self.next_event.unwrap_or(0.0).to_le_bytes());
        b[9..].copy_from_slice(&self.solver.to_le_bytes());
        b
    }

    pub(super) fn from_bytes(b: &[u8]) -> MeMark {
        let t = f64::from_le_bytes(b[1..9].try_into().expect("8 bytes"));
        MeMark {
            next_event: (b[0] != 0).then_some(t),
            solver: u64::from_le_bytes(b[9..17].try_into().expect("8 bytes")),
        }
    }
}

impl Me {
    /// After `fmi2Reset`: no time event, no solver history.
    pub(super) fn reset(&mut self) {
        self.next_event = None;
        self.bdf = None;
        self.nominals = None;
    }
}

/// The first failed FMU call inside a solver callback.
#[derive(Clone, Copy)]
pub(super) struct Failed {
    pub(super) function: &'static str,
    pub(super) raw: RawStatus,
    pub(super) time: f64,
}

/// `math.isclose` with its defaults, as fmpy compares times.
fn isclose(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl Instance {
    /// Becomes a Model Exchange instance (right after `fmi2Instantiate` with
    /// fmi2ModelExchange or `fmi3InstantiateModelExchange`).
    pub(super) fn attach_me(&mut self, f: MeCalls, opts: MeOptions) {
        let md = &self.fmu.md;
        let nz = md.number_of_event_indicators;
        self.me = Some(Box::new(Me {
            f,
            opts,
            nx: md.derivatives.len(),
            z: vec![0.0; nz],
            z_new: vec![0.0; nz],
            next_event: None,
            needs_completed_step: md
                .model_exchange
                .as_ref()
                .is_none_or(|m| m.needs_completed_integrator_step),
            bdf: None,
            callbacks: None,
            no_inputs: !md
                .variables
                .iter()
                .any(|v| v.causality == fmi2_abi::Causality::Input),
            stop: None,
            nominals: None,
            saved: Vec::new(),
            next_id: 1,
            events: None,
        }));
    }

    /// True for a Model Exchange instance.
    pub fn is_model_exchange(&self) -> bool {
        self.me.is_some() || self.remote.as_ref().is_some_and(|r| r.is_me())
    }

    /// A failed call's status, as its FMI version reads it.
    #[cold]
    pub(super) fn me_status(&mut self, raw: RawStatus, function: &'static str) -> Result<()> {
        if self.v3.is_some() {
            self.status3(raw, function)
        } else {
            self.status(raw, function)
        }
    }

    pub(super) fn me(&mut self) -> &mut Me {
        self.me.as_deref_mut().expect("a Model Exchange instance")
    }

    /// After `fmi2ExitInitializationMode` (now in Event Mode): the event iteration, then
    /// Continuous-Time Mode (FMI 2.0 section 3.2.3).
    pub(super) fn me_after_initialization(&mut self) -> Result<()> {
        let t = self.time;
        let (f, nx, nz) = {
            let me = self.me();
            (me.f, me.nx, me.z.len())
        };
        // FMI 3.0 section 3.2.1: the FMU's own counts, which the master's vectors must match.
        if let MeVersion::Fmi3 { counts, .. } = f.version {
            for ((get, name), want) in counts.into_iter().zip([nx, nz]) {
                let mut n = 0usize;
                // SAFETY: valid instance, out pointer.
                let s = unsafe { get(self.c, &mut n) };
                if s != 0 {
                    self.me_status(s, name)?;
                }
                if n != want {
                    self.failed = true;
                    return Err(Error::system(format!(
                        "{}: {name} returned {n}, the modelDescription.xml declares {want}",
                        self.name
                    )));
                }
            }
        }
        self.me_event_iteration(t, true)
    }

    /// `fmi2NewDiscreteStates` until no new discrete states are needed (at most
    /// `max_event_iterations` times), then `fmi2EnterContinuousTimeMode`; the solver restarts,
    /// with the event indicators read anew if `indicators`.
    fn me_event_iteration(&mut self, t: f64, indicators: bool) -> Result<()> {
        let (f, max) = {
            let me = self.me();
            (me.f, me.opts.max_event_iterations)
        };
        let mut info = Discrete::default();
        let mut converged = false;
        for _ in 0..max {
            // SAFETY: valid component.
            let (s, i) = unsafe { f.update_discrete_states(self.c) };
            info = i;
            if s != 0 {
                self.me_status(s, f.names.new_discrete_states)?;
            }
            if info.terminate {
                return Err(Error::Terminated {
                    instance: self.name.clone(),
                    by: f.names.terminated_in_event,
                    time: t,
                    messages: self.log.take_errors(),
                });
            }
            if !info.needed {
                converged = true;
                break;
            }
        }
        if !converged {
            self.failed = true;
            return Err(Error::system(format!(
                "{}: the event iteration at t = {t} did not converge: {} still needs an \
                 update of the discrete states after {max} calls",
                self.name, f.names.new_discrete_states
            )));
        }
        // SAFETY: valid component.
        let s = unsafe { (f.enter_continuous_time_mode)(self.c) };
        if s != 0 {
            self.me_status(s, f.names.enter_continuous_time_mode)?;
        }
        {
            let me = self.me();
            me.next_event = info.next;
            me.bdf = None;
            me.nominals = None;
        }
        if !indicators {
            return Ok(());
        }
        self.me_read_indicators(true)
    }

    /// `fmi2GetEventIndicators` into `z` (`current`) or `z_new`.
    pub(super) fn me_read_indicators(&mut self, current: bool) -> Result<()> {
        let c = self.c;
        let me = self.me.as_deref_mut().expect("a Model Exchange instance");
        if me.z.is_empty() {
            return Ok(());
        }
        let f = me.f;
        let out = if current { &mut me.z } else { &mut me.z_new };
        // SAFETY: valid component, a buffer of nz values.
        let s = unsafe { (f.get_event_indicators)(c, out.as_mut_ptr(), out.len()) };
        if s != 0 {
            self.me_status(s, f.names.get_event_indicators)?;
        }
        Ok(())
    }

    /// An event at `t`: Event Mode, the event iteration, back to Continuous-Time Mode.
    fn me_event(&mut self, t: f64) -> Result<()> {
        let f = self.me().f;
        // SAFETY: valid component.
        let s = unsafe { (f.enter_event_mode)(self.c) };
        if s != 0 {
            self.me_status(s, f.names.enter_event_mode)?;
        }
        // Euler, as fmpy's ForwardEuler (whose reset does nothing), compares the next step's
        // indicators with those before the event: an event that moves an indicator across
        // zero (the ball's h < 0 set to 0) is followed by a state event at the next step, so
        // that the recorded event rows are fmpy's.
        let indicators = self.me().opts.solver != Solver::Euler;
        self.me_event_iteration(t, indicators)
    }

    /// `fmi2SetTime`.
    pub(super) fn me_set_time(&mut self, t: f64) -> Result<()> {
        let f = self.me().f;
        // SAFETY: valid component.
        let s = unsafe { (f.set_time)(self.c, t) };
        if s != 0 {
            self.me_status(s, f.names.set_time)?;
        }
        Ok(())
    }

    /// Integrates from `t` to `t + h` (the communication step of a Co-Simulation instance).
    pub(super) fn do_step_me(&mut self, t: f64, h: f64) -> Result<()> {
        let t_end = t + h;
        let mut time = t;
        // Events at one instant, one after the other (a chattering indicator) end the run.
        let mut stuck = 0;
        while time < t_end && !isclose(time, t_end) {
            // fmpy's choice of the next point: the step's end, or a time event before it.
            let mut target = t_end;
            let mut time_event = false;
            if let Some(te) = self.me().next_event {
                if target > te && !isclose(target, te) {
                    target = te.max(time);
                }
                time_event = isclose(target, te) || te <= time;
            }
            let solver = self.me().opts.solver;
            let (reached, state_event) = match solver {
                Solver::Euler => self.me_euler(time, target)?,
                Solver::Bdf => self.me_bdf(time, target)?,
            };
            self.time = reached;
            let step_event = self.me_completed_step(reached)?;
            let time_event = time_event && reached == target;
            if time_event || state_event || step_event {
                // fmpy's record_events: the row before the event, and the one after it
                // unless the communication point's row is that one.
                self.me_event_row(reached)?;
                self.me_event(reached)?;
                if !isclose(reached, t_end) {
                    self.me_event_row(reached)?;
                }
            }
            stuck = if reached > time { 0 } else { stuck + 1 };
            if stuck > 100 {
                self.failed = true;
                return Err(Error::system(format!(
                    "{}: solver {}: no progress at t = {time}: {stuck} events at that time",
                    self.name,
                    solver.name()
                )));
            }
            time = reached;
        }
        self.time = t_end;
        Ok(())
    }

    /// Records the event row at `t` if event rows are recorded.
    fn me_event_row(&mut self, t: f64) -> Result<()> {
        let Some((vrs, mut rows)) = self.me().events.take() else {
            return Ok(());
        };
        let mut row = EventRow {
            time: t,
            real: vec![0.0; vrs[0].len()],
            integer: vec![0; vrs[1].len()],
            boolean: vec![0; vrs[2].len()],
        };
        let read = (|| {
            if !vrs[0].is_empty() {
                self.get_real(&vrs[0], &mut row.real)?;
            }
            if !vrs[1].is_empty() {
                self.get_integer(&vrs[1], &mut row.integer)?;
            }
            if !vrs[2].is_empty() {
                self.get_boolean(&vrs[2], &mut row.boolean)?;
            }
            Ok(())
        })();
        if read.is_ok() {
            rows.push(row);
        }
        self.me().events = Some((vrs, rows));
        read
    }

    /// A value was set: the BDF's history must not go on as it was (see
    /// [`Instance::me_history_after_set`]). Inline: for a Co-Simulation instance it is one test
    /// on the hot path of every set.
    #[inline(always)]
    pub(super) fn me_values_set(&mut self) {
        if self.me.is_some() {
            self.me_history_after_set();
        }
    }

    #[inline(never)]
    fn me_history_after_set(&mut self) {
        let me = self.me();
        me.bdf = match me.bdf.take() {
            // A history that went past the FMU's time (computed with the old values) is no
            // longer the solution there.
            Some(h) if h.t() != h.at() => None,
            // A running solver's root finding and Jacobian saw the old values: it starts anew
            // from its history (as after a restored FMU state).
            h => h.map(History::stopped),
        };
    }

    /// From now on, event rows of these variables (Real, Integer, Boolean value references)
    /// are taken (see [`MeOptions::record_events`]); none for a Co-Simulation instance.
    pub fn record_events(&mut self, vrs: [Vec<u32>; 3]) {
        if let Some(me) = self.me.as_deref_mut() {
            me.events = Some((vrs, Vec::new()));
        } else if let Some(r) = self.remote.as_deref_mut().filter(|r| r.is_me()) {
            r.record_events(&vrs);
        }
    }

    /// The event rows taken since the last call, oldest first.
    pub fn take_event_rows(&mut self) -> Result<Vec<EventRow>> {
        if let Some(r) = self.remote.as_deref_mut() {
            return r.take_event_rows();
        }
        Ok(
            match self.me.as_deref_mut().and_then(|m| m.events.as_mut()) {
                Some((_, rows)) => std::mem::take(rows),
                None => Vec::new(),
            },
        )
    }

    /// `fmi2CompletedIntegratorStep` if the FMU needs it: true if it asks for an event;
    /// its terminateSimulation is [`Error::Terminated`].
    fn me_completed_step(&mut self, t: f64) -> Result<bool> {
        if !self.me().needs_completed_step {
            return Ok(false);
        }
        let f = self.me().f;
        // SAFETY: valid component.
        let (s, enter, terminate) =
            unsafe { f.completed_integrator_step(self.c, !self.may_restore) };
        if s != 0 {
            self.me_status(s, f.names.completed_integrator_step)?;
        }
        if terminate {
            return Err(Error::Terminated {
                instance: self.name.clone(),
                by: f.names.terminated_in_step,
                time: t,
                messages: self.log.take_errors(),
            });
        }
        Ok(enter)
    }

    /// The error of a derivative that is NaN or infinite, naming it.
    pub(super) fn me_bad_derivative(
        &mut self,
        i: usize,
        value: f64,
        t: f64,
        solver: Solver,
    ) -> Error {
        self.failed = true;
        let call = self.me().f.names.get_derivatives;
        let md = &self.fmu.md;
        let name = md.derivatives.get(i).map_or_else(
            || format!("derivative {}", i + 1),
            |&k| md.variables[k].name.clone(),
        );
        Error::system(format!(
            "{}: solver {}: {name} = {value} at t = {t} ({call})",
            self.name,
            solver.name()
        ))
    }

    /// One explicit Euler step from `t` to `t1` in fmpy's order (`ForwardEuler.step`, then
    /// `fmi2SetTime`): states and derivatives, x + dt dx, the new states, the event indicators.
    /// A state event is a sign change of an indicator (fmpy's rule: from < 0 to >= 0 or from
    /// > 0 to <= 0), at `t1`.
    fn me_euler(&mut self, t: f64, t1: f64) -> Result<(f64, bool)> {
        let c = self.c;
        let (f, nx) = {
            let me = self.me();
            (me.f, me.nx)
        };
        let mut x = vec![0.0; nx];
        let mut dx = vec![0.0; nx];
        // SAFETY: valid component, buffers of nx values.
        let s = unsafe { (f.get_continuous_states)(c, x.as_mut_ptr(), nx) };
        if s != 0 {
            self.me_status(s, f.names.get_continuous_states)?;
        }
        // SAFETY: as above.
        let s = unsafe { (f.get_derivatives)(c, dx.as_mut_ptr(), nx) };
        if s != 0 {
            self.me_status(s, f.names.get_derivatives)?;
        }
        if let Some(i) = dx.iter().position(|d| !d.is_finite()) {
            return Err(self.me_bad_derivative(i, dx[i], t, Solver::Euler));
        }
        let dt = t1 - t;
        for (x, dx) in x.iter_mut().zip(&dx) {
            *x += dt * *dx;
        }
        // SAFETY: as above.
        let s = unsafe { (f.set_continuous_states)(c, x.as_ptr(), nx) };
        if s != 0 {
            self.me_status(s, f.names.set_continuous_states)?;
        }
        self.me_read_indicators(false)?;
        let me = self.me();
        let crossed =
            me.z.iter()
                .zip(&me.z_new)
                .any(|(&a, &b)| (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0));
        std::mem::swap(&mut me.z, &mut me.z_new);
        self.me_set_time(t1)?;
        Ok((t1, crossed))
    }

    /// After the FMU state was restored: the next time event and the solver history of the
    /// mark (a restart from the FMU's states if the history is gone).
    pub(super) fn me_restored(&mut self, mark: Option<MeMark>) -> Result<()> {
        let mark = mark.unwrap_or_default();
        let me = self.me();
        me.next_event = mark.next_event;
        me.nominals = None;
        me.bdf = me
            .saved
            .iter()
            .find(|(id, _)| *id == mark.solver && mark.solver != 0)
            .map(|(_, (s, at))| History::Saved(Box::new(s.clone()), *at));
        self.me_read_indicators(true)
    }

    /// The mark of an FMU state taken now (its solver history kept).
    pub(super) fn me_mark(&mut self) -> Option<MeMark> {
        let me = self.me.as_deref_mut()?;
        let solver = match me.bdf.as_mut() {
            Some(h) => {
                let s = h.save();
                let id = me.next_id;
                me.next_id += 1;
                if me.saved.len() == KEPT_HISTORIES {
                    me.saved.remove(0);
                }
                me.saved.push((id, s));
                id
            }
            None => 0,
        };
        Some(MeMark {
            next_event: me.next_event,
            solver,
        })
    }
}
