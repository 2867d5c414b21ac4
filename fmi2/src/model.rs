//! What a model implements: a variable table ([`ModelSpec`]) and the [`Model`] trait.
//!
//! The export layer (`crate::export`) owns everything FMI: the C functions, the state machine,
//! get/set with type and range checks, start values, FMU states. A model only sees typed
//! handles into a [`Values`] store and three hooks.

use crate::spec::{
    strict_bounds_text, Causality, DefaultExperiment, Initial, ModelSpec, Value, VarType,
    Variability, Variable,
};
use serde::{de::DeserializeOwned, Deserialize, Serialize};

/// Handle of a Real variable (its value reference).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RealVar(pub u32);
/// Handle of an Integer variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct IntVar(pub u32);
/// Handle of a Boolean variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct BoolVar(pub u32);
/// Handle of a String variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct StrVar(pub u32);

/// The value store of one instance: one vector per base type, indexed by value reference.
/// The export layer fills it with start values and with what the master sets; the model
/// reads parameters and inputs from it and writes its outputs and locals into it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Vec<String>,
}

impl Values {
    #[inline]
    pub fn real(&self, v: RealVar) -> f64 {
        self.reals[v.0 as usize]
    }
    #[inline]
    pub fn set_real(&mut self, v: RealVar, x: f64) {
        self.reals[v.0 as usize] = x;
    }
    #[inline]
    pub fn int(&self, v: IntVar) -> i32 {
        self.integers[v.0 as usize]
    }
    #[inline]
    pub fn set_int(&mut self, v: IntVar, x: i32) {
        self.integers[v.0 as usize] = x;
    }
    #[inline]
    pub fn bool(&self, v: BoolVar) -> bool {
        self.booleans[v.0 as usize]
    }
    #[inline]
    pub fn set_bool(&mut self, v: BoolVar, x: bool) {
        self.booleans[v.0 as usize] = x;
    }
    #[inline]
    pub fn str(&self, v: StrVar) -> &str {
        &self.strings[v.0 as usize]
    }
    pub fn set_str(&mut self, v: StrVar, x: &str) {
        x.clone_into(&mut self.strings[v.0 as usize]);
    }

    /// The store filled with the start values of `spec` (0, false, "" where none is given).
    pub fn from_spec(spec: &ModelSpec) -> Values {
        let mut v = Values::default();
        for var in &spec.variables {
            match (var.ty, &var.start) {
                (VarType::Real, Some(Value::Real(x))) => v.reals.push(*x),
                (VarType::Real, _) => v.reals.push(0.0),
                // Declared by `int_start(i32)`: always in range.
                (VarType::Integer, Some(Value::Integer(x))) => v
                    .integers
                    .push(i32::try_from(*x).expect("an Integer start is an i32")),
                (VarType::Integer, _) => v.integers.push(0),
                (VarType::Boolean, Some(Value::Boolean(x))) => v.booleans.push(*x),
                (VarType::Boolean, _) => v.booleans.push(false),
                (VarType::String, Some(Value::String(x))) => v.strings.push(x.clone()),
                (VarType::String, _) => v.strings.push(String::new()),
            }
        }
        v
    }
}

/// Status a model hook may return besides success.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    /// `fmi2Discard`: the step was not done, the instance stays usable.
    Discard,
    /// `fmi2Error`: the instance goes to the error state.
    Error,
    /// `fmi2Fatal`: all instances of this model are unusable.
    Fatal,
    /// `fmi2Discard` with `fmi2GetBooleanStatus(fmi2Terminated)` true: the model ends the
    /// simulation at the start of the step (FMI 2.0, 4.2.3); the master should stop there.
    Terminate,
}

/// An error from a model hook: its severity and the message that is logged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelError {
    pub severity: Severity,
    pub message: String,
}

impl ModelError {
    pub fn error(message: impl Into<String>) -> Self {
        ModelError {
            severity: Severity::Error,
            message: message.into(),
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        ModelError {
            severity: Severity::Discard,
            message: message.into(),
        }
    }
    pub fn fatal(message: impl Into<String>) -> Self {
        ModelError {
            severity: Severity::Fatal,
            message: message.into(),
        }
    }
    /// From `do_step`: the model wants the simulation to end (see [`Severity::Terminate`]).
    pub fn terminate(message: impl Into<String>) -> Self {
        ModelError {
            severity: Severity::Terminate,
            message: message.into(),
        }
    }
}

impl From<String> for ModelError {
    fn from(message: String) -> Self {
        ModelError::error(message)
    }
}

impl From<&str> for ModelError {
    fn from(message: &str) -> Self {
        ModelError::error(message)
    }
}

/// Log sink handed to the hooks; implemented by the export layer over the master's logger.
pub trait Log {
    /// A message in a named category (`logAll`, `logEvents`, ... or a model category); shown
    /// only if the master enabled that category with `fmi2SetDebugLogging`.
    fn log(&self, category: &str, message: &str);
    /// A warning (`fmi2Warning`, category `logStatusWarning`), always forwarded.
    fn warning(&self, message: &str);
    /// The master's callbacks as given to `fmi2Instantiate` (test FMUs use them to call the
    /// logger the wrong way on purpose). Default: none.
    fn callbacks(&self) -> Option<crate::abi::Fmi2CallbackFunctions> {
        None
    }
}

/// What the export layer tells a model about its instance.
pub struct Context<'a> {
    pub instance_name: &'a str,
    /// Local path of the unzipped FMU's `resources` folder, if the master gave one.
    pub resource_dir: Option<&'a std::path::Path>,
    pub log: &'a dyn Log,
}

/// One FMU model. Cloning or serializing the model together with its [`Values`] is the FMU
/// state (`fmi2GetFMUstate`, `fmi2SerializeFMUstate`): a clone must continue bit-identically.
pub trait Model: Sized + Send + Clone + Serialize + DeserializeOwned + 'static {
    /// The model description; built once (e.g. in a `OnceLock`), identical on every call.
    fn spec() -> &'static ModelSpec;

    /// A new instance at `fmi2Instantiate`. `values` holds the start values.
    fn instantiate(values: &Values, ctx: &Context) -> Result<Self, ModelError>;

    /// At `fmi2ExitInitializationMode`, after the master set parameters and inputs: check
    /// parameters (reject bad ones here, before the first step), set up, write the outputs
    /// at the start time into `values`. Also run on a copy of the model and the values when
    /// a master reads outputs in Initialization Mode (only outputs and calculated parameters
    /// are taken from that run), so it must depend on nothing but `self` and `values`.
    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;

    /// One communication step from `t` to `t + h`: read inputs and tunable parameters from
    /// `values`, advance, write outputs and locals at `t + h`. The export layer has already
    /// checked `h > 0`, the communication point and that no Real input is NaN or infinite.
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;

    /// Optional hook, called by the export layer after the state-machine and argument checks
    /// of `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode` (before `initialize`),
    /// `fmi2DoStep` (before `do_step`) and every `fmi2Get*`/`fmi2Set*` (before values are read
    /// or written), with the FMI function name (e.g. `"fmi2GetReal"`) and the instance time.
    /// An error aborts the call with its severity; a `ctx.log.warning` makes it return
    /// `fmi2Warning`. Default: nothing (the test FMUs use it for fault injection).
    fn on_call(
        &mut self,
        call: &str,
        time: f64,
        values: &Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        let _ = (call, time, values, ctx);
        Ok(())
    }

    /// Optional hook at `fmi2SetupExperiment`: the relative tolerance the master asked for
    /// (`None` if `toleranceDefined` is false). Default: ignored (no inner solver).
    fn setup_experiment(&mut self, tolerance: Option<f64>) {
        let _ = tolerance;
    }

    /// Optional hook at `fmi2DoStep`, just before `do_step`: the master's
    /// `noSetFMUStatePriorToCurrentPoint` (true: no earlier state will be restored, the step
    /// may be committed). Default: ignored (our models never keep a step uncommitted).
    fn step_commit(&mut self, no_set_prior: bool) {
        let _ = no_set_prior;
    }

    /// Optional hook, called after `fmi2DeSerializeFMUstate` decoded a state (header and
    /// checksum already verified): reject a state whose invariants do not hold (sizes,
    /// parameter ranges), so that a forged or foreign state is an `fmi2Error` and not a hang
    /// or crash in the next step. Default: accept.
    fn check_restored(&self, values: &Values) -> Result<(), String> {
        let _ = values;
        Ok(())
    }

    /// Optional hook, called after `check_restored` for a decoded state that this process did
    /// not serialize (its provenance tag does not verify: another process, a file, or edited
    /// bytes). A model whose state holds data that cannot be validated (a physics engine's
    /// internal indices) rebuilds that data here from validated quantities. Returns a note if
    /// the continuation is then not bit-identical to the original's: it is logged as a warning
    /// and `fmi2DeSerializeFMUstate` returns `fmi2Warning`. Default: nothing to rebuild (the
    /// state is plain data that `check_restored` fully checks).
    fn adopt_foreign(&mut self, values: &Values) -> Result<Option<String>, String> {
        let _ = values;
        Ok(None)
    }
}

/// Builds a [`ModelSpec`], assigning value references per base type in declaration order.
pub struct SpecBuilder {
    spec: ModelSpec,
}

/// A variable being declared; finish it with `.real()`, `.int()`, `.bool()` or `.str()` on
/// the matching declaration (the type is fixed when it is created).
pub struct VarDecl<'b> {
    builder: &'b mut SpecBuilder,
    var: Variable,
}

impl SpecBuilder {
    pub fn new(model_identifier: &str, description: &str) -> Self {
        SpecBuilder {
            spec: ModelSpec {
                model_name: model_identifier.to_string(),
                model_identifier: model_identifier.to_string(),
                description: description.to_string(),
                variables: Vec::new(),
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 10.0,
                    step_size: 0.1,
                    tolerance: None,
                },
                log_categories: Vec::new(),
                once_per_process: false,
                guid: String::new(),
                xml: String::new(),
                fmi3: Default::default(),
            },
        }
    }

    pub fn default_experiment(
        &mut self,
        start_time: f64,
        stop_time: f64,
        step_size: f64,
    ) -> &mut Self {
        self.spec.default_experiment = DefaultExperiment {
            start_time,
            stop_time,
            step_size,
            tolerance: self.spec.default_experiment.tolerance,
        };
        self
    }

    /// The `tolerance` attribute of `DefaultExperiment`.
    pub fn default_tolerance(&mut self, tolerance: f64) -> &mut Self {
        self.spec.default_experiment.tolerance = Some(tolerance);
        self
    }

    /// Declares `canBeInstantiatedOnlyOncePerProcess="true"` (FMI 2.0, 4.3.1), for models
    /// that keep process-wide state.
    pub fn once_per_process(&mut self) -> &mut Self {
        self.spec.once_per_process = true;
        self
    }

    pub fn log_category(&mut self, name: &str, description: &str) -> &mut Self {
        self.spec
            .log_categories
            .push((name.to_string(), description.to_string()));
        self
    }

    fn decl(
        &mut self,
        name: &str,
        ty: VarType,
        causality: Causality,
        description: &str,
    ) -> VarDecl<'_> {
        assert!(
            self.spec.by_name(name).is_none(),
            "variable {name} declared twice"
        );
        let vr = self.spec.count(ty) as u32;
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::CalculatedParameter => (Variability::Fixed, Some(Initial::Calculated)),
            Causality::Input => (
                if ty == VarType::Real {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                },
                None,
            ),
            Causality::Output | Causality::Local => (
                if ty == VarType::Real {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                },
                Some(Initial::Exact),
            ),
            Causality::Independent => (Variability::Continuous, None),
        };
        VarDecl {
            builder: self,
            var: Variable {
                name: name.to_string(),
                description: description.to_string(),
                ty,
                vr,
                causality,
                variability,
                initial,
                start: None,
                min: None,
                max: None,
                min_exclusive: false,
                max_exclusive: false,
                unit: None,
                initial_dependencies: None,
                allowed: None,
            },
        }
    }

    /// Declares a Real variable. Parameters default to fixed, exact; inputs to continuous;
    /// outputs and locals to continuous, exact with start 0 unless changed.
    pub fn real(&mut self, name: &str, causality: Causality, description: &str) -> VarDecl<'_> {
        self.decl(name, VarType::Real, causality, description)
    }
    pub fn integer(&mut self, name: &str, causality: Causality, description: &str) -> VarDecl<'_> {
        self.decl(name, VarType::Integer, causality, description)
    }
    pub fn boolean(&mut self, name: &str, causality: Causality, description: &str) -> VarDecl<'_> {
        self.decl(name, VarType::Boolean, causality, description)
    }
    pub fn string(&mut self, name: &str, causality: Causality, description: &str) -> VarDecl<'_> {
        self.decl(name, VarType::String, causality, description)
    }

    /// Computes the XML and the GUID. Panics on an inconsistent table (a programming error).
    pub fn finish(self) -> ModelSpec {
        crate::xml::finish_spec(self.spec)
    }
}

impl<'b> VarDecl<'b> {
    pub fn start(mut self, v: Value) -> Self {
        self.var.start = Some(v);
        self
    }
    pub fn variability(mut self, v: Variability) -> Self {
        self.var.variability = v;
        self
    }
    /// Tunable parameter: may be set between steps.
    pub fn tunable(self) -> Self {
        self.variability(Variability::Tunable)
    }
    pub fn initial(mut self, i: Option<Initial>) -> Self {
        self.var.initial = i;
        self
    }
    /// Output computed at initialization (no start value, `initial="calculated"`).
    pub fn calculated(mut self) -> Self {
        self.var.initial = Some(Initial::Calculated);
        self.var.start = None;
        self
    }
    /// Like [`VarDecl::calculated`], from the named knowns only (its `InitialUnknowns`
    /// dependencies; names of variables declared before or after it).
    pub fn calculated_from<S: AsRef<str>>(self, knowns: &[S]) -> Self {
        let mut d = self.calculated();
        d.var.initial_dependencies = Some(knowns.iter().map(|s| s.as_ref().to_string()).collect());
        d
    }
    /// Inclusive lower bound: `x >= m`.
    pub fn min(mut self, m: f64) -> Self {
        self.var.min = Some(m);
        self.var.min_exclusive = false;
        self
    }
    /// Inclusive upper bound: `x <= m`.
    pub fn max(mut self, m: f64) -> Self {
        self.var.max = Some(m);
        self.var.max_exclusive = false;
        self
    }
    /// Strict lower bound: `x > m` (the XML's `min` is `m`; the description says `> m`).
    pub fn gt(mut self, m: f64) -> Self {
        self.var.min = Some(m);
        self.var.min_exclusive = true;
        self
    }
    /// Strict upper bound: `x < m` (the XML's `max` is `m`; the description says `< m`).
    pub fn lt(mut self, m: f64) -> Self {
        self.var.max = Some(m);
        self.var.max_exclusive = true;
        self
    }
    pub fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    pub fn unit(mut self, u: &str) -> Self {
        self.var.unit = Some(u.to_string());
        self
    }
    /// The only values a String variable may take (see [`Variable::allowed`]).
    pub fn allowed<S: AsRef<str>>(mut self, values: &[S]) -> Self {
        self.var.allowed = Some(values.iter().map(|s| s.as_ref().to_string()).collect());
        self
    }

    fn push(mut self, default: Value) -> u32 {
        let v = &mut self.var;
        let strict = strict_bounds_text(v.min, v.max, v.min_exclusive, v.max_exclusive);
        if !strict.is_empty() {
            if !v.description.is_empty() {
                v.description.push(' ');
            }
            v.description.push_str(&strict);
        }
        if self.var.start.is_none()
            && self.var.initial != Some(Initial::Calculated)
            && self.var.causality != Causality::Independent
        {
            self.var.start = Some(default);
        }
        // The standard's tables (fmi2_abi), so that no model declares what validate refuses.
        let (c, v) = (self.var.causality, self.var.variability);
        assert!(
            c.allows(v),
            "{}: causality {} with variability {} (FMI 2.0 section 2.2.7)",
            self.var.name,
            c.name(),
            v.name()
        );
        let (allowed, _) = c.initial_case(v);
        assert!(
            self.var.initial.is_none_or(|i| allowed.contains(&i)),
            "{}: initial {:?} is not allowed for causality {} with variability {} (FMI 2.0 section 2.2.7)",
            self.var.name,
            self.var.initial.map(|i| i.name()),
            c.name(),
            v.name()
        );
        let vr = self.var.vr;
        self.builder.spec.variables.push(self.var);
        vr
    }

    /// Ends a Real declaration; the start defaults to 0.
    pub fn real(self) -> RealVar {
        assert_eq!(self.var.ty, VarType::Real, "{} is not Real", self.var.name);
        RealVar(self.push(Value::Real(0.0)))
    }
    pub fn real_start(self, x: f64) -> RealVar {
        self.start(Value::Real(x)).real()
    }
    pub fn int(self) -> IntVar {
        assert_eq!(
            self.var.ty,
            VarType::Integer,
            "{} is not Integer",
            self.var.name
        );
        IntVar(self.push(Value::Integer(0)))
    }
    pub fn int_start(self, x: i32) -> IntVar {
        self.start(Value::Integer(x.into())).int()
    }
    pub fn bool(self) -> BoolVar {
        assert_eq!(
            self.var.ty,
            VarType::Boolean,
            "{} is not Boolean",
            self.var.name
        );
        BoolVar(self.push(Value::Boolean(false)))
    }
    pub fn bool_start(self, x: bool) -> BoolVar {
        self.start(Value::Boolean(x)).bool()
    }
    pub fn str(self) -> StrVar {
        assert_eq!(
            self.var.ty,
            VarType::String,
            "{} is not String",
            self.var.name
        );
        StrVar(self.push(Value::String(String::new())))
    }
    pub fn str_start(self, x: &str) -> StrVar {
        self.start(Value::String(x.to_string())).str()
    }
}

/// Names of an indexed array of variables with 1-based indices: `x[1]`, `x[2]`, ...
pub fn indexed(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}
