//! The FMI 2.0 Co-Simulation export layer: the 34 C functions, the CS state machine, value
//! access with type/range/causality checks, logging, FMU states and their serialization.
//!
//! Everything here is written once and shared by every FMU crate. A cdylib invokes
//! [`export_fmus!`](crate::export_fmus) once with its model types; the macro stamps out thin
//! `#[no_mangle] extern "C"` wrappers that call the functions of this module.
//!
//! Design:
//! - An `fmi2Component` points to a heap [`Instance`]: a magic tag (checked on every call, so a
//!   NULL or stale pointer gives `fmi2Error` instead of a crash where possible), the variable
//!   table, the value store, time, the state machine, the copied callbacks, logging settings
//!   and the model behind a `Box<dyn ErasedModel>` (type erasure: the C functions are not
//!   generic; only `fmi2Instantiate` picks the model type, by GUID).
//! - Every exported function runs its body under `catch_unwind`: a panic becomes `fmi2Fatal`
//!   (NULL for `fmi2Instantiate`) and a log line; nothing unwinds into C.
//! - No global mutable state: instances are independent and may move between threads.
//!
//! State machine (FMI 2.0 section 4.2.4), as enforced here:
//!
//! | call | legal in |
//! |---|---|
//! | SetupExperiment, EnterInitializationMode | instantiated |
//! | ExitInitializationMode | initializationMode |
//! | DoStep | stepComplete |
//! | Terminate | stepComplete, stepFailed |
//! | Get* | initializationMode, stepComplete, stepFailed, terminated, error |
//! | Set* | instantiated, initializationMode (parameters, inputs); stepComplete (inputs, tunable parameters) |
//! | Get/SetFMUstate, FreeFMUstate, (De)Serialize*, SetDebugLogging, Reset | every state but fatal |
//! | GetStatus, GetRealStatus, GetBooleanStatus, ... | stepComplete, stepFailed |
//! | FreeInstance | every state |
//!
//! An illegal call returns `fmi2Error` and logs the call and the state, without changing the
//! state (the call was not executed). Any other `fmi2Error` (bad arguments, a model error)
//! puts the instance into state error, as the standard says; `fmi2Fatal` into state fatal.
//! `fmi2DoStep` returning `fmi2Discard` leaves the instance in stepFailed (the standard's
//! state): the master may read values, query `fmi2GetRealStatus(fmi2LastSuccessfulTime)`,
//! restore a saved FMU state, reset or terminate.

use crate::abi::*;
use crate::model::{
    Causality, Context, Log, Model, ModelError, ModelSpec, Severity, Values, VarType, Variability,
    Variable,
};
use crate::state_mac;
use crate::xml::STANDARD_LOG_CATEGORIES;
use serde::{Deserialize, Serialize};
use std::cell::Cell;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::OnceLock;

/// Tag at the start of every live [`Instance`] ("GOSFMI2I").
const INSTANCE_MAGIC: u64 = 0x474f_5346_4d49_3249;
/// Tag at the start of every live FMU state ("GOSFMI2S").
const STATE_MAGIC: u64 = 0x474f_5346_4d49_3253;
/// Written over a tag when the object is freed, so a second free is detected.
const DEAD_MAGIC: u64 = 0xdead_dead_dead_dead;
/// First bytes of a serialized FMU state.
const SERIAL_MAGIC: &[u8; 8] = b"GOSFMUST";
/// Version of the serialized layout below; bump when it changes.
const SERIAL_VERSION: u32 = 2;

/// State of the Co-Simulation state machine of one instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl MachineState {
    /// The name used in log messages (the standard's).
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "instantiated",
            MachineState::InitializationMode => "initializationMode",
            MachineState::StepComplete => "stepComplete",
            MachineState::StepFailed => "stepFailed",
            MachineState::Terminated => "terminated",
            MachineState::Error => "error",
            MachineState::Fatal => "fatal",
        }
    }
}

use MachineState as S;

const ALL_BUT_FATAL: &[MachineState] = &[
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
];
const GET_STATES: &[MachineState] = &[
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
];
const SET_STATES: &[MachineState] = &[S::Instantiated, S::InitializationMode, S::StepComplete];
const STATUS_STATES: &[MachineState] = &[S::StepComplete, S::StepFailed];

// ---------------------------------------------------------------------------------------------
// Type erasure of the model.

/// What the export layer needs from a model, without its type. Implemented for every
/// [`Model`] by a private wrapper; not meant to be implemented by hand.
pub trait ErasedModel: Send {
    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn on_call(
        &mut self,
        call: &str,
        time: f64,
        values: &Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn setup_experiment(&mut self, tolerance: Option<f64>);
    fn step_commit(&mut self, no_set_prior: bool);
    /// A new model of the same type (`fmi2Reset`).
    fn fresh(&self, values: &Values, ctx: &Context) -> Result<Box<dyn ErasedModel>, ModelError>;
    fn clone_box(&self) -> Box<dyn ErasedModel>;
    fn serialize(&self) -> Result<Vec<u8>, String>;
    /// A model of the same type read from `bytes` (never panics on garbage).
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn ErasedModel>, String>;
    /// The model's own invariants of a decoded state ([`Model::check_restored`]).
    fn check_restored(&self, values: &Values) -> Result<(), String>;
    /// Rebuilds what a state from elsewhere cannot be trusted with ([`Model::adopt_foreign`]).
    fn adopt_foreign(&mut self, values: &Values) -> Result<Option<String>, String>;
}

struct ModelBox<T: Model>(T);

/// bincode options used for every (de)serialization: fixed-width integers, and a byte limit
/// on reading so that a garbage length prefix can not make us allocate without bound.
fn bincode_opts(limit: u64) -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit)
        .reject_trailing_bytes()
}

impl<T: Model> ErasedModel for ModelBox<T> {
    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.initialize(start_time, values, ctx)
    }
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.do_step(t, h, values, ctx)
    }
    fn on_call(
        &mut self,
        call: &str,
        time: f64,
        values: &Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.on_call(call, time, values, ctx)
    }
    fn setup_experiment(&mut self, tolerance: Option<f64>) {
        self.0.setup_experiment(tolerance)
    }
    fn step_commit(&mut self, no_set_prior: bool) {
        self.0.step_commit(no_set_prior)
    }
    fn fresh(&self, values: &Values, ctx: &Context) -> Result<Box<dyn ErasedModel>, ModelError> {
        Ok(Box::new(ModelBox(T::instantiate(values, ctx)?)))
    }
    fn clone_box(&self) -> Box<dyn ErasedModel> {
        Box::new(ModelBox(self.0.clone()))
    }
    fn serialize(&self) -> Result<Vec<u8>, String> {
        use bincode::Options;
        bincode_opts(u64::MAX)
            .serialize(&self.0)
            .map_err(|e| e.to_string())
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn ErasedModel>, String> {
        use bincode::Options;
        let m: T = bincode_opts(bytes.len() as u64)
            .deserialize(bytes)
            .map_err(|e| e.to_string())?;
        Ok(Box::new(ModelBox(m)))
    }
    fn check_restored(&self, values: &Values) -> Result<(), String> {
        self.0.check_restored(values)
    }
    fn adopt_foreign(&mut self, values: &Values) -> Result<Option<String>, String> {
        self.0.adopt_foreign(values)
    }
}

/// Creates the erased model of one type at `fmi2Instantiate`.
pub type CreateFn = fn(&Values, &Context) -> Result<Box<dyn ErasedModel>, ModelError>;

/// One model type of a binary: its spec and how to create it. Built by [`export_fmus!`].
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub spec: fn() -> &'static ModelSpec,
    pub create: CreateFn,
}

fn create_model<T: Model>(
    values: &Values,
    ctx: &Context,
) -> Result<Box<dyn ErasedModel>, ModelError> {
    Ok(Box::new(ModelBox(T::instantiate(values, ctx)?)))
}

impl ModelEntry {
    /// The entry of model type `T`.
    pub const fn of<T: Model>() -> ModelEntry {
        ModelEntry {
            spec: T::spec,
            create: create_model::<T>,
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Logging.

/// The callback struct copied at instantiation. Its pointers are the master's; FMI allows
/// calling them from whatever thread uses the instance.
#[derive(Clone, Copy)]
struct Callbacks(Fmi2CallbackFunctions);
// SAFETY: the environment pointer is opaque to us and only handed back to the master's logger,
// which FMI requires to be callable from the thread that calls the instance.
unsafe impl Send for Callbacks {}

/// Index of a standard category in [`STANDARD_LOG_CATEGORIES`].
const CAT_LOG_ALL: usize = 5;

/// The logger of one instance: master callback, instance name, enabled categories.
struct Logger {
    name: String,
    c_name: CString,
    callbacks: Callbacks,
    logging_on: bool,
    /// Names of all categories: the standard ones, then the model's.
    categories: Vec<&'static str>,
    enabled: Vec<bool>,
    /// Set when a warning was logged during the current call (it then returns fmi2Warning).
    warned: Cell<bool>,
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Calls the master's logger as `logger(env, name, status, category, "%s", message)`, so a `%`
/// in the message is harmless.
fn call_logger(
    cb: &Fmi2CallbackFunctions,
    name: &CStr,
    status: Fmi2Status,
    category: &str,
    message: &str,
) {
    if let Some(logger) = cb.logger {
        let cat = to_cstring(category);
        let msg = to_cstring(message);
        // SAFETY: the master gave this logger for exactly this purpose; all strings are valid
        // NUL-terminated strings that live across the call.
        unsafe {
            logger(
                cb.component_environment,
                name.as_ptr(),
                status as RawStatus,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

impl Logger {
    fn emit(&self, status: Fmi2Status, category: &str, message: &str) {
        call_logger(&self.callbacks.0, &self.c_name, status, category, message);
    }

    fn set_all(&mut self, on: bool) {
        self.enabled.iter_mut().for_each(|e| *e = on);
    }

    fn is_enabled(&self, category: &str) -> bool {
        if !self.logging_on {
            return false;
        }
        if self.enabled[CAT_LOG_ALL] {
            return true;
        }
        self.categories
            .iter()
            .position(|c| *c == category)
            .is_some_and(|i| self.enabled[i])
    }

    /// An `fmi2Error` message: always forwarded.
    fn error(&self, message: &str) {
        self.emit(Fmi2Status::Error, "logStatusError", message);
    }
    fn fatal(&self, message: &str) {
        self.emit(Fmi2Status::Fatal, "logStatusFatal", message);
    }
    fn discard(&self, message: &str) {
        self.emit(Fmi2Status::Discard, "logStatusDiscard", message);
    }
    /// A mode change: shown if `logEvents` is enabled.
    fn event(&self, message: &str) {
        if self.is_enabled("logEvents") {
            self.emit(Fmi2Status::Ok, "logEvents", message);
        }
    }
}

impl Log for Logger {
    fn log(&self, category: &str, message: &str) {
        if self.is_enabled(category) {
            self.emit(Fmi2Status::Ok, category, message);
        }
    }
    fn warning(&self, message: &str) {
        self.warned.set(true);
        self.emit(Fmi2Status::Warning, "logStatusWarning", message);
    }
    fn callbacks(&self) -> Option<Fmi2CallbackFunctions> {
        Some(self.callbacks.0)
    }
}

// ---------------------------------------------------------------------------------------------
// The instance.

/// The time/state part of an instance that an FMU state saves besides the model and values.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Clock {
    state: MachineState,
    /// Current communication point (end of the last successful step).
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
}

/// One FMU instance, what an `fmi2Component` points to.
pub struct Instance {
    magic: u64,
    spec: &'static ModelSpec,
    /// Variables per base type (Real, Integer, Boolean, String), indexed by value reference.
    by_type: [Vec<&'static Variable>; 4],
    log: Logger,
    resource_dir: Option<PathBuf>,
    clock: Clock,
    values: Values,
    model: Box<dyn ErasedModel>,
    /// Strings handed out by the last `fmi2GetString`; kept alive until the next one.
    string_out: Vec<CString>,
    /// The last discarded step was a [`Severity::Terminate`]: `fmi2Terminated` is true.
    wants_termination: bool,
    /// In Initialization Mode: a parameter, an input or the state changed since the outputs
    /// were last computed (see [`Instance::refresh_initial_outputs`]).
    initial_outputs_stale: bool,
}

/// A saved FMU state, what an `fmi2FMUstate` points to.
struct SavedState {
    magic: u64,
    guid: &'static str,
    clock: Clock,
    values: Values,
    model: Box<dyn ErasedModel>,
}

/// The serialized form of everything but the model (the model's bytes follow as a blob).
#[derive(Serialize, Deserialize)]
struct SerialState {
    clock: Clock,
    values: Values,
    model: Vec<u8>,
}

fn type_index(ty: VarType) -> usize {
    match ty {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// Outcome of a call body: the status to return. Errors carry their message, already logged.
type CallResult = Result<Fmi2Status, Fmi2Status>;

macro_rules! ctx {
    ($inst:expr) => {
        Context {
            instance_name: &$inst.log.name,
            resource_dir: $inst.resource_dir.as_deref(),
            log: &$inst.log,
        }
    };
}

impl Instance {
    /// Rejects a call that is illegal in the current state (logged; state unchanged).
    fn require(&self, call: &str, legal: &[MachineState]) -> Result<(), Fmi2Status> {
        if legal.contains(&self.clock.state) {
            Ok(())
        } else {
            self.log.error(&format!(
                "{call} is not allowed in state {} (instance '{}')",
                self.clock.state.name(),
                self.log.name
            ));
            Err(Fmi2Status::Error)
        }
    }

    /// An error in the arguments or the model: logged, and the instance goes to state error.
    fn fail(&mut self, message: &str) -> Fmi2Status {
        self.log.error(message);
        if self.clock.state != S::Fatal {
            self.clock.state = S::Error;
        }
        Fmi2Status::Error
    }

    /// Maps a model error to its status (and state), logging its message.
    fn model_failure(&mut self, call: &str, e: ModelError) -> Fmi2Status {
        let msg = format!("{call}: {}", e.message);
        match e.severity {
            Severity::Discard | Severity::Terminate => {
                self.log.discard(&msg);
                Fmi2Status::Discard
            }
            Severity::Error => self.fail(&msg),
            Severity::Fatal => {
                self.clock.state = S::Fatal;
                self.log.fatal(&msg);
                Fmi2Status::Fatal
            }
        }
    }

    /// `fmi2OK`, or `fmi2Warning` if the model logged a warning during this call.
    fn ok(&self) -> Fmi2Status {
        if self.log.warned.get() {
            Fmi2Status::Warning
        } else {
            Fmi2Status::Ok
        }
    }

    /// In Initialization Mode, outputs and calculated parameters are what
    /// `fmi2ExitInitializationMode` would make them from the parameters and inputs set so far
    /// (FMI 2.0 sections 2.2.7 and 4.2.4: a master may read them there and hand them over before
    /// the exit). One mechanism for every model: `Model::initialize` runs on a copy of the model
    /// and the values, and only those variables are taken over, so the instance itself is
    /// untouched and its exit computes the same values again. Runs once per change.
    fn refresh_initial_outputs(&mut self, call: &str) -> Result<(), Fmi2Status> {
        if self.clock.state != S::InitializationMode || !self.initial_outputs_stale {
            return Ok(());
        }
        let mut model = self.model.clone_box();
        let mut values = self.values.clone();
        let ctx = ctx!(self);
        if let Err(e) = model.initialize(self.clock.start_time, &mut values, &ctx) {
            return Err(self.model_failure(call, e));
        }
        for var in &self.spec.variables {
            if !matches!(
                var.causality,
                Causality::Output | Causality::CalculatedParameter
            ) {
                continue;
            }
            let k = var.vr as usize;
            match var.ty {
                VarType::Real => self.values.reals[k] = values.reals[k],
                VarType::Integer => self.values.integers[k] = values.integers[k],
                VarType::Boolean => self.values.booleans[k] = values.booleans[k],
                VarType::String => {
                    std::mem::swap(&mut self.values.strings[k], &mut values.strings[k])
                }
            }
        }
        self.initial_outputs_stale = false;
        Ok(())
    }

    /// Runs the model's `on_call` hook.
    fn hook(&mut self, call: &str) -> Result<(), Fmi2Status> {
        let time = self.clock.time;
        let ctx = ctx!(self);
        match self.model.on_call(call, time, &self.values, &ctx) {
            Ok(()) => Ok(()),
            Err(e) => Err(self.model_failure(call, e)),
        }
    }

    fn variable(
        &self,
        call: &str,
        ty: VarType,
        vr: Fmi2ValueReference,
    ) -> Result<&'static Variable, String> {
        match self.by_type[type_index(ty)].get(vr as usize) {
            Some(v) => Ok(v),
            None => {
                let other: Vec<&str> = self
                    .spec
                    .variables
                    .iter()
                    .filter(|v| v.vr == vr && v.ty != ty)
                    .map(|v| v.name.as_str())
                    .collect();
                let hint = if other.is_empty() {
                    String::new()
                } else {
                    format!(" (vr {vr} of another type is {})", other.join(", "))
                };
                Err(format!(
                    "{call}: unknown value reference {vr}: model {} has {} {} variables{hint}",
                    self.spec.model_identifier,
                    self.by_type[type_index(ty)].len(),
                    type_name(ty),
                ))
            }
        }
    }

    /// May `var` be set in the current state?
    fn check_settable(&self, call: &str, var: &Variable) -> Result<(), String> {
        let st = self.clock.state;
        let ok = match (var.causality, var.variability) {
            (_, Variability::Constant) => false,
            (Causality::Parameter, Variability::Tunable) => true,
            (Causality::Parameter, _) => st != S::StepComplete,
            (Causality::Input, _) => true,
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let what = match (var.causality, var.variability) {
            (_, Variability::Constant) => "a constant".to_string(),
            (Causality::Parameter, v) => format!(
                "a {} parameter",
                if v == Variability::Fixed {
                    "fixed"
                } else {
                    "non-tunable"
                }
            ),
            (Causality::CalculatedParameter, _) => "a calculated parameter".to_string(),
            (Causality::Output, _) => "an output".to_string(),
            (Causality::Local, _) => "a local variable".to_string(),
            (Causality::Independent, _) => "the independent variable".to_string(),
            (Causality::Input, _) => "an input".to_string(),
        };
        Err(format!(
            "{call}: variable '{}' (vr {}) is {what} and can not be set in state {}",
            var.name,
            var.vr,
            st.name()
        ))
    }

    /// Range check of a numeric value for parameters and inputs.
    fn check_range(
        call: &str,
        var: &Variable,
        x: f64,
        shown: &dyn std::fmt::Display,
    ) -> Result<(), String> {
        if !matches!(var.causality, Causality::Parameter | Causality::Input) {
            return Ok(());
        }
        let lo = var.min.unwrap_or(f64::NEG_INFINITY);
        let hi = var.max.unwrap_or(f64::INFINITY);
        if x < lo || x > hi {
            return Err(format!(
                "{call}: value {shown} of '{}' (vr {}) is outside its range [{}, {}]",
                var.name,
                var.vr,
                var.min.map_or("-inf".to_string(), |m| m.to_string()),
                var.max.map_or("inf".to_string(), |m| m.to_string()),
            ));
        }
        Ok(())
    }
}

/// Resolves the component pointer: NULL, misaligned or untagged pointers give `None`.
///
/// # Safety
/// `c` must be NULL or point to readable memory; a freed instance is detected only as long as
/// its memory was not reused (best effort).
unsafe fn instance<'a>(c: Fmi2Component) -> Option<&'a mut Instance> {
    if c.is_null() || (c as usize) & (std::mem::align_of::<Instance>() - 1) != 0 {
        return None;
    }
    let p = c as *mut Instance;
    if std::ptr::read_volatile(std::ptr::addr_of!((*p).magic)) != INSTANCE_MAGIC {
        return None;
    }
    Some(&mut *p)
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// Runs `body` on the instance behind `c` under `catch_unwind`: NULL/garbage component →
/// fmi2Error; panic → state fatal, fmi2Fatal and a log line.
fn with_instance(
    c: Fmi2Component,
    call: &'static str,
    body: impl FnOnce(&mut Instance) -> CallResult,
) -> RawStatus {
    // SAFETY: see `instance`; the C caller guarantees no concurrent use of one instance.
    let Some(inst) = (unsafe { instance(c) }) else {
        return Fmi2Status::Error as RawStatus;
    };
    let p: *mut Instance = inst;
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is the live instance resolved above.
        let inst = unsafe { &mut *p };
        inst.log.warned.set(false);
        body(inst)
    }));
    match r {
        Ok(Ok(s)) | Ok(Err(s)) => s as RawStatus,
        Err(payload) => {
            let msg = panic_message(&*payload);
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: the borrow inside the closure ended with the unwinding.
                let inst = unsafe { &mut *p };
                inst.clock.state = S::Fatal;
                inst.log
                    .fatal(&format!("{call}: internal error (panic): {msg}"));
            }));
            Fmi2Status::Fatal as RawStatus
        }
    }
}

/// Rejects a NULL array with a non-zero length.
fn check_array<P>(
    inst: &mut Instance,
    call: &str,
    what: &str,
    p: *const P,
    n: usize,
) -> Result<(), Fmi2Status> {
    if n > 0 && p.is_null() {
        return Err(inst.fail(&format!("{call}: {what} is NULL but nvr = {n}")));
    }
    Ok(())
}

/// # Safety
/// `p` must be NULL only if `n == 0`, else point to `n` readable elements (checked by caller).
unsafe fn slice<'a, P>(p: *const P, n: usize) -> &'a [P] {
    if n == 0 {
        &[]
    } else {
        std::slice::from_raw_parts(p, n)
    }
}

// ---------------------------------------------------------------------------------------------
// Resource URI.

fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            let hex = |c: u8| (c as char).to_digit(16);
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

/// `file:///abs`, `file://localhost/abs` and `file:/abs` → `/abs` (percent-decoded); anything
/// else → `None` (a model that needs resources reports that itself).
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(r) = rest.strip_prefix("//") {
        // Authority: empty or localhost.
        let slash = r.find('/')?;
        let (host, p) = r.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        p
    } else if rest.starts_with('/') {
        rest
    } else {
        return None;
    };
    let bytes = percent_decode(path);
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStringExt;
        Some(PathBuf::from(std::ffi::OsString::from_vec(bytes)))
    }
    #[cfg(not(unix))]
    {
        Some(PathBuf::from(String::from_utf8_lossy(&bytes).into_owned()))
    }
}

// ---------------------------------------------------------------------------------------------
// The functions. Each `pub unsafe fn` here is the body of one exported C function; the
// pointer arguments follow the FMI 2.0 contract (checked where a NULL is plausible).

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `gosFmuModelDescription(index)`: the modelDescription.xml of the index-th model, NULL past
/// the end. `cache` keeps the NUL-terminated copies alive for the life of the binary.
pub fn model_description(
    models: &[ModelEntry],
    cache: &OnceLock<Vec<CString>>,
    index: usize,
) -> *const c_char {
    let r = catch_unwind(|| {
        let xmls =
            cache.get_or_init(|| models.iter().map(|m| to_cstring(&(m.spec)().xml)).collect());
        xmls.get(index).map_or(std::ptr::null(), |x| x.as_ptr())
    });
    r.unwrap_or(std::ptr::null())
}

/// `fmi2Instantiate`: picks the model of `models` by GUID.
///
/// # Safety
/// String arguments NULL or NUL-terminated; `functions` NULL or a valid callback struct.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    models: &[ModelEntry],
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let cb = *functions;
    let name_for_log = if instance_name.is_null() {
        c"?".to_owned()
    } else {
        CStr::from_ptr(instance_name).to_owned()
    };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let fail = |msg: &str| {
            call_logger(
                &cb,
                &name_for_log,
                Fmi2Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return fail("instanceName is NULL");
        }
        let name = name_for_log.to_string_lossy().into_owned();
        if guid.is_null() {
            return fail("fmuGUID is NULL");
        }
        let guid = CStr::from_ptr(guid).to_string_lossy().into_owned();
        let Some(entry) = models.iter().find(|m| (m.spec)().guid == guid) else {
            let known: Vec<String> = models
                .iter()
                .map(|m| format!("{} {}", (m.spec)().model_identifier, (m.spec)().guid))
                .collect();
            return fail(&format!(
                "unknown GUID {guid}: this binary contains {} (the FMU's modelDescription.xml and binary disagree?)",
                known.join(", ")
            ));
        };
        let spec = (entry.spec)();
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(&format!(
                "{} supports only Co-Simulation (fmuType {fmu_type} requested; ModelExchange = {FMI2_MODEL_EXCHANGE})",
                spec.model_identifier
            ));
        }
        let resource_dir = if resource_location.is_null() {
            None
        } else {
            resource_path(&CStr::from_ptr(resource_location).to_string_lossy())
        };
        let mut categories: Vec<&'static str> =
            STANDARD_LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
        categories.extend(spec.log_categories.iter().map(|(n, _)| n.as_str()));
        let mut log = Logger {
            name,
            c_name: name_for_log.clone(),
            callbacks: Callbacks(cb),
            logging_on: logging_on != FMI2_FALSE,
            enabled: vec![false; categories.len()],
            categories,
            warned: Cell::new(false),
        };
        log.set_all(logging_on != FMI2_FALSE);
        let mut by_type: [Vec<&'static Variable>; 4] = Default::default();
        for v in &spec.variables {
            let list = &mut by_type[type_index(v.ty)];
            // Value references are dense per type (SpecBuilder); guard anyway.
            assert_eq!(
                v.vr as usize,
                list.len(),
                "value references of {} are not dense",
                spec.model_identifier
            );
            list.push(v);
        }
        let values = Values::from_spec(spec);
        let model = {
            let ctx = Context {
                instance_name: &log.name,
                resource_dir: resource_dir.as_deref(),
                log: &log,
            };
            match (entry.create)(&values, &ctx) {
                Ok(m) => m,
                Err(e) => return fail(&format!("{}: {}", spec.model_identifier, e.message)),
            }
        };
        let start = spec.default_experiment.start_time;
        let inst = Box::new(Instance {
            magic: INSTANCE_MAGIC,
            spec,
            by_type,
            log,
            resource_dir,
            clock: Clock {
                state: S::Instantiated,
                time: start,
                start_time: start,
                stop_time: None,
                last_successful_time: start,
            },
            values,
            model,
            string_out: Vec::new(),
            wants_termination: false,
            initial_outputs_stale: true,
        });
        inst.log.event(&format!(
            "fmi2Instantiate: {} {}",
            spec.model_identifier, spec.guid
        ));
        Box::into_raw(inst) as Fmi2Component
    }));
    match r {
        Ok(c) => c,
        Err(p) => {
            let msg = panic_message(&*p);
            let _ = catch_unwind(AssertUnwindSafe(|| {
                call_logger(
                    &cb,
                    &name_for_log,
                    Fmi2Status::Fatal,
                    "logStatusFatal",
                    &format!("fmi2Instantiate: internal error (panic): {msg}"),
                )
            }));
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance` (legal in every state; NULL is ignored).
///
/// # Safety
/// `c` NULL or a component of this binary not freed before.
pub unsafe fn free_instance(c: Fmi2Component) {
    let Some(inst) = instance(c) else { return };
    let p: *mut Instance = inst;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        (*p).log.event("fmi2FreeInstance");
        (*p).magic = DEAD_MAGIC;
        drop(Box::from_raw(p));
    }));
}

/// `fmi2SetDebugLogging`: 0 categories = all; an unknown category is an error (nothing changed).
///
/// # Safety
/// `categories` points to `n` strings (or NULL if n = 0).
pub unsafe fn set_debug_logging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> RawStatus {
    with_instance(c, "fmi2SetDebugLogging", |inst| {
        const CALL: &str = "fmi2SetDebugLogging";
        inst.require(CALL, ALL_BUT_FATAL)?;
        let on = on != FMI2_FALSE;
        if n == 0 {
            inst.log.logging_on = on;
            inst.log.set_all(on);
            return Ok(Fmi2Status::Ok);
        }
        check_array(inst, CALL, "categories", categories, n)?;
        let mut idx = Vec::with_capacity(n);
        for &cat in slice(categories, n) {
            if cat.is_null() {
                return Err(inst.fail(&format!("{CALL}: a category is NULL")));
            }
            let name = CStr::from_ptr(cat).to_string_lossy();
            match inst.log.categories.iter().position(|c| *c == name) {
                Some(i) => idx.push(i),
                None => {
                    let known = inst.log.categories.join(", ");
                    return Err(inst.fail(&format!(
                        "{CALL}: unknown log category '{name}' (known: {known})"
                    )));
                }
            }
        }
        for i in idx {
            inst.log.enabled[i] = on;
        }
        if on {
            inst.log.logging_on = true;
        }
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SetupExperiment`: records start (and stop) time.
pub fn setup_experiment(
    c: Fmi2Component,
    tol_defined: Fmi2Boolean,
    tol: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> RawStatus {
    with_instance(c, "fmi2SetupExperiment", |inst| {
        const CALL: &str = "fmi2SetupExperiment";
        inst.require(CALL, &[S::Instantiated])?;
        if !start.is_finite() {
            return Err(inst.fail(&format!("{CALL}: startTime {start} is not finite")));
        }
        let stop_time = if stop_defined != FMI2_FALSE {
            if !(stop.is_finite() && stop >= start) {
                return Err(inst.fail(&format!(
                    "{CALL}: stopTime {stop} is not a finite time >= startTime {start}"
                )));
            }
            Some(stop)
        } else {
            None
        };
        inst.clock.start_time = start;
        inst.clock.time = start;
        inst.clock.last_successful_time = start;
        inst.clock.stop_time = stop_time;
        let tolerance = (tol_defined != FMI2_FALSE).then_some(tol);
        inst.model.setup_experiment(tolerance);
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2EnterInitializationMode`.
pub fn enter_initialization_mode(c: Fmi2Component) -> RawStatus {
    with_instance(c, "fmi2EnterInitializationMode", |inst| {
        const CALL: &str = "fmi2EnterInitializationMode";
        inst.require(CALL, &[S::Instantiated])?;
        inst.clock.time = inst.clock.start_time;
        inst.hook(CALL)?;
        inst.clock.state = S::InitializationMode;
        inst.log
            .event(&format!("{CALL}: start time {}", inst.clock.start_time));
        Ok(inst.ok())
    })
}

/// `fmi2ExitInitializationMode`: runs `Model::initialize`.
pub fn exit_initialization_mode(c: Fmi2Component) -> RawStatus {
    with_instance(c, "fmi2ExitInitializationMode", |inst| {
        const CALL: &str = "fmi2ExitInitializationMode";
        inst.require(CALL, &[S::InitializationMode])?;
        inst.hook(CALL)?;
        let start = inst.clock.start_time;
        let ctx = ctx!(inst);
        if let Err(e) = inst.model.initialize(start, &mut inst.values, &ctx) {
            return Err(inst.model_failure(CALL, e));
        }
        inst.clock.state = S::StepComplete;
        inst.clock.time = start;
        inst.clock.last_successful_time = start;
        inst.log.event(CALL);
        Ok(inst.ok())
    })
}

/// `fmi2Terminate`.
pub fn terminate(c: Fmi2Component) -> RawStatus {
    with_instance(c, "fmi2Terminate", |inst| {
        inst.require("fmi2Terminate", &[S::StepComplete, S::StepFailed])?;
        inst.clock.state = S::Terminated;
        inst.log.event("fmi2Terminate");
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2Reset`: back to instantiated with start values and a fresh model.
pub fn reset(c: Fmi2Component) -> RawStatus {
    with_instance(c, "fmi2Reset", |inst| {
        const CALL: &str = "fmi2Reset";
        inst.require(CALL, ALL_BUT_FATAL)?;
        let values = Values::from_spec(inst.spec);
        let ctx = ctx!(inst);
        let model = match inst.model.fresh(&values, &ctx) {
            Ok(m) => m,
            Err(e) => return Err(inst.model_failure(CALL, e)),
        };
        inst.model = model;
        inst.values = values;
        inst.initial_outputs_stale = true;
        let start = inst.spec.default_experiment.start_time;
        inst.clock = Clock {
            state: S::Instantiated,
            time: start,
            start_time: start,
            stop_time: None,
            last_successful_time: start,
        };
        inst.string_out.clear();
        inst.wants_termination = false;
        inst.log.event(CALL);
        Ok(Fmi2Status::Ok)
    })
}

/// Shared body of the four `fmi2GetXXX`.
unsafe fn get_values<E>(
    c: Fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut E,
    read: impl Fn(&mut Instance, usize) -> E,
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, GET_STATES)?;
        check_array(inst, call, "vr", vr, n)?;
        check_array(inst, call, "value", out as *const E, n)?;
        let vrs = slice(vr, n);
        for &r in vrs {
            if let Err(m) = inst.variable(call, ty, r) {
                return Err(inst.fail(&m));
            }
        }
        inst.hook(call)?;
        inst.refresh_initial_outputs(call)?;
        for (i, &r) in vrs.iter().enumerate() {
            out.add(i).write(read(inst, r as usize));
        }
        Ok(inst.ok())
    })
}

/// `fmi2GetReal`.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn get_real(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut Fmi2Real,
) -> RawStatus {
    get_values(c, "fmi2GetReal", VarType::Real, vr, n, out, |i, k| {
        i.values.reals[k]
    })
}

/// `fmi2GetInteger`.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn get_integer(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut Fmi2Integer,
) -> RawStatus {
    get_values(c, "fmi2GetInteger", VarType::Integer, vr, n, out, |i, k| {
        i.values.integers[k]
    })
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn get_boolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut Fmi2Boolean,
) -> RawStatus {
    get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, n, out, |i, k| {
        if i.values.booleans[k] {
            FMI2_TRUE
        } else {
            FMI2_FALSE
        }
    })
}

/// `fmi2GetString`: the pointers stay valid until the next `fmi2GetString` (or reset/free)
/// of this instance.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn get_string(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    out: *mut Fmi2String,
) -> RawStatus {
    with_instance(c, "fmi2GetString", |inst| {
        const CALL: &str = "fmi2GetString";
        inst.require(CALL, GET_STATES)?;
        check_array(inst, CALL, "vr", vr, n)?;
        check_array(inst, CALL, "value", out as *const Fmi2String, n)?;
        let vrs = slice(vr, n);
        for &r in vrs {
            if let Err(m) = inst.variable(CALL, VarType::String, r) {
                return Err(inst.fail(&m));
            }
        }
        inst.hook(CALL)?;
        inst.refresh_initial_outputs(CALL)?;
        inst.string_out.clear();
        for &r in vrs {
            let s = to_cstring(&inst.values.strings[r as usize]);
            inst.string_out.push(s);
        }
        for (i, s) in inst.string_out.iter().enumerate() {
            out.add(i).write(s.as_ptr());
        }
        Ok(inst.ok())
    })
}

/// Shared body of the four `fmi2SetXXX`: validates every element first (so a failing call
/// changes nothing), runs the hook, then writes.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<E: Copy>(
    c: Fmi2Component,
    call: &'static str,
    ty: VarType,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const E,
    check: impl Fn(&Variable, E) -> Result<(), String>,
    write: impl Fn(&mut Values, usize, E),
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, SET_STATES)?;
        check_array(inst, call, "vr", vr, n)?;
        check_array(inst, call, "value", vals, n)?;
        let vrs = slice(vr, n);
        let xs = slice(vals, n);
        for (&r, &x) in vrs.iter().zip(xs) {
            let checked = inst
                .variable(call, ty, r)
                .and_then(|var| inst.check_settable(call, var).map(|_| var))
                .and_then(|var| check(var, x));
            if let Err(m) = checked {
                return Err(inst.fail(&m));
            }
        }
        inst.hook(call)?;
        for (&r, &x) in vrs.iter().zip(xs) {
            write(&mut inst.values, r as usize, x);
        }
        inst.initial_outputs_stale = true;
        Ok(inst.ok())
    })
}

/// `fmi2SetReal`: rejects NaN/Inf and parameters/inputs outside [min, max].
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn set_real(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const Fmi2Real,
) -> RawStatus {
    const CALL: &str = "fmi2SetReal";
    set_values(
        c,
        CALL,
        VarType::Real,
        vr,
        n,
        vals,
        |var, x| {
            if !x.is_finite() {
                return Err(format!(
                    "{CALL}: value {x} of '{}' (vr {}) is not finite",
                    var.name, var.vr
                ));
            }
            Instance::check_range(CALL, var, x, &x)
        },
        |v, k, x| v.reals[k] = x,
    )
}

/// `fmi2SetInteger`: rejects parameters/inputs outside [min, max].
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn set_integer(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const Fmi2Integer,
) -> RawStatus {
    const CALL: &str = "fmi2SetInteger";
    set_values(
        c,
        CALL,
        VarType::Integer,
        vr,
        n,
        vals,
        |var, x| Instance::check_range(CALL, var, x as f64, &x),
        |v, k, x| v.integers[k] = x,
    )
}

/// `fmi2SetBoolean`: any non-zero value is true.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL).
pub unsafe fn set_boolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const Fmi2Boolean,
) -> RawStatus {
    set_values(
        c,
        "fmi2SetBoolean",
        VarType::Boolean,
        vr,
        n,
        vals,
        |_, _| Ok(()),
        |v, k, x| v.booleans[k] = x != FMI2_FALSE,
    )
}

/// `fmi2SetString`: strings are copied; NULL or non-UTF-8 strings are rejected.
///
/// # Safety
/// Arrays of `n` elements (checked for NULL); each string NUL-terminated.
pub unsafe fn set_string(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    vals: *const Fmi2String,
) -> RawStatus {
    const CALL: &str = "fmi2SetString";
    set_values(
        c,
        CALL,
        VarType::String,
        vr,
        n,
        vals,
        |var, s| {
            if s.is_null() {
                return Err(format!(
                    "{CALL}: value of '{}' (vr {}) is NULL",
                    var.name, var.vr
                ));
            }
            CStr::from_ptr(s).to_str().map(|_| ()).map_err(|_| {
                format!(
                    "{CALL}: value of '{}' (vr {}) is not valid UTF-8",
                    var.name, var.vr
                )
            })
        },
        |v, k, s| {
            let text = CStr::from_ptr(s).to_str().unwrap_or_default();
            text.clone_into(&mut v.strings[k]);
        },
    )
}

/// `fmi2DoStep`: checks `h > 0` and the communication point, runs `Model::do_step`.
pub fn do_step(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real, no_set_prior: Fmi2Boolean) -> RawStatus {
    with_instance(c, "fmi2DoStep", |inst| {
        const CALL: &str = "fmi2DoStep";
        inst.require(CALL, &[S::StepComplete])?;
        if !(h > 0.0 && h.is_finite()) {
            return Err(inst.fail(&format!(
                "{CALL}: communicationStepSize {h} must be finite and > 0"
            )));
        }
        let now = inst.clock.time;
        let tol = 1e-9 * now.abs().max(1.0);
        if !t.is_finite() || (t - now).abs() > tol {
            return Err(inst.fail(&format!(
                "{CALL}: currentCommunicationPoint {t} is not the end of the previous step {now} (instance '{}')",
                inst.log.name
            )));
        }
        if let Some(stop) = inst.clock.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(inst.fail(&format!(
                    "{CALL}: step to {} goes past stopTime {stop}",
                    t + h
                )));
            }
        }
        // The hook's errors count as the step's (a discard there also leaves stepFailed).
        let ctx = ctx!(inst);
        let r = inst
            .model
            .on_call(CALL, now, &inst.values, &ctx)
            .and_then(|_| {
                inst.model.step_commit(no_set_prior != FMI2_FALSE);
                inst.model.do_step(t, h, &mut inst.values, &ctx)
            });
        match r {
            Ok(()) => {
                inst.clock.time = t + h;
                inst.clock.last_successful_time = t + h;
                Ok(inst.ok())
            }
            Err(e) => {
                let discard = matches!(e.severity, Severity::Discard | Severity::Terminate);
                inst.wants_termination = e.severity == Severity::Terminate;
                let s = inst.model_failure(CALL, e);
                if discard {
                    inst.clock.state = S::StepFailed;
                    inst.clock.last_successful_time = now;
                }
                Err(s)
            }
        }
    })
}

/// A function this FMU does not support: fmi2Error and a log line.
pub fn unsupported(c: Fmi2Component, call: &'static str, why: &'static str) -> RawStatus {
    with_instance(c, call, |inst| {
        Err(inst.fail(&format!("{call} is not supported: {why}")))
    })
}

/// `fmi2GetStatus`: fmi2DoStepStatus and fmi2PendingStatus are not available (no asynchronous
/// steps) → fmi2Discard, as the standard says.
///
/// # Safety
/// `value` NULL or writable.
pub unsafe fn get_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut RawStatus,
) -> RawStatus {
    status_query(c, "fmi2GetStatus", kind, value, |_, _| None)
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime is available.
///
/// # Safety
/// `value` NULL or writable.
pub unsafe fn get_real_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> RawStatus {
    status_query(c, "fmi2GetRealStatus", kind, value, |inst, k| {
        (k == FMI2_LAST_SUCCESSFUL_TIME).then_some(inst.clock.last_successful_time)
    })
}

/// `fmi2GetIntegerStatus`: no status kind of type Integer exists → fmi2Discard.
///
/// # Safety
/// `value` NULL or writable.
pub unsafe fn get_integer_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> RawStatus {
    status_query(c, "fmi2GetIntegerStatus", kind, value, |_, _| None)
}

/// `fmi2GetBooleanStatus`: fmi2Terminated is true after a step the model discarded to end the
/// simulation ([`Severity::Terminate`]); false after any other discard (the master may retry
/// from a restored state with a smaller step, FMI 2.0 section 4.2.3).
///
/// # Safety
/// `value` NULL or writable.
pub unsafe fn get_boolean_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> RawStatus {
    status_query(c, "fmi2GetBooleanStatus", kind, value, |inst, k| {
        (k == FMI2_TERMINATED).then_some(
            if inst.clock.state == S::StepFailed && inst.wants_termination {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            },
        )
    })
}

/// `fmi2GetStringStatus`: fmi2PendingStatus is not available → fmi2Discard.
///
/// # Safety
/// `value` NULL or writable.
pub unsafe fn get_string_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> RawStatus {
    status_query(c, "fmi2GetStringStatus", kind, value, |_, _| None)
}

unsafe fn status_query<E>(
    c: Fmi2Component,
    call: &'static str,
    kind: Fmi2StatusKind,
    value: *mut E,
    get: impl Fn(&Instance, Fmi2StatusKind) -> Option<E>,
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, STATUS_STATES)?;
        if value.is_null() {
            return Err(inst.fail(&format!("{call}: value is NULL")));
        }
        if !(FMI2_DO_STEP_STATUS..=FMI2_TERMINATED).contains(&kind) {
            return Err(inst.fail(&format!("{call}: unknown fmi2StatusKind {kind}")));
        }
        match get(inst, kind) {
            Some(v) => {
                value.write(v);
                Ok(Fmi2Status::Ok)
            }
            None => {
                inst.log.discard(&format!(
                    "{call}: status kind {kind} is not available from this FMU"
                ));
                Ok(Fmi2Status::Discard)
            }
        }
    })
}

// ---------------------------------------------------------------------------------------------
// FMU states.

/// Resolves an FMU state pointer of the instance's model.
unsafe fn saved_state<'a>(
    inst: &mut Instance,
    call: &str,
    s: Fmi2FmuState,
) -> Result<&'a mut SavedState, Fmi2Status> {
    if s.is_null() || (s as usize) & (std::mem::align_of::<SavedState>() - 1) != 0 {
        return Err(inst.fail(&format!("{call}: FMUstate is NULL or not an FMU state")));
    }
    let p = s as *mut SavedState;
    if std::ptr::read_volatile(std::ptr::addr_of!((*p).magic)) != STATE_MAGIC {
        return Err(inst.fail(&format!(
            "{call}: FMUstate is not a live FMU state (freed already?)"
        )));
    }
    if (*p).guid != inst.spec.guid {
        return Err(inst.fail(&format!(
            "{call}: the FMU state belongs to another model (GUID {})",
            (*p).guid
        )));
    }
    Ok(&mut *p)
}

fn snapshot(inst: &Instance) -> SavedState {
    SavedState {
        magic: STATE_MAGIC,
        guid: inst.spec.guid.as_str(),
        clock: inst.clock,
        values: inst.values.clone(),
        model: inst.model.clone_box(),
    }
}

/// `fmi2GetFMUstate`: a new state, or the given one overwritten if `*state` is not NULL.
///
/// # Safety
/// `state` NULL (error) or writable; `*state` NULL or a state of this instance's model.
pub unsafe fn get_fmu_state(c: Fmi2Component, state: *mut Fmi2FmuState) -> RawStatus {
    with_instance(c, "fmi2GetFMUstate", |inst| {
        const CALL: &str = "fmi2GetFMUstate";
        inst.require(CALL, ALL_BUT_FATAL)?;
        if state.is_null() {
            return Err(inst.fail(&format!("{CALL}: FMUstate pointer is NULL")));
        }
        let snap = snapshot(inst);
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(snap)) as Fmi2FmuState;
        } else {
            let old = saved_state(inst, CALL, *state)?;
            *old = snap;
        }
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2SetFMUstate`: restores model, values, time and state-machine state.
///
/// # Safety
/// `state` a state from `fmi2GetFMUstate`/`fmi2DeSerializeFMUstate` (checked for NULL/tag).
pub unsafe fn set_fmu_state(c: Fmi2Component, state: Fmi2FmuState) -> RawStatus {
    with_instance(c, "fmi2SetFMUstate", |inst| {
        const CALL: &str = "fmi2SetFMUstate";
        inst.require(CALL, ALL_BUT_FATAL)?;
        let s = saved_state(inst, CALL, state)?;
        inst.clock = s.clock;
        inst.values.clone_from(&s.values);
        inst.model = s.model.clone_box();
        inst.wants_termination = false;
        inst.initial_outputs_stale = true;
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (NULL is a no-op).
///
/// # Safety
/// `state` NULL or writable.
pub unsafe fn free_fmu_state(c: Fmi2Component, state: *mut Fmi2FmuState) -> RawStatus {
    with_instance(c, "fmi2FreeFMUstate", |inst| {
        const CALL: &str = "fmi2FreeFMUstate";
        inst.require(CALL, ALL_BUT_FATAL)?;
        if state.is_null() || (*state).is_null() {
            return Ok(Fmi2Status::Ok);
        }
        let s = saved_state(inst, CALL, *state)?;
        s.magic = DEAD_MAGIC;
        drop(Box::from_raw(s as *mut SavedState));
        *state = std::ptr::null_mut();
        Ok(Fmi2Status::Ok)
    })
}

/// FNV-1a, to detect corrupted serialized states.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Layout: magic (8) | version u32 | GUID length u32 | GUID | payload length u64 |
/// FNV-1a of the payload u64 | provenance tag (32, [`state_mac`]) | payload (bincode of
/// [`SerialState`]). Little endian. The checksum tells corruption; the tag tells whether this
/// process wrote the bytes.
fn serialize_state(s: &SavedState) -> Result<Vec<u8>, String> {
    use bincode::Options;
    let payload = bincode_opts(u64::MAX)
        .serialize(&SerialState {
            clock: s.clock,
            values: s.values.clone(),
            model: s.model.serialize()?,
        })
        .map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&SERIAL_VERSION.to_le_bytes());
    out.extend_from_slice(&(s.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(s.guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&checksum(&payload).to_le_bytes());
    out.extend_from_slice(&state_mac::tag(s.guid.as_bytes(), &payload));
    out.extend_from_slice(&payload);
    Ok(out)
}

/// A decoded state, and the note of [`Model::adopt_foreign`] if it came from elsewhere and its
/// continuation is not bit-identical.
fn deserialize_state(
    inst: &Instance,
    bytes: &[u8],
) -> Result<(SavedState, Option<String>), String> {
    use bincode::Options;
    let mut rest = bytes;
    let mut take = |n: usize, what: &str| -> Result<&[u8], String> {
        if rest.len() < n {
            return Err(format!(
                "truncated ({} bytes) while reading the {what}",
                bytes.len()
            ));
        }
        let (a, b) = rest.split_at(n);
        rest = b;
        Ok(a)
    };
    if take(8, "magic")? != SERIAL_MAGIC {
        return Err("not a serialized FMU state of this FMU family (bad magic)".into());
    }
    let version = u32::from_le_bytes(take(4, "version")?.try_into().unwrap());
    if version != SERIAL_VERSION {
        return Err(format!(
            "format version {version}, expected {SERIAL_VERSION}"
        ));
    }
    let glen = u32::from_le_bytes(take(4, "GUID length")?.try_into().unwrap()) as usize;
    let guid = take(glen, "GUID")?;
    if guid != inst.spec.guid.as_bytes() {
        return Err(format!(
            "state of another model (GUID {}), this is {} {}",
            String::from_utf8_lossy(guid),
            inst.spec.model_identifier,
            inst.spec.guid
        ));
    }
    let plen = u64::from_le_bytes(take(8, "payload length")?.try_into().unwrap());
    let sum = u64::from_le_bytes(take(8, "checksum")?.try_into().unwrap());
    let tag = take(state_mac::TAG_LEN, "provenance tag")?;
    if plen != rest.len() as u64 {
        return Err(format!(
            "payload length {plen} but {} bytes follow (truncated?)",
            rest.len()
        ));
    }
    let payload = rest;
    if checksum(payload) != sum {
        return Err("checksum mismatch (corrupted)".into());
    }
    let s: SerialState = bincode_opts(payload.len() as u64)
        .deserialize(payload)
        .map_err(|e| e.to_string())?;
    let spec = inst.spec;
    let counts = [
        (s.values.reals.len(), spec.count(VarType::Real)),
        (s.values.integers.len(), spec.count(VarType::Integer)),
        (s.values.booleans.len(), spec.count(VarType::Boolean)),
        (s.values.strings.len(), spec.count(VarType::String)),
    ];
    if counts.iter().any(|(a, b)| a != b) {
        return Err("value counts do not match the model".into());
    }
    // fmi2GetFMUstate is refused in state fatal and all clock times are finite, so a state
    // claiming otherwise is forged or corrupted; restoring it would lock the instance in
    // fatal (found by fuzzing: tests/tests/runtime_forged_state.rs).
    let c = &s.clock;
    if c.state == MachineState::Fatal {
        return Err("the state claims machine state fatal (never saved)".into());
    }
    if !(c.time.is_finite()
        && c.start_time.is_finite()
        && c.last_successful_time.is_finite()
        && c.stop_time.is_none_or(f64::is_finite))
    {
        return Err("the state holds a non-finite time".into());
    }
    let trusted = state_mac::verify(guid, payload, tag);
    // The model-side decoding reads untrusted bytes: a panic there rejects the state instead of
    // making the instance fatal (nothing of the instance has been touched yet).
    let decoded = catch_unwind(AssertUnwindSafe(|| {
        let mut model = inst.model.deserialize(&s.model)?;
        model
            .check_restored(&s.values)
            .map_err(|e| format!("inconsistent state: {e}"))?;
        let note = if trusted {
            None
        } else {
            model.adopt_foreign(&s.values).map_err(|e| {
                format!("state from elsewhere (not written by this process) not adoptable: {e}")
            })?
        };
        Ok::<_, String>((model, note))
    }));
    let (model, note) = decoded.map_err(|p| {
        format!(
            "state rejected, checking it panicked: {}",
            panic_message(&*p)
        )
    })??;
    let saved = SavedState {
        magic: STATE_MAGIC,
        guid: spec.guid.as_str(),
        clock: s.clock,
        values: s.values,
        model,
    };
    Ok((saved, note))
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `size` NULL (error) or writable.
pub unsafe fn serialized_fmu_state_size(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> RawStatus {
    with_instance(c, "fmi2SerializedFMUstateSize", |inst| {
        const CALL: &str = "fmi2SerializedFMUstateSize";
        inst.require(CALL, ALL_BUT_FATAL)?;
        if size.is_null() {
            return Err(inst.fail(&format!("{CALL}: size is NULL")));
        }
        let s = saved_state(inst, CALL, state)?;
        match serialize_state(s) {
            Ok(b) => {
                *size = b.len();
                Ok(Fmi2Status::Ok)
            }
            Err(e) => Err(inst.fail(&format!("{CALL}: {e}"))),
        }
    })
}

/// `fmi2SerializeFMUstate`: `size` must be the value from `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `bytes` NULL (error) or `size` writable bytes.
pub unsafe fn serialize_fmu_state(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> RawStatus {
    with_instance(c, "fmi2SerializeFMUstate", |inst| {
        const CALL: &str = "fmi2SerializeFMUstate";
        inst.require(CALL, ALL_BUT_FATAL)?;
        if bytes.is_null() {
            return Err(inst.fail(&format!("{CALL}: serializedState is NULL")));
        }
        let s = saved_state(inst, CALL, state)?;
        match serialize_state(s) {
            Ok(b) if b.len() == size => {
                std::ptr::copy_nonoverlapping(b.as_ptr(), bytes as *mut u8, size);
                Ok(Fmi2Status::Ok)
            }
            Ok(b) => Err(inst.fail(&format!(
                "{CALL}: size {size} given, the state needs {} bytes",
                b.len()
            ))),
            Err(e) => Err(inst.fail(&format!("{CALL}: {e}"))),
        }
    })
}

/// `fmi2DeSerializeFMUstate`: rejects foreign, truncated or corrupted buffers.
///
/// # Safety
/// `bytes` NULL (error) or `size` readable bytes; `state` NULL (error) or writable.
pub unsafe fn de_serialize_fmu_state(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> RawStatus {
    with_instance(c, "fmi2DeSerializeFMUstate", |inst| {
        const CALL: &str = "fmi2DeSerializeFMUstate";
        inst.require(CALL, ALL_BUT_FATAL)?;
        if state.is_null() {
            return Err(inst.fail(&format!("{CALL}: FMUstate pointer is NULL")));
        }
        check_array(inst, CALL, "serializedState", bytes, size)?;
        let buf = slice(bytes as *const u8, size);
        let s = match deserialize_state(inst, buf) {
            Ok((s, None)) => s,
            Ok((s, Some(note))) => {
                inst.log.warning(&format!("{CALL}: {note}"));
                s
            }
            Err(e) => return Err(inst.fail(&format!("{CALL}: {e}"))),
        };
        if (*state).is_null() {
            *state = Box::into_raw(Box::new(s)) as Fmi2FmuState;
        } else {
            let old = saved_state(inst, CALL, *state)?;
            *old = s;
        }
        Ok(inst.ok())
    })
}

/// Stamps the 34 FMI 2.0 Co-Simulation functions and `gosFmuModelDescription` into the
/// invoking cdylib for the given model types. Invoke once, at the crate root:
///
/// ```ignore
/// fmi2::export_fmus!(Homeokinesis1, Homeokinesis15);
/// ```
///
/// `fmi2Instantiate` dispatches on the GUID. `gosFmuModelDescription(i)` returns the
/// modelDescription.xml of the i-th model (NUL-terminated, static), NULL past the end.
#[macro_export]
macro_rules! export_fmus {
    ($($m:ty),+ $(,)?) => {
        #[doc(hidden)]
        static __GOS_FMI2_MODELS: &[$crate::export::ModelEntry] = &[$($crate::export::ModelEntry::of::<$m>()),+];
        #[doc(hidden)]
        static __GOS_FMI2_XML: ::std::sync::OnceLock<::std::vec::Vec<::std::ffi::CString>> = ::std::sync::OnceLock::new();

        /// The modelDescription.xml of the `index`-th model of this binary, NULL past the end.
        #[unsafe(no_mangle)]
        pub extern "C" fn gosFmuModelDescription(index: usize) -> *const ::std::ffi::c_char {
            $crate::export::model_description(__GOS_FMI2_MODELS, &__GOS_FMI2_XML, index)
        }
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::export::get_types_platform()
        }
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::export::get_version()
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::abi::Fmi2Component,
            on: $crate::abi::Fmi2Boolean,
            n: usize,
            cats: *const $crate::abi::Fmi2String,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_debug_logging(c, on, n, cats)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Instantiate(
            name: $crate::abi::Fmi2String,
            ty: $crate::abi::Fmi2Type,
            guid: $crate::abi::Fmi2String,
            resources: $crate::abi::Fmi2String,
            functions: *const $crate::abi::Fmi2CallbackFunctions,
            visible: $crate::abi::Fmi2Boolean,
            logging_on: $crate::abi::Fmi2Boolean,
        ) -> $crate::abi::Fmi2Component {
            $crate::export::instantiate(__GOS_FMI2_MODELS, name, ty, guid, resources, functions, visible, logging_on)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::abi::Fmi2Component) {
            $crate::export::free_instance(c)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::abi::Fmi2Component,
            tol_defined: $crate::abi::Fmi2Boolean,
            tol: $crate::abi::Fmi2Real,
            start: $crate::abi::Fmi2Real,
            stop_defined: $crate::abi::Fmi2Boolean,
            stop: $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::setup_experiment(c, tol_defined, tol, start, stop_defined, stop)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: $crate::abi::Fmi2Component) -> $crate::abi::RawStatus {
            $crate::export::enter_initialization_mode(c)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: $crate::abi::Fmi2Component) -> $crate::abi::RawStatus {
            $crate::export::exit_initialization_mode(c)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Terminate(c: $crate::abi::Fmi2Component) -> $crate::abi::RawStatus {
            $crate::export::terminate(c)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Reset(c: $crate::abi::Fmi2Component) -> $crate::abi::RawStatus {
            $crate::export::reset(c)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *mut $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_real(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *mut $crate::abi::Fmi2Integer,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_integer(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *mut $crate::abi::Fmi2Boolean,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_boolean(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *mut $crate::abi::Fmi2String,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_string(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *const $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_real(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *const $crate::abi::Fmi2Integer,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_integer(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *const $crate::abi::Fmi2Boolean,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_boolean(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::abi::Fmi2Component,
            vr: *const $crate::abi::Fmi2ValueReference,
            n: usize,
            v: *const $crate::abi::Fmi2String,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_string(c, vr, n, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::abi::Fmi2Component,
            s: *mut $crate::abi::Fmi2FmuState,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_fmu_state(c, s)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::abi::Fmi2Component,
            s: $crate::abi::Fmi2FmuState,
        ) -> $crate::abi::RawStatus {
            $crate::export::set_fmu_state(c, s)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::abi::Fmi2Component,
            s: *mut $crate::abi::Fmi2FmuState,
        ) -> $crate::abi::RawStatus {
            $crate::export::free_fmu_state(c, s)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::abi::Fmi2Component,
            s: $crate::abi::Fmi2FmuState,
            size: *mut usize,
        ) -> $crate::abi::RawStatus {
            $crate::export::serialized_fmu_state_size(c, s, size)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::abi::Fmi2Component,
            s: $crate::abi::Fmi2FmuState,
            bytes: *mut $crate::abi::Fmi2Byte,
            size: usize,
        ) -> $crate::abi::RawStatus {
            $crate::export::serialize_fmu_state(c, s, bytes, size)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::abi::Fmi2Component,
            bytes: *const $crate::abi::Fmi2Byte,
            size: usize,
            s: *mut $crate::abi::Fmi2FmuState,
        ) -> $crate::abi::RawStatus {
            $crate::export::de_serialize_fmu_state(c, bytes, size, s)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::abi::Fmi2Component,
            _unknown: *const $crate::abi::Fmi2ValueReference,
            _n_unknown: usize,
            _known: *const $crate::abi::Fmi2ValueReference,
            _n_known: usize,
            _dv_known: *const $crate::abi::Fmi2Real,
            _dv_unknown: *mut $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"")
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::abi::Fmi2Component,
            _vr: *const $crate::abi::Fmi2ValueReference,
            _n: usize,
            _order: *const $crate::abi::Fmi2Integer,
            _v: *const $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"")
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::abi::Fmi2Component,
            _vr: *const $crate::abi::Fmi2ValueReference,
            _n: usize,
            _order: *const $crate::abi::Fmi2Integer,
            _v: *mut $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"")
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::abi::Fmi2Component,
            t: $crate::abi::Fmi2Real,
            h: $crate::abi::Fmi2Real,
            no_set_prior: $crate::abi::Fmi2Boolean,
        ) -> $crate::abi::RawStatus {
            $crate::export::do_step(c, t, h, no_set_prior)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2CancelStep(c: $crate::abi::Fmi2Component) -> $crate::abi::RawStatus {
            $crate::export::unsupported(c, "fmi2CancelStep", "fmi2DoStep is synchronous (canRunAsynchronuously=\"false\")")
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::abi::Fmi2Component,
            kind: $crate::abi::Fmi2StatusKind,
            v: *mut $crate::abi::RawStatus,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_status(c, kind, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::abi::Fmi2Component,
            kind: $crate::abi::Fmi2StatusKind,
            v: *mut $crate::abi::Fmi2Real,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_real_status(c, kind, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::abi::Fmi2Component,
            kind: $crate::abi::Fmi2StatusKind,
            v: *mut $crate::abi::Fmi2Integer,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_integer_status(c, kind, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::abi::Fmi2Component,
            kind: $crate::abi::Fmi2StatusKind,
            v: *mut $crate::abi::Fmi2Boolean,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_boolean_status(c, kind, v)
        }
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::abi::Fmi2Component,
            kind: $crate::abi::Fmi2StatusKind,
            v: *mut $crate::abi::Fmi2String,
        ) -> $crate::abi::RawStatus {
            $crate::export::get_string_status(c, kind, v)
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris() {
        let p = |s: &str| resource_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(
            p("file:///tmp/a%20b/resources").as_deref(),
            Some("/tmp/a b/resources")
        );
        assert_eq!(p("file:/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(p("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(
            p("file:///tmp/100%"),
            Some("/tmp/100%".into()),
            "a stray % is kept"
        );
        assert_eq!(p("file:///tmp/%e2%82%ac").as_deref(), Some("/tmp/€"));
        assert_eq!(p("file://server/share"), None);
        assert_eq!(p("http://x/y"), None);
        assert_eq!(p("relative/path"), None);
        assert_eq!(p(""), None);
    }

    #[test]
    fn checksum_sees_every_byte() {
        let a = checksum(b"hello world");
        for i in 0..11 {
            let mut b = *b"hello world";
            b[i] ^= 1;
            assert_ne!(checksum(&b), a);
        }
    }
}
