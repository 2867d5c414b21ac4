//! One Co-Simulation instance of a loaded FMU: the safe API over its C functions, with the
//! FMU's log messages in the errors of failing calls.

use super::load::Fmu;
use super::logger::{
    gos_master_calloc, gos_master_free, gos_master_logger, lossy, LogLevel, LogSink,
};
use crate::error::{Error, Result};
use crate::isolate::{IsolateOptions, Op, Remote};
use fmi2_abi::*;
use std::ffi::{c_void, CString};
use std::sync::Arc;

#[path = "instance_me.rs"]
mod me;
#[path = "instance_me_bdf.rs"]
mod me_bdf;
#[path = "instance3.rs"]
mod v3;
pub use me::{EventRow, InterfaceType, MeOptions, Solver};
pub use v3::PreparedReals;

/// An FMU state held by the FMU (`fmi2GetFMUstate`); free it with [`Instance::free_fmu_state`].
#[derive(Debug)]
pub struct FmuState {
    ptr: Fmi2FmuState,
    owner: usize,
    /// Model Exchange: what the master, not the FMU, remembers of the integration.
    me: Option<me::MeMark>,
}

// SAFETY: an FMU state is an opaque token; it is only used through its owning instance.
unsafe impl Send for FmuState {}

/// One Co-Simulation instance. All calls take `&mut self`: an FMI component may be used from
/// any thread, but never concurrently. Dropping it calls `fmi2Terminate` (if initialized)
/// and `fmi2FreeInstance`.
pub struct Instance {
    fmu: Arc<Fmu>,
    c: Fmi2Component,
    name: String,
    time: f64,
    initialized: bool,
    terminated: bool,
    /// A call returned Error or Fatal: only fmi2FreeInstance is left to call.
    failed: bool,
    /// A call returned Fatal: the standard allows no further call, not even fmi2FreeInstance.
    fatal: bool,
    /// Relative tolerance for `fmi2SetupExperiment` (the DefaultExperiment's unless set).
    tolerance: Option<f64>,
    /// An FMU state was taken or set: an earlier state may be restored, so steps must not be
    /// committed (`noSetFMUStatePriorToCurrentPoint` false).
    may_restore: bool,
    // Both must outlive the component: FMUs may keep the pointers (FMI 2.0 allows it).
    _callbacks: Box<Fmi2CallbackFunctions>,
    log: Box<LogSink>,
    /// Isolated: the child process that holds the component (`c` is then null).
    remote: Option<Box<Remote>>,
    /// The GUID of a single-instance FMU whose one in-process instance this is.
    claimed: Option<crate::isolate::Claim>,
    /// FMI 3.0 (in-process): its functions and experiment; `None` for FMI 2.0.
    v3: Option<Box<v3::V3>>,
    /// Model Exchange (FMI 2.0 or 3.0): the integrator; `None` for Co-Simulation.
    me: Option<Box<me::Me>>,
    /// FMI 2.0 Integers of the current call as `fmi2Integer` (reused: no allocation once warm).
    ints: Vec<i32>,
}

// SAFETY: FMI 2.0 allows calling a component from another thread than the one that created it;
// `&mut self` on every call rules out concurrent use.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("time", &self.time)
            .finish()
    }
}

impl Fmu {
    /// Creates a Co-Simulation instance (GUID from the model description).
    pub fn instantiate(self: &Arc<Self>, name: &str, log_level: LogLevel) -> Result<Instance> {
        Instance::new(self.clone(), name, &self.md.guid.clone(), log_level)
    }

    /// An instance in a child process (see [`crate::isolate`]), with the same API; `stop`
    /// is watched while the child computes (a child that does not answer within a second of
    /// a stop request is killed).
    pub fn instantiate_isolated(
        self: &Arc<Self>,
        name: &str,
        log_level: LogLevel,
        opts: &IsolateOptions,
        stop: Option<crate::StopToken>,
    ) -> Result<Instance> {
        self.instantiate_isolated_as(name, log_level, opts, stop, None)
    }

    /// [`Fmu::instantiate_isolated`], as a Model Exchange instance if `me` is given (see
    /// [`Fmu::instantiate_me`]): the child integrates it.
    pub fn instantiate_isolated_as(
        self: &Arc<Self>,
        name: &str,
        log_level: LogLevel,
        opts: &IsolateOptions,
        stop: Option<crate::StopToken>,
        me: Option<MeOptions>,
    ) -> Result<Instance> {
        let guid = self.md.guid.clone();
        let remote = Remote::spawn(self, name, &guid, log_level, opts, stop, me)?;
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        Ok(Instance::fresh(
            self.clone(),
            std::ptr::null_mut(),
            name,
            callbacks,
            LogSink::new(name, log_level),
            Some(Box::new(remote)),
        ))
    }

    /// A Model Exchange instance (`fmi2Instantiate` with fmi2ModelExchange, or
    /// `fmi3InstantiateModelExchange`) that steps like a Co-Simulation one: [`Instance::do_step`] integrates with `opts.solver`.
    pub fn instantiate_me(
        self: &Arc<Self>,
        name: &str,
        log_level: LogLevel,
        opts: MeOptions,
    ) -> Result<Instance> {
        if let Some(f) = self.fns_me3 {
            let mut inst =
                Instance::new3_me(self.clone(), name, &self.md.guid.clone(), log_level, &f)?;
            inst.attach_me(me::MeCalls::fmi3(f), opts);
            return Ok(inst);
        }
        let Some(f) = self.fns_me else {
            return Err(Error::system(format!(
                "{}: {name}: not a Model Exchange FMU{}",
                self.path.display(),
                match &self.md.model_exchange {
                    None => " (no <ModelExchange> element)",
                    Some(m) if m.model_identifier != self.md.co_simulation.model_identifier =>
                        " (its <ModelExchange> modelIdentifier differs from <CoSimulation>'s: not supported)",
                    Some(_) => " (the binary lacks Model Exchange functions)",
                }
            )));
        };
        let mut inst = Instance::new_as(
            self.clone(),
            name,
            &self.md.guid.clone(),
            log_level,
            FMI2_MODEL_EXCHANGE,
        )?;
        let f = me::MeCalls::fmi2(f);
        inst.attach_me(f, opts);
        Ok(inst)
    }

    /// Like [`Fmu::instantiate`] but with an explicit GUID (tests of GUID checks).
    pub fn instantiate_with_guid(
        self: &Arc<Self>,
        name: &str,
        guid: &str,
        log_level: LogLevel,
    ) -> Result<Instance> {
        Instance::new(self.clone(), name, guid, log_level)
    }
}

macro_rules! check {
    ($self:ident, $name:literal, $raw:expr) => {{
        let raw = $raw;
        if raw != 0 {
            $self.status(raw, $name)?;
        }
    }};
}

impl Instance {
    fn new(fmu: Arc<Fmu>, name: &str, guid: &str, level: LogLevel) -> Result<Instance> {
        if !fmu.md.has_co_simulation {
            return Err(Error::system(format!(
                "{}: {name}: no <CoSimulation> element: a Model Exchange only FMU (run it as ModelExchange)",
                fmu.path.display()
            )));
        }
        if fmu.is_fmi3() {
            return Instance::new3(fmu, name, guid, level);
        }
        Instance::new_as(fmu, name, guid, level, FMI2_CO_SIMULATION)
    }

    /// `fmi2Instantiate` as `kind` (fmi2CoSimulation or fmi2ModelExchange).
    fn new_as(
        fmu: Arc<Fmu>,
        name: &str,
        guid: &str,
        level: LogLevel,
        kind: Fmi2Type,
    ) -> Result<Instance> {
        fmu.warn_missing(level);
        let log = LogSink::new(name, level);
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: Some(gos_master_logger),
            allocate_memory: Some(gos_master_calloc),
            free_memory: Some(gos_master_free),
            step_finished: None,
            component_environment: &*log as *const LogSink as *mut c_void,
        });
        let cname = CString::new(name).map_err(|_| Error::system("instance name contains NUL"))?;
        let cguid = CString::new(guid).map_err(|_| Error::system("GUID contains NUL"))?;
        // SAFETY: all strings are NUL-terminated and the callbacks outlive the component.
        let c = unsafe {
            (fmu.fns().instantiate)(
                cname.as_ptr(),
                kind,
                cguid.as_ptr(),
                fmu.resource_uri.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                if level == LogLevel::Verbose {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                },
            )
        };
        if c.is_null() {
            return Err(Error::Fmi {
                instance: name.to_string(),
                function: "fmi2Instantiate",
                time: 0.0,
                status: Fmi2Status::Error,
                messages: {
                    let mut m = log.take_errors();
                    if m.is_empty() {
                        m.push(format!("returned NULL (GUID {guid})"));
                    }
                    m
                },
            });
        }
        let mut inst = Instance::fresh(fmu, c, name, callbacks, log, None);
        if level == LogLevel::Verbose {
            // SAFETY: valid component; 0 categories means all.
            let s = unsafe {
                (inst.fmu.fns().set_debug_logging)(inst.c, FMI2_TRUE, 0, std::ptr::null())
            };
            check!(inst, "fmi2SetDebugLogging", s);
        }
        Ok(inst)
    }

    /// A new instance's bookkeeping: not initialized, at time 0, with the FMU's default
    /// tolerance. `c` is null for an instance in a child process (`remote`).
    fn fresh(
        fmu: Arc<Fmu>,
        c: Fmi2Component,
        name: &str,
        callbacks: Box<Fmi2CallbackFunctions>,
        log: Box<LogSink>,
        remote: Option<Box<Remote>>,
    ) -> Instance {
        Instance {
            tolerance: fmu.md.default_experiment.tolerance,
            fmu,
            c,
            name: name.to_string(),
            time: 0.0,
            initialized: false,
            terminated: false,
            failed: false,
            fatal: false,
            may_restore: false,
            _callbacks: callbacks,
            log,
            remote,
            claimed: None,
            v3: None,
            me: None,
            ints: Vec::new(),
        }
    }

    #[cold]
    fn status(&mut self, raw: RawStatus, function: &'static str) -> Result<()> {
        let status = Fmi2Status::from_raw(raw);
        match status {
            Some(Fmi2Status::Ok) => Ok(()),
            Some(Fmi2Status::Warning) => {
                if self.log.level > LogLevel::Quiet {
                    log::warn!(
                        target: "master",
                        "{}: {function} returned fmi2Warning at t = {}",
                        self.name, self.time
                    );
                }
                Ok(())
            }
            _ => {
                if matches!(
                    status,
                    Some(Fmi2Status::Error) | Some(Fmi2Status::Fatal) | None
                ) {
                    self.failed = true;
                }
                let mut messages = self.log.take_errors();
                if status.is_none() {
                    messages.push(format!("unknown status value {raw}"));
                }
                Err(Error::Fmi {
                    instance: self.name.clone(),
                    function,
                    time: self.time,
                    status: status.unwrap_or(Fmi2Status::Fatal),
                    messages,
                })
            }
        }
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// The current communication point as the master knows it.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The relative tolerance passed to `fmi2SetupExperiment` (`None`: toleranceDefined
    /// false). Defaults to the DefaultExperiment's, as fmpy does.
    pub fn set_tolerance(&mut self, tolerance: Option<f64>) {
        self.tolerance = tolerance;
    }

    /// The tolerance [`Instance::setup_experiment`] passes.
    pub fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }

    /// `fmi2SetupExperiment` with the instance's tolerance ([`Instance::set_tolerance`]).
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.time = start_time;
        if let Some(me) = self.me.as_deref_mut() {
            me.stop = stop_time;
        }
        if let Some(r) = self.remote.as_deref_mut() {
            return r.setup_experiment(self.tolerance, start_time, stop_time);
        }
        if self.v3.is_some() {
            self.setup_experiment3(start_time, stop_time);
            return Ok(());
        }
        // SAFETY: valid component.
        let s = unsafe {
            (self.fmu.fns().setup_experiment)(
                self.c,
                self.tolerance.is_some() as Fmi2Boolean,
                self.tolerance.unwrap_or(0.0),
                start_time,
                stop_time.is_some() as Fmi2Boolean,
                stop_time.unwrap_or(0.0),
            )
        };
        check!(self, "fmi2SetupExperiment", s);
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        if let Some(r) = self.remote.as_deref_mut() {
            return r.simple(Op::EnterInit);
        }
        if self.v3.is_some() {
            return self.enter_initialization_mode3();
        }
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns().enter_initialization_mode)(self.c) };
        check!(self, "fmi2EnterInitializationMode", s);
        Ok(())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        if let Some(r) = self.remote.as_deref_mut() {
            self.initialized = true;
            return r.simple(Op::ExitInit);
        }
        if self.v3.is_some() {
            return self.exit_initialization_mode3();
        }
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns().exit_initialization_mode)(self.c) };
        self.initialized = true;
        check!(self, "fmi2ExitInitializationMode", s);
        if self.me.is_some() {
            self.me_after_initialization()?;
        }
        Ok(())
    }

    fn lengths(&self, function: &str, n: usize, m: usize) -> Result<()> {
        if n != m {
            return Err(Error::system(format!(
                "{}: {function}: {n} value references but {m} values",
                self.name
            )));
        }
        Ok(())
    }

    /// `fmi2GetReal`.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        self.lengths("fmi2GetReal", vrs.len(), out.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.get_real(vrs, out);
        }
        if self.v3.is_some() {
            return self.get_real3(vrs, out);
        }
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        check!(self, "fmi2GetReal", s);
        Ok(())
    }

    /// `fmi2SetReal`.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.lengths("fmi2SetReal", vrs.len(), values.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.set_real(vrs, values);
        }
        self.me_values_set();
        if self.v3.is_some() {
            return self.set_real3(vrs, values);
        }
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns().set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        check!(self, "fmi2SetReal", s);
        Ok(())
    }

    /// `fmi2GetInteger`, or an FMI 3.0 integer or Enumeration of any width (into the
    /// master's one integer type).
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i128]) -> Result<()> {
        self.lengths("fmi2GetInteger", vrs.len(), out.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.get_integer(vrs, out);
        }
        if self.v3.is_some() {
            return self.get_integer3(vrs, out);
        }
        let mut ints = std::mem::take(&mut self.ints);
        ints.clear();
        ints.resize(vrs.len(), 0);
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns().get_integer)(self.c, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr())
        };
        for (o, &x) in out.iter_mut().zip(&ints) {
            *o = x.into();
        }
        self.ints = ints;
        check!(self, "fmi2GetInteger", s);
        Ok(())
    }

    /// `fmi2SetInteger`, or an FMI 3.0 integer or Enumeration. A value that does not fit the
    /// variable's type (32 bits for FMI 2.0) is an error naming it, never wrapped.
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i128]) -> Result<()> {
        self.lengths("fmi2SetInteger", vrs.len(), values.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.set_integer(vrs, values);
        }
        if self.v3.is_some() {
            return self.set_integer3(vrs, values);
        }
        let mut ints = std::mem::take(&mut self.ints);
        ints.clear();
        for (&vr, &x) in vrs.iter().zip(values) {
            match i32::try_from(x) {
                Ok(x) => ints.push(x),
                Err(_) => {
                    self.ints = ints;
                    return Err(self.integer_range_error(vr, x));
                }
            }
        }
        self.me_values_set();
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns().set_integer)(self.c, vrs.as_ptr(), vrs.len(), ints.as_ptr()) };
        self.ints = ints;
        check!(self, "fmi2SetInteger", s);
        Ok(())
    }

    /// `x` does not fit the FMI 2.0 Integer variable `vr` (FMI 2.0 section 2.2.6: fmi2Integer
    /// is a 32-bit int).
    #[cold]
    fn integer_range_error(&self, vr: u32, x: i128) -> Error {
        let name = self
            .fmu
            .md
            .variables
            .iter()
            .find(|v| v.ty == VarType::Integer && v.value_reference == vr)
            .map(|v| v.name.as_str())
            .unwrap_or("?");
        self.does_not_fit(x, "32-bit FMI 2.0 Integer", name)
    }

    /// The error of every face that narrows the master's integers to a C type it does not fit
    /// (never a wrap): instance, value, the variable's type and name, and the time.
    #[cold]
    pub(super) fn does_not_fit(&self, x: i128, ty: &str, var: &str) -> Error {
        Error::system(format!(
            "{}: {x} does not fit the {ty} variable {var} at t = {}",
            self.name, self.time
        ))
    }

    /// `fmi2GetBoolean`; values are fmi2Boolean ints (0 = false).
    #[inline]
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.lengths("fmi2GetBoolean", vrs.len(), out.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.get_boolean(vrs, out);
        }
        if self.v3.is_some() {
            return self.get_boolean3(vrs, out);
        }
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns().get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check!(self, "fmi2GetBoolean", s);
        Ok(())
    }

    /// `fmi2SetBoolean`; values are fmi2Boolean ints.
    #[inline]
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.lengths("fmi2SetBoolean", vrs.len(), values.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.set_boolean(vrs, values);
        }
        self.me_values_set();
        if self.v3.is_some() {
            return self.set_boolean3(vrs, values);
        }
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns().set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        check!(self, "fmi2SetBoolean", s);
        Ok(())
    }

    /// `fmi2GetString` (copies the strings; allocates).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>> {
        if let Some(r) = self.remote.as_deref_mut() {
            return r.get_string(vrs);
        }
        if self.v3.is_some() {
            return self.get_string3(vrs);
        }
        let mut ptrs: Vec<Fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns().get_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr())
        };
        check!(self, "fmi2GetString", s);
        Ok(ptrs.into_iter().map(lossy).collect())
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        self.lengths("fmi2SetString", vrs.len(), values.len())?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.set_string(vrs, values);
        }
        self.me_values_set();
        if self.v3.is_some() {
            return self.set_string3(vrs, values);
        }
        let owned: Vec<CString> = values
            .iter()
            .map(|v| {
                CString::new(*v)
                    .map_err(|_| Error::system(format!("{}: string value contains NUL", self.name)))
            })
            .collect::<Result<_>>()?;
        let ptrs: Vec<Fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: slices of equal length; the CStrings live across the call.
        let s =
            unsafe { (self.fmu.fns().set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) };
        check!(self, "fmi2SetString", s);
        Ok(())
    }

    /// `fmi2DoStep` from `t` to `t + h`. `noSetFMUStatePriorToCurrentPoint` (FMI 2.0,
    /// 4.2.2) is true, so the FMU may commit the step (fmpy and libcosim pass true too; some
    /// exporters keep a step provisional otherwise), unless an FMU state of this instance was
    /// taken or set: then an earlier state may still be restored, and it is false.
    ///
    /// `fmi2Discard` with `fmi2GetBooleanStatus(fmi2Terminated)` true (4.2.3) is
    /// [`Error::Terminated`] at `fmi2LastSuccessfulTime`; any other Discard is an error.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.time = t;
        if let Some(r) = self.remote.as_deref_mut() {
            return match r.do_step(t, h) {
                Ok(()) => {
                    self.time = t + h;
                    Ok(())
                }
                Err(e) => {
                    if let Error::Terminated { time, .. } = &e {
                        self.time = *time;
                    }
                    Err(e)
                }
            };
        }
        if self.me.is_some() {
            return self.do_step_me(t, h);
        }
        if self.v3.is_some() {
            return self.do_step3(t, h);
        }
        let commit = if self.may_restore {
            FMI2_FALSE
        } else {
            FMI2_TRUE
        };
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns().do_step)(self.c, t, h, commit) };
        if s == Fmi2Status::Discard as RawStatus {
            if let Some(t_end) = self.terminated_at() {
                self.time = t_end;
                return Err(Error::Terminated {
                    instance: self.name.clone(),
                    by: crate::error::TerminatedBy::Fmi2DoStep,
                    time: t_end,
                    messages: self.log.take_errors(),
                });
            }
        }
        check!(self, "fmi2DoStep", s);
        self.time = t + h;
        Ok(())
    }

    /// For an isolated instance: sends `fmi2DoStep` without waiting for it; the
    /// [`Instance::do_step`] with the same `t` and `h` that follows waits. So a system steps
    /// its isolated instances in parallel. Does nothing in-process.
    pub fn start_step(&mut self, t: f64, h: f64) -> Result<()> {
        match self.remote.as_deref_mut() {
            Some(r) => {
                self.time = t;
                r.start_step(t, h)
            }
            None => Ok(()),
        }
    }

    /// After a discarded step: `fmi2LastSuccessfulTime` if `fmi2Terminated` is true.
    #[cold]
    fn terminated_at(&mut self) -> Option<f64> {
        let fns = self.fmu.fns();
        let (get_bool, get_real) = (fns.get_boolean_status?, fns.get_real_status?);
        let mut terminated: Fmi2Boolean = FMI2_FALSE;
        // SAFETY: valid component, out pointer.
        let s = unsafe { get_bool(self.c, FMI2_TERMINATED, &mut terminated) };
        if s != Fmi2Status::Ok as RawStatus || terminated == FMI2_FALSE {
            return None;
        }
        let mut t = f64::NAN;
        // SAFETY: valid component, out pointer.
        let s = unsafe { get_real(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
        (s == Fmi2Status::Ok as RawStatus && t.is_finite()).then_some(t)
    }

    /// `fmi2Terminate` (once; later calls do nothing).
    pub fn terminate(&mut self) -> Result<()> {
        if self.terminated {
            return Ok(());
        }
        self.terminated = true;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.simple(Op::Terminate);
        }
        if self.v3.is_some() {
            return self.terminate3();
        }
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns().terminate)(self.c) };
        check!(self, "fmi2Terminate", s);
        Ok(())
    }

    /// `fmi2Reset`: back to the instantiated state.
    pub fn reset(&mut self) -> Result<()> {
        if let Some(r) = self.remote.as_deref_mut() {
            r.simple(Op::Reset)?;
            self.initialized = false;
            self.terminated = false;
            return Ok(());
        }
        if self.v3.is_some() {
            self.reset3()?;
        } else {
            // SAFETY: valid component.
            let s = unsafe { (self.fmu.fns().reset)(self.c) };
            check!(self, "fmi2Reset", s);
        }
        if let Some(me) = self.me.as_deref_mut() {
            me.reset();
        }
        self.initialized = false;
        self.terminated = false;
        Ok(())
    }

    fn owner_id(&self) -> usize {
        &*self.log as *const LogSink as usize
    }

    fn missing(&self, function: &'static str) -> Error {
        Error::system(format!(
            "{}: the FMU does not provide {function}",
            self.name
        ))
    }

    fn own(&self, state: &FmuState) -> Result<()> {
        if state.owner != self.owner_id() {
            return Err(Error::system(format!(
                "{}: FMU state belongs to another instance",
                self.name
            )));
        }
        Ok(())
    }

    /// `fmi2GetFMUstate`: a new state owned by the FMU.
    pub fn get_fmu_state(&mut self) -> Result<FmuState> {
        if let Some(r) = self.remote.as_deref_mut() {
            let id = r.state(Op::GetState, None, None)?;
            return Ok(FmuState {
                ptr: id as usize as Fmi2FmuState,
                owner: self.owner_id(),
                me: None,
            });
        }
        if self.v3.is_some() {
            return self.get_fmu_state3();
        }
        let f = self
            .fmu
            .fns()
            .get_fmu_state
            .ok_or_else(|| self.missing("fmi2GetFMUstate"))?;
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: valid component, out pointer.
        let s = unsafe { f(self.c, &mut ptr) };
        check!(self, "fmi2GetFMUstate", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
            me: self.me_mark(),
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<()> {
        self.own(state)?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.state_call(Op::SetState, Some(state.ptr as usize as u64), None);
        }
        if self.v3.is_some() {
            return self.set_fmu_state3(state);
        }
        let f = self
            .fmu
            .fns()
            .set_fmu_state
            .ok_or_else(|| self.missing("fmi2SetFMUstate"))?;
        self.may_restore = true;
        // SAFETY: a state of this instance.
        let s = unsafe { f(self.c, state.ptr) };
        check!(self, "fmi2SetFMUstate", s);
        if self.me.is_some() {
            self.me_restored(state.me)?;
        }
        Ok(())
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<()> {
        self.own(&state)?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.state_call(Op::FreeState, Some(state.ptr as usize as u64), None);
        }
        if self.v3.is_some() {
            return self.free_fmu_state3(state);
        }
        let f = self
            .fmu
            .fns()
            .free_fmu_state
            .ok_or_else(|| self.missing("fmi2FreeFMUstate"))?;
        let mut ptr = state.ptr;
        // SAFETY: a state of this instance, freed once (consumed).
        let s = unsafe { f(self.c, &mut ptr) };
        check!(self, "fmi2FreeFMUstate", s);
        Ok(())
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>> {
        self.own(state)?;
        if let Some(r) = self.remote.as_deref_mut() {
            return r.state_bytes(Op::Serialize, Some(state.ptr as usize as u64));
        }
        if self.v3.is_some() {
            let mut buf = self.serialize_fmu_state3(state)?;
            self.append_me_mark(&mut buf, state);
            return Ok(buf);
        }
        let size_f = self
            .fmu
            .fns()
            .serialized_fmu_state_size
            .ok_or_else(|| self.missing("fmi2SerializedFMUstateSize"))?;
        let ser_f = self
            .fmu
            .fns()
            .serialize_fmu_state
            .ok_or_else(|| self.missing("fmi2SerializeFMUstate"))?;
        let mut size = 0usize;
        // SAFETY: valid state, out pointer.
        let s = unsafe { size_f(self.c, state.ptr, &mut size) };
        check!(self, "fmi2SerializedFMUstateSize", s);
        let mut buf = vec![0u8; size];
        // SAFETY: buffer of the announced size.
        let s = unsafe { ser_f(self.c, state.ptr, buf.as_mut_ptr() as *mut Fmi2Byte, size) };
        check!(self, "fmi2SerializeFMUstate", s);
        self.append_me_mark(&mut buf, state);
        Ok(buf)
    }

    /// Model Exchange: the integration's mark travels with the FMU's bytes.
    fn append_me_mark(&self, buf: &mut Vec<u8>, state: &FmuState) {
        if self.me.is_some() {
            buf.extend_from_slice(&state.me.unwrap_or_default().to_bytes());
        }
    }

    /// `fmi2DeSerializeFMUstate`: a new state owned by the FMU.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState> {
        if let Some(r) = self.remote.as_deref_mut() {
            let id = r.state(Op::Deserialize, None, Some(bytes))?;
            return Ok(FmuState {
                ptr: id as usize as Fmi2FmuState,
                owner: self.owner_id(),
                me: None,
            });
        }
        let (bytes, mark) = match self.me.is_some() {
            true if bytes.len() >= me::MeMark::BYTES => {
                let (fmu, tail) = bytes.split_at(bytes.len() - me::MeMark::BYTES);
                (fmu, Some(me::MeMark::from_bytes(tail)))
            }
            _ => (bytes, None),
        };
        if self.v3.is_some() {
            let mut state = self.deserialize_fmu_state3(bytes)?;
            state.me = mark;
            return Ok(state);
        }
        let f = self
            .fmu
            .fns()
            .de_serialize_fmu_state
            .ok_or_else(|| self.missing("fmi2DeSerializeFMUstate"))?;
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: buffer and length match.
        let s = unsafe {
            f(
                self.c,
                bytes.as_ptr() as *const Fmi2Byte,
                bytes.len(),
                &mut ptr,
            )
        };
        check!(self, "fmi2DeSerializeFMUstate", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
            me: mark,
        })
    }

    /// The whole state as bytes (get, serialize, free).
    pub fn save_state_bytes(&mut self) -> Result<Vec<u8>> {
        if let Some(r) = self.remote.as_deref_mut() {
            return r.state_bytes(Op::SaveBytes, None);
        }
        let st = self.get_fmu_state()?;
        let bytes = self.serialize_fmu_state(&st);
        self.free_fmu_state(st)?;
        bytes
    }

    /// Restores a state saved with [`Instance::save_state_bytes`] (deserialize, set, free).
    pub fn restore_state_bytes(&mut self, bytes: &[u8]) -> Result<()> {
        if let Some(r) = self.remote.as_deref_mut() {
            return r.state_call(Op::RestoreBytes, None, Some(bytes));
        }
        let st = self.deserialize_fmu_state(bytes)?;
        let r = self.set_fmu_state(&st);
        self.free_fmu_state(st)?;
        r
    }

    /// Sets the time the master reports in errors (after restoring a state).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
        if let Some(r) = self.remote.as_deref_mut() {
            r.set_time(t);
        }
    }

    /// True if the instance runs in a child process (see [`crate::isolate`]).
    pub fn is_isolated(&self) -> bool {
        self.remote.is_some()
    }

    /// The pid of the child process of an isolated instance.
    pub fn child_pid(&self) -> Option<u32> {
        self.remote.as_ref().map(|r| r.pid())
    }

    /// Marks this in-process instance as the one claim of its single-instance FMU (given
    /// back when it is dropped).
    pub(crate) fn set_claimed(&mut self, guid: String) {
        self.claimed = Some(crate::isolate::Claim(guid));
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if let Some(mut r) = self.remote.take() {
            // Terminate (if initialized) and free happen in the child, as below.
            r.close();
            return;
        }
        if self.v3.is_some() {
            self.drop3();
            return;
        }
        if self.initialized && !self.terminated && !self.failed {
            // SAFETY: valid component; errors at teardown are only logged by the FMU.
            unsafe { (self.fmu.fns().terminate)(self.c) };
        }
        if self.fatal {
            // Leaked on purpose (FMI 2.0, 2.1.3: after fmi2Fatal no function may be called).
            return;
        }
        // SAFETY: freed exactly once; the callbacks box outlives this call.
        unsafe { (self.fmu.fns().free_instance)(self.c) };
    }
}
