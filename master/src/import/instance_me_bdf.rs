//! The variable-step BDF (diffsol) of a Model Exchange instance. One solver lives from one
//! event to the next, across communication points, as fmpy keeps one CVode: its Jacobian and
//! step size carry over, so a communication point costs no new Jacobian.

use super::me::{Failed, Me, MeCalls, Solver};
use super::{Instance, Result};
use crate::error::Error;
use diffsol::error::OdeSolverError;
use diffsol::{
    BdfState, DiffsolError, NalgebraLU, NalgebraMat, OdeBuilder, OdeEquations, OdeSolverMethod,
    OdeSolverProblem, OdeSolverState, OdeSolverStopReason, Vector,
};
use fmi2_abi::*;
use std::cell::{Cell, RefCell};
use std::mem::ManuallyDrop;
use std::ptr::NonNull;
use std::rc::Rc;

pub(super) type V = <NalgebraMat<f64> as diffsol::MatrixCommon>::V;

/// The FMU's directional derivatives (FMI 2.0 and 3.0 section 3.2.2), for the BDF's Jacobian.
#[derive(Clone, Copy)]
enum Jacobian {
    Fmi2(fmi2_abi::functions::GetDirectionalDerivativeFn),
    Fmi3(fmi2_abi::fmi3::functions::GetDirectionalDerivativeFn),
}

impl Jacobian {
    fn name(self) -> &'static str {
        match self {
            Jacobian::Fmi2(_) => "fmi2GetDirectionalDerivative",
            Jacobian::Fmi3(_) => "fmi3GetDirectionalDerivative",
        }
    }

    /// `out` = d(unknowns)/d(knowns) `seed`.
    ///
    /// # Safety
    /// `c` is a valid instance of the function's version; `out` has one value per unknown,
    /// `seed` one per known.
    unsafe fn call(
        self,
        c: Fmi2Component,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> RawStatus {
        let (u, k) = (unknowns.as_ptr(), knowns.as_ptr());
        match self {
            Jacobian::Fmi2(f) => f(
                c,
                u,
                unknowns.len(),
                k,
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            ),
            Jacobian::Fmi3(f) => f(
                c,
                u,
                unknowns.len(),
                k,
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            ),
        }
    }
}

/// What the solver's callbacks call and what they report, shared by the instance and its
/// solver (the solver outlives one `do_step`).
pub(super) struct Callbacks {
    c: Fmi2Component,
    f: MeCalls,
    nz: usize,
    /// The directional derivatives with the value references of the states and derivatives.
    directional: Option<(Jacobian, Vec<u32>, Vec<u32>)>,
    /// The first failed FMU call.
    failed: Cell<Option<Failed>>,
    /// The first derivative that was NaN or infinite: (index, value, time).
    bad: Cell<Option<(usize, f64, f64)>>,
    /// The (t, y) the FMU was last set to in this integration: setting them again is skipped.
    at: RefCell<Option<(f64, Vec<f64>)>>,
    /// The last derivatives the solver asked for, at (t, y): the forward differences' base
    /// point (the solver forms its Jacobian where it evaluated last).
    last: RefCell<(f64, Vec<f64>, Vec<f64>)>,
}

fn same(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits())
}

impl Callbacks {
    /// Starts one integration: between two, anything may have set the FMU.
    fn begin(&self) {
        self.failed.set(None);
        self.bad.set(None);
        *self.at.borrow_mut() = None;
        self.last.borrow_mut().0 = f64::NAN;
    }

    fn note(&self, function: &'static str, raw: RawStatus, time: f64) {
        if raw != 0 && raw != Fmi2Status::Warning as RawStatus && self.failed.get().is_none() {
            self.failed.set(Some(Failed {
                function,
                raw,
                time,
            }));
        }
    }

    /// fmi2SetTime and fmi2SetContinuousStates unless the FMU is at (t, y) already.
    fn set_point(&self, y: &[f64], t: f64) {
        let mut at = self.at.borrow_mut();
        if let Some((t0, y0)) = at.as_mut() {
            if t0.to_bits() == t.to_bits() && same(y0, y) {
                return;
            }
        }
        let f = &self.f;
        // SAFETY: valid component; a slice of nx values.
        unsafe {
            self.note(f.names.set_time, (f.set_time)(self.c, t), t);
            self.note(
                f.names.set_continuous_states,
                (f.set_continuous_states)(self.c, y.as_ptr(), y.len()),
                t,
            );
        }
        match at.as_mut() {
            Some((t0, y0)) => {
                *t0 = t;
                y0.copy_from_slice(y);
            }
            None => *at = Some((t, y.to_vec())),
        }
    }

    /// The FMU at (t, y), then `get` (derivatives or indicators) into `out`.
    fn eval(
        &self,
        get: fmi2_abi::functions::model_exchange::GetVectorFn,
        name: &'static str,
        y: &[f64],
        t: f64,
        out: &mut [f64],
    ) {
        self.set_point(y, t);
        // SAFETY: valid component; a slice of the FMU's size.
        self.note(name, unsafe { get(self.c, out.as_mut_ptr(), out.len()) }, t);
    }

    fn rhs(&self, y: &[f64], t: f64, dy: &mut [f64]) {
        self.eval(
            self.f.get_derivatives,
            self.f.names.get_derivatives,
            y,
            t,
            dy,
        );
        if let Some(i) = dy.iter().position(|d| !d.is_finite()) {
            if self.bad.get().is_none() {
                self.bad.set(Some((i, dy[i], t)));
            }
        }
    }

    fn rhs_kept(&self, y: &[f64], t: f64, dy: &mut [f64]) {
        {
            let l = self.last.borrow();
            if l.0.to_bits() == t.to_bits() && same(&l.1, y) {
                dy.copy_from_slice(&l.2);
                return;
            }
        }
        self.rhs(y, t, dy);
        let mut l = self.last.borrow_mut();
        l.0 = t;
        l.1.copy_from_slice(y);
        l.2.copy_from_slice(dy);
    }

    /// J v: the FMU's directional derivatives where it provides them, else a forward
    /// difference.
    fn jacobian_times(&self, y: &[f64], t: f64, v: &[f64], jv: &mut [f64]) {
        if let Some((j, x_vrs, dx_vrs)) = &self.directional {
            self.set_point(y, t);
            // SAFETY: valid component; slices of nx values and references.
            let s = unsafe { j.call(self.c, dx_vrs, x_vrs, v, jv) };
            self.note(j.name(), s, t);
            return;
        }
        let vmax = v.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        if vmax == 0.0 {
            jv.fill(0.0);
            return;
        }
        let ymax = y.iter().fold(1.0f64, |m, a| m.max(a.abs()));
        let eps = f64::EPSILON.sqrt() * ymax / vmax;
        let yp: Vec<f64> = y.iter().zip(v).map(|(a, b)| a + eps * b).collect();
        let mut f0 = vec![0.0; y.len()];
        self.rhs_kept(y, t, &mut f0);
        self.rhs(&yp, t, jv);
        for (j, f0) in jv.iter_mut().zip(&f0) {
            *j = (*j - f0) / eps;
        }
    }

    fn root(&self, y: &[f64], t: f64, g: &mut [f64]) {
        if self.nz == 0 {
            // diffsol's root function needs one value; this one never crosses.
            g[0] = 1.0;
        } else {
            let f = &self.f;
            self.eval(
                f.get_event_indicators,
                f.names.get_event_indicators,
                y,
                t,
                g,
            )
        }
    }
}

/// A running BDF solver, whatever its closures' types.
pub(super) trait Run {
    fn t(&self) -> f64;
    fn y(&self) -> Vec<f64>;
    fn step(&mut self) -> std::result::Result<OdeSolverStopReason<f64>, DiffsolError>;
    fn interpolate(&self, t: f64) -> std::result::Result<Vec<f64>, DiffsolError>;
    fn set_stop_time(&mut self, t: f64) -> std::result::Result<(), DiffsolError>;
    fn state(&self) -> BdfState<V>;
    fn min_step(&self) -> f64;
}

/// A solver together with the problem it borrows: the problem is on the heap at a fixed
/// address and freed after the solver (diffsol's solvers borrow their problem, and this one
/// must outlive the call that made it).
struct Owned<P: 'static, S> {
    solver: ManuallyDrop<S>,
    problem: NonNull<P>,
}

impl<P: 'static, S> Drop for Owned<P, S> {
    fn drop(&mut self) {
        // SAFETY: the solver, the only borrower of the problem, goes first; the problem came
        // from Box::leak in `start` and is freed once.
        unsafe {
            ManuallyDrop::drop(&mut self.solver);
            drop(Box::from_raw(self.problem.as_ptr()));
        }
    }
}

impl<Eqn, S> Run for Owned<OdeSolverProblem<Eqn>, S>
where
    Eqn: OdeEquations<T = f64, V = V> + 'static,
    S: OdeSolverMethod<'static, Eqn, State = BdfState<V>>,
{
    fn t(&self) -> f64 {
        self.solver.state().t
    }
    fn y(&self) -> Vec<f64> {
        self.solver.state().y.clone_as_vec()
    }
    fn step(&mut self) -> std::result::Result<OdeSolverStopReason<f64>, DiffsolError> {
        self.solver.step()
    }
    fn interpolate(&self, t: f64) -> std::result::Result<Vec<f64>, DiffsolError> {
        self.solver.interpolate(t).map(|y| y.clone_as_vec())
    }
    fn set_stop_time(&mut self, t: f64) -> std::result::Result<(), DiffsolError> {
        self.solver.set_stop_time(t)
    }
    fn state(&self) -> BdfState<V> {
        self.solver.state_clone()
    }
    fn min_step(&self) -> f64 {
        self.solver.problem().ode_options.min_timestep
    }
}

/// Moves the problem to the heap and makes its solver.
fn start<P: 'static, S>(
    problem: P,
    make: impl FnOnce(&'static P) -> std::result::Result<S, DiffsolError>,
) -> std::result::Result<Owned<P, S>, DiffsolError> {
    let problem = NonNull::from(Box::leak(Box::new(problem)));
    // SAFETY: the problem stays at this address until `Owned` frees it after the solver.
    match make(unsafe { problem.as_ref() }) {
        Ok(solver) => Ok(Owned {
            solver: ManuallyDrop::new(solver),
            problem,
        }),
        Err(e) => {
            // SAFETY: nothing borrows the problem any more.
            drop(unsafe { Box::from_raw(problem.as_ptr()) });
            Err(e)
        }
    }
}

/// Where the BDF stands between two communication steps, and the time of the FMU's states it
/// gave (its own time, or an earlier one where it was interpolated).
pub(super) enum History {
    /// A running solver: the next step goes on with its Jacobian.
    Running(Box<dyn Run>, f64),
    /// A saved history (an FMU state was taken or restored): the next step starts a solver
    /// from it, the same way whether the state was restored or not.
    Saved(Box<BdfState<V>>, f64),
}

impl History {
    /// The time of the FMU's states it gave.
    pub(super) fn at(&self) -> f64 {
        match self {
            History::Running(_, at) | History::Saved(_, at) => *at,
        }
    }

    /// The solver's own time.
    pub(super) fn t(&self) -> f64 {
        match self {
            History::Running(r, _) => r.t(),
            History::Saved(s, _) => (**s).as_ref().t,
        }
    }

    /// The same history without its running solver: the next step starts one from it.
    pub(super) fn stopped(self) -> History {
        match self {
            History::Running(r, at) => History::Saved(Box::new(r.state()), at),
            saved => saved,
        }
    }

    /// The history to save with an FMU state; a running solver stops, so that going on and
    /// restoring the state give the same steps.
    pub(super) fn save(&mut self) -> (BdfState<V>, f64) {
        if let History::Running(r, at) = self {
            *self = History::Saved(Box::new(r.state()), *at);
        }
        match self {
            History::Saved(s, at) => ((**s).clone(), *at),
            History::Running(..) => unreachable!("made a saved history above"),
        }
    }
}

/// The outcome of one integration: the time reached, whether at a root, the states there.
type Reached = (f64, bool, Vec<f64>);

impl Instance {
    /// The solver's callbacks of this instance, made at its first BDF step.
    fn me_callbacks(&mut self) -> Rc<Callbacks> {
        if let Some(cb) = &self.me().callbacks {
            return cb.clone();
        }
        let md = &self.fmu.md;
        // FMI 2.0 section 3.2.2: d(derivatives)/d(states) by fmi2GetDirectionalDerivative;
        // FMI 3.0 section 3.2.2: fmi3GetDirectionalDerivative, on the FMI 3.0 value
        // references of scalar states and derivatives.
        let jacobian = match (self.fmu.fns2.as_ref(), self.fmu.fns3()) {
            (Some(f), _) => f.get_directional_derivative.map(Jacobian::Fmi2),
            (_, Some(f)) => f.get_directional_derivative.map(Jacobian::Fmi3),
            _ => None,
        };
        let vr = |i: &usize| {
            let v = &md.variables[*i];
            match &v.fmi3 {
                None => Some(v.value_reference),
                Some(e) => (e.len == 1).then_some(e.vr),
            }
        };
        let me: &Me = self.me.as_deref().expect("a Model Exchange instance");
        let nx = me.nx;
        let directional = match (jacobian, &md.model_exchange) {
            (Some(j), Some(m)) if m.provides_directional_derivative && md.states.len() == nx => {
                let x: Option<Vec<u32>> = md.states.iter().map(vr).collect();
                let dx: Option<Vec<u32>> = md.derivatives.iter().map(vr).collect();
                x.zip(dx).map(|(x, dx)| (j, x, dx))
            }
            _ => None,
        };
        let cb = Rc::new(Callbacks {
            c: self.c,
            f: me.f,
            nz: me.z.len(),
            directional,
            failed: Cell::new(None),
            bad: Cell::new(None),
            at: RefCell::new(None),
            last: RefCell::new((f64::NAN, vec![f64::NAN; nx], vec![0.0; nx])),
        });
        self.me().callbacks = Some(cb.clone());
        cb
    }

    /// A new solver at `t`: from the saved history, else from the FMU's states, with the
    /// tolerances of `rtol` and the FMU's nominals.
    fn me_bdf_start(
        &mut self,
        cb: &Rc<Callbacks>,
        t: f64,
        rtol: f64,
        history: Option<BdfState<V>>,
    ) -> Result<Box<dyn Run>> {
        let c = self.c;
        let (f, nx, nz) = {
            let me = self.me();
            (me.f, me.nx, me.z.len())
        };
        let mut x0 = vec![0.0; nx];
        if history.is_none() {
            // SAFETY: valid component, a buffer of nx values.
            let s = unsafe { (f.get_continuous_states)(c, x0.as_mut_ptr(), nx) };
            if s != 0 {
                self.me_status(s, f.names.get_continuous_states)?;
            }
        }
        // They change only at events (nominalsOfContinuousStatesChanged, FMI 2.0 3.2.2), and
        // a solver starts anew after each event.
        let nominals = match self.me().nominals.take() {
            Some(n) => n,
            None => {
                let mut n = vec![1.0; nx];
                // SAFETY: valid component, a buffer of nx values.
                let s = unsafe { (f.get_nominals_of_continuous_states)(c, n.as_mut_ptr(), nx) };
                if s != 0 {
                    self.me_status(s, f.names.get_nominals_of_continuous_states)?;
                }
                n
            }
        };
        let atol: Vec<f64> = nominals
            .iter()
            .map(|n| rtol * n.abs().max(f64::MIN_POSITIVE))
            .collect();
        self.me().nominals = Some(nominals);
        let (rhs, jac, root) = (cb.clone(), cb.clone(), cb.clone());
        let problem = OdeBuilder::<NalgebraMat<f64>>::new()
            .t0(t)
            .rtol(rtol)
            .atol(atol)
            .rhs_implicit(
                move |y: &[f64], _p: &[f64], t: f64, dy: &mut [f64]| rhs.rhs_kept(y, t, dy),
                move |y: &[f64], _p: &[f64], t: f64, v: &[f64], jv: &mut [f64]| {
                    jac.jacobian_times(y, t, v, jv)
                },
            )
            .init(
                move |_p: &[f64], _t: f64, y: &mut [f64]| y.copy_from_slice(&x0),
                nx,
            )
            .root(
                move |y: &[f64], _p: &[f64], t: f64, g: &mut [f64]| root.root(y, t, g),
                nz.max(1),
            )
            .build()
            .map_err(|e| self.me_solver_error(&format!("{e} (starting at t = {t})")))?;
        let run = start(problem, |p| match history {
            Some(s) => p.bdf_solver::<NalgebraLU<f64>>(s),
            None => p.bdf::<NalgebraLU<f64>>(),
        });
        self.me_callback_failure(cb)?;
        match run {
            Ok(run) => Ok(Box::new(run)),
            Err(e) => Err(self.me_solver_error(&format!("{e} (starting at t = {t})"))),
        }
    }

    fn me_solver_error(&mut self, e: &str) -> Error {
        self.failed = true;
        Error::system(format!("{}: solver {}: {e}", self.name, Solver::Bdf.name()))
    }

    /// The first failed FMU call or bad derivative of the callbacks, as the error it is.
    fn me_callback_failure(&mut self, cb: &Callbacks) -> Result<()> {
        if let Some(fl) = cb.failed.get() {
            self.time = fl.time;
            self.me_status(fl.raw, fl.function)?;
        }
        if let Some((i, value, time)) = cb.bad.get() {
            return Err(self.me_bad_derivative(i, value, time, Solver::Bdf));
        }
        Ok(())
    }

    /// Integrates with BDF from `t` towards `t1`, stopping early at a root of an event
    /// indicator. The FMU is left at the time reached with the solver's states there.
    pub(super) fn me_bdf(&mut self, t: f64, t1: f64) -> Result<(f64, bool)> {
        let c = self.c;
        let rtol = self.tolerance.unwrap_or(1e-5);
        let (f, nx, nz) = {
            let me = self.me();
            (me.f, me.nx, me.z.len())
        };
        if nx == 0 || t1 <= t {
            // Nothing to integrate: the indicators may still change with time.
            self.me_set_time(t1)?;
            return Ok((t1, false));
        }
        // Past the communication point only where nothing can change the derivatives there,
        // and never past the stop time.
        let stop = {
            let me = self.me();
            let free = me.no_inputs && nz == 0 && me.next_event.is_none();
            me.stop.filter(|&s| free && t1 <= s)
        };
        // The history goes on from the FMU's states (set from it at the last step's end);
        // without one the solver starts from them.
        let kept = self
            .me()
            .bdf
            .take()
            .filter(|h| h.at() == t && (stop.is_some() || h.t() == t));
        let cb = self.me_callbacks();
        cb.begin();
        let (mut run, fresh) = match kept {
            Some(History::Running(run, _)) => (run, false),
            Some(History::Saved(state, _)) => {
                (self.me_bdf_start(&cb, t, rtol, Some(*state))?, true)
            }
            None => (self.me_bdf_start(&cb, t, rtol, None)?, true),
        };
        let min_step = run.min_step();
        let outcome = (|| -> std::result::Result<Reached, String> {
            match stop {
                Some(end) if fresh && run.t() < end => run.set_stop_time(end),
                Some(_) => Ok(()),
                None => run.set_stop_time(t1),
            }
            .map_err(|e| e.to_string())?;
            loop {
                if stop.is_some() && run.t() >= t1 {
                    // t1 is within the last step.
                    let y = if run.t() == t1 {
                        run.y()
                    } else {
                        run.interpolate(t1).map_err(|e| e.to_string())?
                    };
                    return Ok((t1, false, y));
                }
                let r = run.step().map_err(|e| match e {
                    DiffsolError::OdeSolverError(OdeSolverError::StepSizeTooSmall { time }) => {
                        format!(
                            "the step size fell below the minimum ({min_step:e}) at t = {time}: \
                             it cannot proceed"
                        )
                    }
                    e => e.to_string(),
                });
                if cb.failed.get().is_some() || cb.bad.get().is_some() {
                    return Err(String::new());
                }
                match r? {
                    OdeSolverStopReason::InternalTimestep => {}
                    OdeSolverStopReason::RootFound(tr, _) if nz > 0 => {
                        let y = run.interpolate(tr).map_err(|e| e.to_string())?;
                        return Ok((tr, true, y));
                    }
                    OdeSolverStopReason::RootFound(..) => {}
                    // At the stop time: the loop's start interpolates.
                    OdeSolverStopReason::TstopReached if stop.is_some() => {}
                    OdeSolverStopReason::TstopReached => return Ok((t1, false, run.y())),
                }
            }
        })();
        self.me_callback_failure(&cb)?;
        let (reached, root, y) = outcome.map_err(|e| {
            self.me_solver_error(&format!("{e} (integrating from t = {t} to {t1})"))
        })?;
        // After a root the event restarts the solver.
        self.me().bdf = (!root).then_some(History::Running(run, reached));
        let there = cb
            .at
            .borrow()
            .as_ref()
            .is_some_and(|(t0, y0)| t0.to_bits() == reached.to_bits() && same(y0, &y));
        if !there {
            self.me_set_time(reached)?;
            // SAFETY: valid component, nx values.
            let s = unsafe { (f.set_continuous_states)(c, y.as_ptr(), nx) };
            if s != 0 {
                self.me_status(s, f.names.set_continuous_states)?;
            }
        }
        if root {
            self.me_read_indicators(true)?;
        }
        Ok((reached, root))
    }
}
