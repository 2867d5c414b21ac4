//! A co-simulation system: instances of FMUs, connections, a fixed-step master algorithm,
//! result recording and snapshots.
//!
//! Build one with [`SystemBuilder`] (in code, from an SSD via [`crate::ssp`], or around a single
//! FMU). [`SystemBuilder::build`] instantiates and initializes every instance, so a [`System`]
//! is always at a communication point and ready to step.
//!
//! Hot loop: every value crossing a connection lives in flat per-type buffers; each instance
//! has precomputed value-reference arrays, so one macro step makes at most one
//! `fmi2Get*`/`fmi2Set*` call per instance, direction and base type, without allocating,
//! hashing or locking (String connections are the exception: they copy strings).

use crate::error::{Error, Result};
use crate::import::model_description::{
    causality_name, parse_value, type_name, Causality, ScalarVariable, Value, VarType, Variability,
};
use crate::import::{Fmu, FmuState, Instance, LogLevel};
use crate::results::Recorder;
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// The master algorithm of a macro step.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum Algorithm {
    /// All instances read their inputs from the outputs at `t`, then all step.
    #[default]
    Jacobi,
    /// Instances step one after the other (in the system's order), each reading the latest
    /// outputs of the ones before it.
    GaussSeidel,
}

impl std::str::FromStr for Algorithm {
    type Err = Error;
    fn from_str(s: &str) -> Result<Algorithm> {
        match s {
            "jacobi" => Ok(Algorithm::Jacobi),
            "gauss-seidel" | "gaussseidel" | "gauss_seidel" => Ok(Algorithm::GaussSeidel),
            _ => Err(Error::system(format!(
                "unknown algorithm \"{s}\" (jacobi or gauss-seidel)"
            ))),
        }
    }
}

/// Which variables are recorded.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub enum RecordSelection {
    /// Every output of every instance (the default).
    #[default]
    Outputs,
    /// Every Real, Integer and Boolean variable.
    All,
    /// Nothing (only the time column).
    None,
    /// These variables (`component.variable`, or `variable` for a single FMU).
    Names(Vec<String>),
}

impl RecordSelection {
    /// Parses `all`, `none`, `outputs` or a comma-separated list of names.
    pub fn parse(s: &str) -> RecordSelection {
        match s.trim() {
            "all" => RecordSelection::All,
            "none" => RecordSelection::None,
            "outputs" => RecordSelection::Outputs,
            list => RecordSelection::Names(
                list.split(',')
                    .map(|n| n.trim().to_string())
                    .filter(|n| !n.is_empty())
                    .collect(),
            ),
        }
    }
}

/// A value transformation on a connection (SSP 1.0 ssc transformations, resolved to the FMI
/// base type the values cross as): the end input receives `f(start output)`.
#[derive(Clone, Debug, PartialEq)]
pub enum Transform {
    /// Real: `factor * x + offset` (ssc:LinearTransformation).
    Linear { factor: f64, offset: f64 },
    /// Integer (also Enumeration values): the target of the entry whose source is `x`
    /// (ssc:IntegerMappingTransformation, ssc:EnumerationMappingTransformation).
    IntegerMap(Vec<(i32, i32)>),
    /// Boolean: the target of the entry whose source is `x` (ssc:BooleanMappingTransformation).
    BooleanMap(Vec<(bool, bool)>),
}

impl Transform {
    /// The base type the transformation applies to.
    pub fn ty(&self) -> VarType {
        match self {
            Transform::Linear { .. } => VarType::Real,
            Transform::IntegerMap(_) => VarType::Integer,
            Transform::BooleanMap(_) => VarType::Boolean,
        }
    }

    #[inline]
    fn map_int(&self, x: i32) -> Option<i32> {
        match self {
            Transform::IntegerMap(m) => m.iter().find(|e| e.0 == x).map(|e| e.1),
            _ => None,
        }
    }

    #[inline]
    fn map_bool(&self, x: bool) -> Option<bool> {
        match self {
            Transform::BooleanMap(m) => m.iter().find(|e| e.0 == x).map(|e| e.1),
            _ => None,
        }
    }
}

/// A variable's value given as text (e.g. `--start-value`), parsed once its type is known.
#[derive(Clone, Debug)]
enum Setting {
    Typed(Value),
    Text(String),
}

/// Describes a system and builds it.
#[derive(Clone, Debug)]
pub struct SystemBuilder {
    components: Vec<(String, Arc<Fmu>)>,
    connections: Vec<(String, String, String, String, Option<Transform>)>,
    settings: Vec<(String, String, Setting)>,
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step_size: Option<f64>,
    algorithm: Algorithm,
    order: Option<Vec<String>>,
    record: RecordSelection,
    log_level: LogLevel,
    single: bool,
    define_stop_time: bool,
    tolerance: Option<f64>,
}

impl Default for SystemBuilder {
    fn default() -> Self {
        SystemBuilder::new()
    }
}

impl SystemBuilder {
    /// An empty system.
    pub fn new() -> SystemBuilder {
        SystemBuilder {
            components: Vec::new(),
            connections: Vec::new(),
            settings: Vec::new(),
            start_time: None,
            stop_time: None,
            step_size: None,
            algorithm: Algorithm::Jacobi,
            order: None,
            record: RecordSelection::Outputs,
            log_level: LogLevel::Normal,
            single: false,
            define_stop_time: false,
            tolerance: None,
        }
    }

    /// A system of one FMU. Its variables are named without a component prefix, and the
    /// start, stop and step size default to the FMU's `DefaultExperiment`.
    pub fn single_fmu(fmu: Arc<Fmu>) -> SystemBuilder {
        let mut b = SystemBuilder::new();
        let d = fmu.md.default_experiment;
        b.start_time = d.start_time;
        b.stop_time = d.stop_time;
        b.step_size = d.step_size;
        b.single = true;
        b.components.push((fmu.md.model_name.clone(), fmu));
        b
    }

    /// Adds an instance of `fmu` named `name`.
    pub fn component(&mut self, name: &str, fmu: Arc<Fmu>) -> &mut Self {
        self.components.push((name.to_string(), fmu));
        self
    }

    /// Connects output `start_var` of `start` to input `end_var` of `end`.
    pub fn connect(&mut self, start: &str, start_var: &str, end: &str, end_var: &str) -> &mut Self {
        self.connections.push((
            start.into(),
            start_var.into(),
            end.into(),
            end_var.into(),
            None,
        ));
        self
    }

    /// Like [`SystemBuilder::connect`], with the input receiving `transform(output)`.
    pub fn connect_with(
        &mut self,
        start: &str,
        start_var: &str,
        end: &str,
        end_var: &str,
        transform: Transform,
    ) -> &mut Self {
        self.connections.push((
            start.into(),
            start_var.into(),
            end.into(),
            end_var.into(),
            Some(transform),
        ));
        self
    }

    /// Sets a variable before initialization ends (parameters, start values). Later settings
    /// of the same variable win.
    pub fn set(&mut self, component: &str, var: &str, value: Value) -> &mut Self {
        self.settings
            .push((component.into(), var.into(), Setting::Typed(value)));
        self
    }

    /// Like [`SystemBuilder::set`] with `NAME=VALUE` text (`component.variable` in a system,
    /// `variable` for a single FMU); the value is parsed by the variable's type.
    pub fn set_text(&mut self, assignment: &str) -> Result<&mut Self> {
        let (name, value) = assignment.split_once('=').ok_or_else(|| {
            Error::system(format!("start value \"{assignment}\" is not NAME=VALUE"))
        })?;
        self.settings.push((
            String::new(),
            name.trim().into(),
            Setting::Text(value.trim().into()),
        ));
        Ok(self)
    }

    /// Start time (default: DefaultExperiment, else 0).
    pub fn start_time(&mut self, t: f64) -> &mut Self {
        self.start_time = Some(t);
        self
    }
    /// Stop time (default: DefaultExperiment, else start + 1).
    pub fn stop_time(&mut self, t: f64) -> &mut Self {
        self.stop_time = Some(t);
        self
    }
    /// Macro step size (default: DefaultExperiment, else (stop - start) / 500).
    pub fn step_size(&mut self, h: f64) -> &mut Self {
        self.step_size = Some(h);
        self
    }
    /// The master algorithm.
    pub fn algorithm(&mut self, a: Algorithm) -> &mut Self {
        self.algorithm = a;
        self
    }
    /// The Gauss–Seidel order (component names, each exactly once).
    pub fn order(&mut self, order: Vec<String>) -> &mut Self {
        self.order = Some(order);
        self
    }
    /// Recorded variables.
    pub fn record(&mut self, r: RecordSelection) -> &mut Self {
        self.record = r;
        self
    }
    /// Whether `fmi2SetupExperiment` announces the stop time (default false, so that a
    /// library user may run past it; FMUs may then reject steps beyond it).
    pub fn define_stop_time(&mut self, yes: bool) -> &mut Self {
        self.define_stop_time = yes;
        self
    }
    /// The relative tolerance every FMU gets in `fmi2SetupExperiment` (default: each FMU's
    /// DefaultExperiment tolerance, toleranceDefined false if it has none).
    pub fn tolerance(&mut self, tol: f64) -> &mut Self {
        self.tolerance = Some(tol);
        self
    }
    /// What FMU log messages are printed.
    pub fn log_level(&mut self, l: LogLevel) -> &mut Self {
        self.log_level = l;
        self
    }
    /// The configured start time, if any.
    pub fn get_start_time(&self) -> Option<f64> {
        self.start_time
    }
    /// The configured stop time, if any.
    pub fn get_stop_time(&self) -> Option<f64> {
        self.stop_time
    }
    /// The configured step size, if any.
    pub fn get_step_size(&self) -> Option<f64> {
        self.step_size
    }
    /// Names of the components in declaration order.
    pub fn component_names(&self) -> Vec<String> {
        self.components.iter().map(|(n, _)| n.clone()).collect()
    }

    fn find(&self, comp: &str, var: &str) -> Result<(usize, ScalarVariable)> {
        let c = self
            .components
            .iter()
            .position(|(n, _)| n == comp)
            .ok_or_else(|| {
                Error::system(format!("unknown component \"{comp}\" (in {comp}.{var})"))
            })?;
        let v = self.components[c]
            .1
            .md
            .variable(var)
            .cloned()
            .ok_or_else(|| {
                Error::system(format!(
                    "component {comp} (FMU {}) has no variable \"{var}\"",
                    self.components[c].1.md.model_name
                ))
            })?;
        Ok((c, v))
    }

    /// Splits `component.variable` (or takes `variable` of the single FMU).
    fn resolve(&self, name: &str) -> Result<(usize, ScalarVariable)> {
        if self.single {
            let (comp, fmu) = &self.components[0];
            return fmu
                .md
                .variable(name)
                .cloned()
                .map(|v| (0, v))
                .ok_or_else(|| Error::system(format!("FMU {comp} has no variable \"{name}\"")));
        }
        for (i, (comp, _)) in self.components.iter().enumerate() {
            if let Some(var) = name
                .strip_prefix(comp.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                return self.find(comp, var).map(|(_, v)| (i, v));
            }
        }
        Err(Error::system(format!(
            "\"{name}\" does not name a component's variable (component.variable; components: {})",
            self.component_names().join(", ")
        )))
    }

    /// The model-description entry of `component.variable` (or `variable` of the single FMU).
    pub fn variable(&self, name: &str) -> Result<ScalarVariable> {
        self.resolve(name).map(|(_, v)| v)
    }

    fn full_name(&self, c: usize, var: &str) -> String {
        if self.single {
            var.to_string()
        } else {
            format!("{}.{var}", self.components[c].0)
        }
    }

    /// Checks everything, instantiates and initializes all instances, and returns the system
    /// at its start time with outputs read and propagated once.
    pub fn build(&self) -> Result<System> {
        if self.components.is_empty() {
            return Err(Error::system("the system has no components"));
        }
        for (i, (a, _)) in self.components.iter().enumerate() {
            if a.is_empty() || self.components[..i].iter().any(|(b, _)| a == b) {
                return Err(Error::system(format!(
                    "component name \"{a}\" is empty or used twice"
                )));
            }
        }
        let start_time = self.start_time.unwrap_or(0.0);
        let stop_time = self.stop_time.unwrap_or(start_time + 1.0);
        let step_size = self.step_size.unwrap_or((stop_time - start_time) / 500.0);
        if !(step_size > 0.0 && step_size.is_finite()) {
            return Err(Error::system(format!(
                "step size {step_size} must be positive"
            )));
        }
        if stop_time.is_nan() || stop_time < start_time {
            return Err(Error::system(format!(
                "stop time {stop_time} is before start time {start_time}"
            )));
        }
        let n = self.components.len();

        // Connections: check and collect per type.
        struct Conn {
            from: (usize, u32),
            to: (usize, u32),
            ty: VarType,
            xf: Option<(Transform, String)>,
        }
        let mut conns = Vec::new();
        // Keyed by base type too: value references are only unique per type.
        let mut sources: BTreeMap<(usize, u8, u32), String> = BTreeMap::new();
        for (sc, sv, ec, ev, xf) in &self.connections {
            let label = format!("connection {sc}.{sv} -> {ec}.{ev}");
            let (si, svar) = self
                .find(sc, sv)
                .map_err(|e| Error::system(format!("{label}: {e}")))?;
            let (ei, evar) = self
                .find(ec, ev)
                .map_err(|e| Error::system(format!("{label}: {e}")))?;
            if !matches!(
                svar.causality,
                Causality::Output | Causality::Parameter | Causality::CalculatedParameter
            ) {
                return Err(Error::system(format!(
                    "{label}: {sc}.{sv} has causality {}, a connection must start at an output",
                    causality_name(svar.causality)
                )));
            }
            if evar.causality != Causality::Input {
                return Err(Error::system(format!(
                    "{label}: {ec}.{ev} has causality {}, a connection must end at an input",
                    causality_name(evar.causality)
                )));
            }
            if svar.ty != evar.ty {
                return Err(Error::system(format!(
                    "{label}: type mismatch: {sc}.{sv} is {} but {ec}.{ev} is {}",
                    type_name(svar.ty),
                    type_name(evar.ty)
                )));
            }
            let from_name = format!("{sc}.{sv}");
            if let Some(prev) = sources.get(&(ei, evar.ty as u8, evar.value_reference)) {
                return Err(Error::system(format!(
                    "input {ec}.{ev} has two sources: {prev} and {from_name}"
                )));
            }
            sources.insert((ei, evar.ty as u8, evar.value_reference), from_name);
            if let Some(t) = xf {
                if t.ty() != svar.ty {
                    return Err(Error::system(format!(
                        "{label}: a {} transformation cannot apply to {} connectors",
                        type_name(t.ty()),
                        type_name(svar.ty)
                    )));
                }
            }
            conns.push(Conn {
                from: (si, svar.value_reference),
                to: (ei, evar.value_reference),
                ty: svar.ty,
                xf: xf.clone().map(|t| (t, label)),
            });
        }

        // Recorded variables.
        let mut recorded: Vec<(usize, ScalarVariable)> = Vec::new();
        match &self.record {
            RecordSelection::None => {}
            RecordSelection::Outputs | RecordSelection::All => {
                for (c, (_, fmu)) in self.components.iter().enumerate() {
                    for v in &fmu.md.variables {
                        let take = v.ty != VarType::String
                            && (self.record == RecordSelection::All
                                || v.causality == Causality::Output);
                        if take {
                            recorded.push((c, v.clone()));
                        }
                    }
                }
            }
            RecordSelection::Names(names) => {
                for name in names {
                    let (c, v) = self
                        .resolve(name)
                        .map_err(|e| Error::system(format!("--record: {e}")))?;
                    if v.ty == VarType::String {
                        return Err(Error::system(format!(
                            "cannot record String variable {name}"
                        )));
                    }
                    recorded.push((c, v));
                }
            }
        }

        // Execution order.
        let order: Vec<usize> = match (&self.algorithm, &self.order) {
            (_, None) => (0..n).collect(),
            (_, Some(names)) => {
                let mut order = Vec::new();
                for name in names {
                    let i = self
                        .components
                        .iter()
                        .position(|(c, _)| c == name)
                        .ok_or_else(|| {
                            Error::system(format!("execution order: unknown component \"{name}\""))
                        })?;
                    if order.contains(&i) {
                        return Err(Error::system(format!(
                            "execution order: component {name} appears twice"
                        )));
                    }
                    order.push(i);
                }
                if let Some((missing, _)) = self
                    .components
                    .iter()
                    .enumerate()
                    .find(|(i, _)| !order.contains(i))
                {
                    return Err(Error::system(format!(
                        "execution order: component {} is missing",
                        self.components[missing].0
                    )));
                }
                order
            }
        };

        // Settings, resolved and typed.
        let mut settings = Vec::new();
        for (comp, var, s) in &self.settings {
            let (c, v) = if comp.is_empty() {
                self.resolve(var)?
            } else {
                self.find(comp, var)?
            };
            let full = self.full_name(c, &v.name);
            if v.variability == Variability::Constant {
                return Err(Error::system(format!(
                    "{full} is a constant and cannot be set"
                )));
            }
            let value = match s {
                Setting::Typed(val) => {
                    let ok = matches!(
                        (v.ty, val),
                        (VarType::Real, Value::Real(_))
                            | (VarType::Integer, Value::Integer(_))
                            | (VarType::Boolean, Value::Boolean(_))
                            | (VarType::String, Value::String(_))
                    );
                    match (v.ty, val) {
                        _ if ok => val.clone(),
                        (VarType::Real, Value::Integer(i)) => Value::Real(*i as f64),
                        _ => {
                            return Err(Error::system(format!(
                                "{full} is {} but the value {val:?} is not",
                                type_name(v.ty)
                            )))
                        }
                    }
                }
                Setting::Text(t) => {
                    parse_value(v.ty, t).map_err(|m| Error::system(format!("{full}: {m}")))?
                }
            };
            settings.push((c, v.value_reference, value));
        }

        // Buffer layout.
        #[derive(Default)]
        struct Layout {
            out_vrs: Vec<Vec<u32>>,
            in_vrs: Vec<Vec<u32>>,
            in_src: Vec<Vec<(usize, u32)>>,
            in_xf: Vec<Vec<Option<(Transform, String)>>>,
        }
        let mut lay: [Layout; 3] = Default::default();
        for l in lay.iter_mut() {
            l.out_vrs = vec![Vec::new(); n];
            l.in_vrs = vec![Vec::new(); n];
            l.in_src = vec![Vec::new(); n];
            l.in_xf = vec![Vec::new(); n];
        }
        let slot = |ty: VarType| match ty {
            VarType::Real => Some(0),
            VarType::Integer => Some(1),
            VarType::Boolean => Some(2),
            VarType::String => None,
        };
        let mut str_conns = Vec::new();
        for c in &conns {
            match slot(c.ty) {
                Some(k) => {
                    let l = &mut lay[k];
                    if !l.out_vrs[c.from.0].contains(&c.from.1) {
                        l.out_vrs[c.from.0].push(c.from.1);
                    }
                    l.in_vrs[c.to.0].push(c.to.1);
                    l.in_src[c.to.0].push(c.from);
                    l.in_xf[c.to.0].push(c.xf.clone());
                }
                None => str_conns.push(StrConn {
                    from: c.from,
                    to: c.to,
                }),
            }
        }
        for (c, v) in &recorded {
            let k = slot(v.ty).expect("strings are not recorded");
            if !lay[k].out_vrs[*c].contains(&v.value_reference) {
                lay[k].out_vrs[*c].push(v.value_reference);
            }
        }
        let mut bufs: [TypedBuffers; 3] = Default::default();
        let mut comps: Vec<Comp> = Vec::with_capacity(n);
        let mut ranges: Vec<[(Range<usize>, Range<usize>); 3]> =
            (0..n).map(|_| Default::default()).collect();
        for k in 0..3 {
            let mut out_base = 0;
            let mut in_base = 0;
            #[allow(clippy::needless_range_loop)]
            for c in 0..n {
                let no = lay[k].out_vrs[c].len();
                let ni = lay[k].in_vrs[c].len();
                ranges[c][k] = (out_base..out_base + no, in_base..in_base + ni);
                out_base += no;
                in_base += ni;
            }
            bufs[k].out_vals = vec![0; out_base];
            bufs[k].in_vals = vec![0; in_base];
            bufs[k].out_f = vec![0.0; if k == 0 { out_base } else { 0 }];
            bufs[k].in_f = vec![0.0; if k == 0 { in_base } else { 0 }];
        }
        let out_index = |lay: &[Layout; 3],
                         ranges: &Vec<[(Range<usize>, Range<usize>); 3]>,
                         k: usize,
                         c: usize,
                         vr: u32| {
            let j = lay[k].out_vrs[c]
                .iter()
                .position(|&x| x == vr)
                .expect("source vr registered");
            ranges[c][k].0.start + j
        };
        // Transformed inputs, grouped by component: `xf_ranges[c][k]` indexes `bufs[k].xf`.
        let mut xf_ranges: Vec<[Range<usize>; 3]> = (0..n).map(|_| Default::default()).collect();
        for k in 0..3 {
            let mut src = Vec::new();
            for c in 0..n {
                for &(sc, svr) in &lay[k].in_src[c] {
                    src.push(out_index(&lay, &ranges, k, sc, svr));
                }
                let start = bufs[k].xf.len();
                for (j, xf) in lay[k].in_xf[c].iter().enumerate() {
                    if let Some((t, label)) = xf {
                        bufs[k].xf.push(XfSlot {
                            slot: ranges[c][k].1.start + j,
                            t: t.clone(),
                            label: label.clone(),
                        });
                    }
                }
                xf_ranges[c][k] = start..bufs[k].xf.len();
            }
            bufs[k].in_src = src;
        }
        let columns: Vec<String> = recorded
            .iter()
            .map(|(c, v)| self.full_name(*c, &v.name))
            .collect();
        let record_src: Vec<(u8, usize)> = recorded
            .iter()
            .map(|(c, v)| {
                let k = slot(v.ty).unwrap();
                (k as u8, out_index(&lay, &ranges, k, *c, v.value_reference))
            })
            .collect();

        // Instantiate.
        for (c, (name, fmu)) in self.components.iter().enumerate() {
            let mut inst = fmu.instantiate(name, self.log_level)?;
            if self.tolerance.is_some() {
                inst.set_tolerance(self.tolerance);
            }
            let mut comp = Comp {
                name: name.clone(),
                inst,
                out_vrs: Default::default(),
                out: Default::default(),
                in_vrs: Default::default(),
                inp: Default::default(),
                xf: xf_ranges[c].clone(),
                has_xf: xf_ranges[c].iter().any(|r| !r.is_empty()),
            };
            for k in 0..3 {
                comp.out_vrs[k] = lay[k].out_vrs[c].clone();
                comp.in_vrs[k] = lay[k].in_vrs[c].clone();
                comp.out[k] = ranges[c][k].0.clone();
                comp.inp[k] = ranges[c][k].1.clone();
            }
            comps.push(comp);
        }
        let variable_step = self.components.iter().all(|(_, f)| {
            f.md.co_simulation
                .can_handle_variable_communication_step_size
        });
        let mut sys = System {
            id: NEXT_SYSTEM_ID.fetch_add(1, Ordering::Relaxed),
            single: self.single,
            comps,
            real: std::mem::take(&mut bufs[0]),
            int: std::mem::take(&mut bufs[1]),
            boolean: std::mem::take(&mut bufs[2]),
            str_conns,
            algorithm: self.algorithm.clone(),
            order,
            time: start_time,
            start_time,
            stop_time,
            step_size,
            steps: 0,
            variable_step,
            columns,
            record_src,
            row: vec![0.0; recorded.len()],
            handles: Vec::new(),
            define_stop_time: self.define_stop_time,
            origin: (start_time, 0),
        };
        sys.initialize(&settings)?;
        Ok(sys)
    }
}

static NEXT_SYSTEM_ID: AtomicU64 = AtomicU64::new(1);

/// Applies the LinearTransformations of one instance's Real inputs in place.
#[cold]
#[inline(never)]
fn linear_inputs(b: &mut TypedBuffers, xf: Range<usize>) {
    for x in &b.xf[xf] {
        if let Transform::Linear { factor, offset } = x.t {
            b.in_f[x.slot] = factor * b.in_f[x.slot] + offset;
        }
    }
}

/// Applies the Integer or Boolean mappings of `xf` to the copied input values. A value
/// without a map entry stops the run with an error naming the connection.
#[cold]
#[inline(never)]
fn map_inputs(b: &mut TypedBuffers, xf: Range<usize>, time: f64) -> Result<()> {
    for x in &b.xf[xf] {
        let v = b.in_vals[x.slot];
        let mapped = match &x.t {
            Transform::IntegerMap(_) => x.t.map_int(v),
            Transform::BooleanMap(_) => x.t.map_bool(v != 0).map(i32::from),
            Transform::Linear { .. } => Some(v),
        };
        b.in_vals[x.slot] = mapped.ok_or_else(|| {
            Error::system(format!(
                "{}: at t = {time} the output value {} has no entry in the connection's mapping transformation",
                x.label,
                if matches!(x.t, Transform::BooleanMap(_)) {
                    (v != 0).to_string()
                } else {
                    v.to_string()
                }
            ))
        })?;
    }
    Ok(())
}

/// Flat value buffers of one base type. Reals use `out_f`/`in_f`; Integers and Booleans use
/// `out_vals`/`in_vals` (fmi2Boolean is an int).
#[derive(Default, Clone, Debug)]
struct TypedBuffers {
    out_f: Vec<f64>,
    in_f: Vec<f64>,
    out_vals: Vec<i32>,
    in_vals: Vec<i32>,
    /// For every input slot, the output slot it copies.
    in_src: Vec<usize>,
    /// Inputs whose connection transforms the value (applied after the copy).
    xf: Vec<XfSlot>,
}

/// A transformed input slot and its connection (named in errors).
#[derive(Clone, Debug)]
struct XfSlot {
    slot: usize,
    t: Transform,
    label: String,
}

#[derive(Debug)]
struct StrConn {
    from: (usize, u32),
    to: (usize, u32),
}

/// One instance and its slices of the buffers, per base type (Real, Integer, Boolean).
#[derive(Debug)]
struct Comp {
    name: String,
    inst: Instance,
    out_vrs: [Vec<u32>; 3],
    out: [Range<usize>; 3],
    in_vrs: [Vec<u32>; 3],
    inp: [Range<usize>; 3],
    /// Its transformed inputs: ranges into the buffers' `xf`.
    xf: [Range<usize>; 3],
    /// Whether any of its inputs is transformed.
    has_xf: bool,
}

/// Saved state of a whole system: every instance's FMU state, the time and the last
/// exchanged values. Serialized FMU states (when every FMU can serialize) can be restored
/// into any system built from the same description, e.g. in another thread.
#[derive(Debug, Clone)]
pub struct Snapshot {
    system_id: u64,
    layout: Vec<(String, String)>,
    states: Vec<SavedState>,
    time: f64,
    steps: u64,
    origin: (f64, u64),
    real: (Vec<f64>, Vec<f64>),
    int: (Vec<i32>, Vec<i32>),
    boolean: (Vec<i32>, Vec<i32>),
}

#[derive(Debug, Clone)]
enum SavedState {
    Bytes(Vec<u8>),
    /// Index into the owning system's handle table.
    Handle(usize),
}

impl Snapshot {
    /// The time the snapshot was taken at.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Macro steps done when it was taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// The Real values of the recorded/connected outputs at that time (buffer order).
    pub fn real_outputs(&self) -> &[f64] {
        &self.real.0
    }
    /// Serialized FMU state of every component (None if a component keeps it as a handle).
    pub fn serialized(&self) -> Vec<Option<&[u8]>> {
        self.states
            .iter()
            .map(|s| match s {
                SavedState::Bytes(b) => Some(b.as_slice()),
                SavedState::Handle(_) => None,
            })
            .collect()
    }
}

/// Values handed to a running system before each step (e.g. `master simulate --input`).
pub trait Inputs {
    /// Sets the inputs for the step that starts at `t`.
    fn apply(&mut self, sys: &mut System, t: f64) -> Result<()>;
}

/// A reference to a variable of a system, resolved once, for fast repeated reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VarRef {
    comp: usize,
    vr: u32,
    ty: VarType,
    /// Slot in the output buffers of its type, if the variable is read after every step.
    slot: Option<usize>,
}

impl VarRef {
    /// The variable's base type.
    pub fn ty(&self) -> VarType {
        self.ty
    }
}

/// A running system (see the module documentation). `Send`: systems can run in parallel
/// threads, one thread per system.
#[derive(Debug)]
pub struct System {
    id: u64,
    single: bool,
    comps: Vec<Comp>,
    real: TypedBuffers,
    int: TypedBuffers,
    boolean: TypedBuffers,
    str_conns: Vec<StrConn>,
    algorithm: Algorithm,
    order: Vec<usize>,
    time: f64,
    start_time: f64,
    stop_time: f64,
    step_size: f64,
    steps: u64,
    variable_step: bool,
    columns: Vec<String>,
    record_src: Vec<(u8, usize)>,
    row: Vec<f64>,
    /// FMU states held by the FMUs for handle snapshots: (component, state); freed on drop.
    handles: Vec<Option<(usize, FmuState)>>,
    define_stop_time: bool,
    /// (time, steps) where the current step-size grid starts.
    origin: (f64, u64),
}

impl System {
    fn initialize(&mut self, settings: &[(usize, u32, Value)]) -> Result<()> {
        let (t0, t1) = (self.start_time, self.stop_time);
        let t1 = self.define_stop_time.then_some(t1);
        for c in &mut self.comps {
            c.inst.setup_experiment(t0, t1)?;
        }
        for c in &mut self.comps {
            c.inst.enter_initialization_mode()?;
        }
        for (c, vr, v) in settings {
            let inst = &mut self.comps[*c].inst;
            match v {
                Value::Real(x) => inst.set_real(&[*vr], &[*x])?,
                Value::Integer(x) => inst.set_integer(&[*vr], &[*x])?,
                Value::Boolean(x) => inst.set_boolean(&[*vr], &[*x as i32])?,
                Value::String(x) => inst.set_string(&[*vr], &[x.as_str()])?,
            }
        }
        // Connected inputs equal their sources from the start (SSP 1.0 section 5.3.5, FMI 2.0
        // section 4.4: inputs are set in Initialization Mode, where our FMUs compute their
        // outputs from them). At most one round per instance, as libcosim and ecos do, so that
        // a value crosses a chain of all instances; each round is one master step in the
        // system's algorithm after every output was read once: Jacobi sets every input, then
        // reads every output; Gauss-Seidel sets and reads instance by instance in its order.
        let n = self.comps.len();
        for i in 0..n {
            self.get_outputs(i)?;
        }
        // A round that changes no output reached a fixed point: further rounds would set the
        // same inputs again (String connections are not compared: then all rounds run).
        let outputs = |s: &System| {
            let mut v: Vec<u64> = s.real.out_f.iter().map(|x| x.to_bits()).collect();
            v.extend(s.int.out_vals.iter().map(|&x| x as u64));
            v.extend(s.boolean.out_vals.iter().map(|&x| x as u64));
            v
        };
        let mut before = outputs(self);
        for _ in 0..n {
            match self.algorithm {
                Algorithm::Jacobi => {
                    for i in 0..n {
                        self.set_inputs(i)?;
                    }
                    for i in 0..n {
                        self.get_outputs(i)?;
                    }
                }
                Algorithm::GaussSeidel => {
                    for k in 0..n {
                        let i = self.order[k];
                        self.set_inputs(i)?;
                        self.get_outputs(i)?;
                    }
                }
            }
            let after = outputs(self);
            if after == before && self.str_conns.is_empty() {
                break;
            }
            before = after;
        }
        for c in &mut self.comps {
            c.inst.exit_initialization_mode()?;
        }
        // The values at the start time, as the exit computed them; handed over once more
        // (the first step sets them again, from these buffers).
        for i in 0..n {
            self.get_outputs(i)?;
        }
        for i in 0..n {
            self.set_inputs(i)?;
        }
        Ok(())
    }

    /// Copies an instance's connected inputs from their sources, applies the connections'
    /// transformations (SSP 1.0 5.6.2) if it has any, and sets them. Instances without a
    /// transformation pay one flag test per type.
    #[inline]
    fn set_inputs(&mut self, i: usize) -> Result<()> {
        let time = self.time;
        let c = &mut self.comps[i];
        let r = c.inp[0].clone();
        if !r.is_empty() {
            let b = &mut self.real;
            for k in r.clone() {
                b.in_f[k] = b.out_f[b.in_src[k]];
            }
            if c.has_xf {
                linear_inputs(b, c.xf[0].clone());
            }
            c.inst.set_real(&c.in_vrs[0], &b.in_f[r])?;
        }
        let r = c.inp[1].clone();
        if !r.is_empty() {
            let b = &mut self.int;
            for k in r.clone() {
                b.in_vals[k] = b.out_vals[b.in_src[k]];
            }
            if c.has_xf {
                map_inputs(b, c.xf[1].clone(), time)?;
            }
            c.inst.set_integer(&c.in_vrs[1], &b.in_vals[r])?;
        }
        let r = c.inp[2].clone();
        if !r.is_empty() {
            let b = &mut self.boolean;
            for k in r.clone() {
                b.in_vals[k] = b.out_vals[b.in_src[k]];
            }
            if c.has_xf {
                map_inputs(b, c.xf[2].clone(), time)?;
            }
            c.inst.set_boolean(&c.in_vrs[2], &b.in_vals[r])?;
        }
        if !self.str_conns.is_empty() {
            self.set_string_inputs(i)?;
        }
        Ok(())
    }

    #[cold]
    fn set_string_inputs(&mut self, i: usize) -> Result<()> {
        for k in 0..self.str_conns.len() {
            let StrConn { from, to } = self.str_conns[k];
            if to.0 != i {
                continue;
            }
            let v = self.comps[from.0].inst.get_string(&[from.1])?;
            self.comps[i].inst.set_string(&[to.1], &[v[0].as_str()])?;
        }
        Ok(())
    }

    #[inline]
    fn get_outputs(&mut self, i: usize) -> Result<()> {
        let c = &mut self.comps[i];
        if !c.out[0].is_empty() {
            c.inst
                .get_real(&c.out_vrs[0], &mut self.real.out_f[c.out[0].clone()])?;
        }
        if !c.out[1].is_empty() {
            c.inst
                .get_integer(&c.out_vrs[1], &mut self.int.out_vals[c.out[1].clone()])?;
        }
        if !c.out[2].is_empty() {
            c.inst
                .get_boolean(&c.out_vrs[2], &mut self.boolean.out_vals[c.out[2].clone()])?;
        }
        Ok(())
    }

    /// One macro step of size `h` from the current time (off the step-size grid: later
    /// [`System::step`]s count from the new time).
    pub fn step_by(&mut self, h: f64) -> Result<()> {
        let next = self.time + h;
        self.step_to(h, next)?;
        self.origin = (self.time, self.steps);
        Ok(())
    }

    /// One step to `next` (= t + h up to rounding). Communication points are computed on the
    /// grid t_n = origin + n*h, so that times do not drift (0.3, not 0.30000000000000004);
    /// h_n = t_(n+1) - t_n is exact and t_n + h_n = t_(n+1) for FMUs that check it exactly.
    #[inline]
    fn step_to(&mut self, h: f64, next: f64) -> Result<()> {
        let t = self.time;
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for k in 0..self.order.len() {
                    let i = self.order[k];
                    self.set_inputs(i)?;
                    self.do_step(i, t, h)?;
                    self.get_outputs(i)?;
                }
            }
            Algorithm::Jacobi => {
                // The outputs at t are in the buffers (read after the previous step).
                for i in 0..self.comps.len() {
                    self.set_inputs(i)?;
                }
                for i in 0..self.comps.len() {
                    self.do_step(i, t, h)?;
                }
                for i in 0..self.comps.len() {
                    self.get_outputs(i)?;
                }
            }
        }
        self.time = next;
        self.steps += 1;
        Ok(())
    }

    /// `fmi2DoStep` of component `i`. When it ends the simulation ([`Error::Terminated`]),
    /// the system's time becomes the FMU's `fmi2LastSuccessfulTime` and its outputs are read
    /// there (the other components keep the values last exchanged), so that the caller can
    /// record that last row.
    #[inline]
    fn do_step(&mut self, i: usize, t: f64, h: f64) -> Result<()> {
        let r = self.comps[i].inst.do_step(t, h);
        if let Err(Error::Terminated { time, .. }) = &r {
            self.time = *time;
            self.get_outputs(i)?;
        }
        r
    }

    /// One macro step of the system's step size.
    #[inline]
    pub fn step(&mut self) -> Result<()> {
        let next = self.origin.0 + (self.steps + 1 - self.origin.1) as f64 * self.step_size;
        self.step_to(next - self.time, next)
    }

    /// Fills the row buffer from the value buffers and hands it to `rec`.
    pub fn record(&mut self, rec: &mut dyn Recorder) -> Result<()> {
        for (j, &(k, s)) in self.record_src.iter().enumerate() {
            self.row[j] = match k {
                0 => self.real.out_f[s],
                1 => self.int.out_vals[s] as f64,
                _ => (self.boolean.out_vals[s] != 0) as i32 as f64,
            };
        }
        rec.row(self.time, &self.row)
    }

    /// Steps until `t_end` (the last step is shortened if the FMUs allow variable steps and
    /// `t_end` is not on the grid), recording a row after every step. `progress` is called
    /// every 256 steps with the current time.
    pub fn advance_to(
        &mut self,
        t_end: f64,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<()> {
        self.advance_to_with(t_end, rec, progress, None)
    }

    /// [`System::advance_to`], handing `inputs` their values before every step.
    pub fn advance_to_with(
        &mut self,
        t_end: f64,
        rec: &mut dyn Recorder,
        mut progress: Option<&mut dyn FnMut(f64)>,
        mut inputs: Option<&mut dyn Inputs>,
    ) -> Result<()> {
        let h = self.step_size;
        let eps = h * 1e-9;
        while self.time < t_end - eps {
            if crate::interrupt::interrupted() {
                return Err(Error::Interrupted { time: self.time });
            }
            if let Some(i) = inputs.as_mut() {
                let t = self.time;
                i.apply(self, t)?;
            }
            let rest = t_end - self.time;
            let r = if rest < h - eps && self.variable_step {
                self.step_by(rest)
            } else {
                self.step()
            };
            if let Err(e @ Error::Terminated { .. }) = r {
                // The row at fmi2LastSuccessfulTime, as fmpy records it.
                self.record(rec)?;
                return Err(e);
            }
            r?;
            self.record(rec)?;
            if self.steps & 255 == 0 {
                if let Some(p) = progress.as_mut() {
                    p(self.time);
                }
            }
        }
        Ok(())
    }

    /// Steps `n` macro steps without recording.
    pub fn run_steps(&mut self, n: u64) -> Result<()> {
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    /// A whole run: header, the row at the current time, then steps to the stop time. On
    /// error the recorder is still finished (flushed) before the error is returned.
    pub fn simulate(
        &mut self,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<()> {
        self.simulate_with(rec, progress, None)
    }

    /// [`System::simulate`], handing `inputs` their values before every step.
    pub fn simulate_with(
        &mut self,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
        inputs: Option<&mut dyn Inputs>,
    ) -> Result<()> {
        rec.start(&self.columns)?;
        let stop = self.stop_time;
        let r = self
            .record(rec)
            .and_then(|_| self.advance_to_with(stop, rec, progress, inputs));
        let f = rec.finish();
        r.and(f)
    }

    /// Names of the recorded columns (without `time`).
    pub fn columns(&self) -> &[String] {
        &self.columns
    }
    /// Current communication point.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Macro steps done since the start (restored with snapshots).
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Start time.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }
    /// Stop time used by [`System::simulate`].
    pub fn stop_time(&self) -> f64 {
        self.stop_time
    }
    /// Sets the stop time used by [`System::simulate`].
    pub fn set_stop_time(&mut self, t: f64) {
        self.stop_time = t;
    }
    /// Macro step size.
    pub fn step_size(&self) -> f64 {
        self.step_size
    }
    /// Changes the macro step size (FMUs must handle variable steps).
    pub fn set_step_size(&mut self, h: f64) -> Result<()> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(Error::system(format!("step size {h} must be positive")));
        }
        self.step_size = h;
        self.origin = (self.time, self.steps);
        Ok(())
    }
    /// The algorithm.
    pub fn algorithm(&self) -> &Algorithm {
        &self.algorithm
    }
    /// Component names in declaration order.
    pub fn component_names(&self) -> Vec<&str> {
        self.comps.iter().map(|c| c.name.as_str()).collect()
    }
    /// The execution order (component names).
    pub fn order(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&i| self.comps[i].name.as_str())
            .collect()
    }
    /// Direct access to an instance (for calls the system does not wrap). Do not break the
    /// call order: the system expects stepComplete after every call.
    pub fn instance_mut(&mut self, component: &str) -> Result<&mut Instance> {
        let i = self.comp_index(component)?;
        Ok(&mut self.comps[i].inst)
    }

    fn comp_index(&self, name: &str) -> Result<usize> {
        self.comps
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| Error::system(format!("unknown component \"{name}\"")))
    }

    /// Resolves `component.variable` (or `variable` for a single FMU) once.
    pub fn var(&self, name: &str) -> Result<VarRef> {
        self.variable(name).map(|(r, _)| r)
    }

    /// Like [`System::var`], with the variable's model-description entry.
    pub fn variable(&self, name: &str) -> Result<(VarRef, &ScalarVariable)> {
        let (ci, v) = if self.single {
            let v = self.comps[0].inst.fmu().md.variable(name).ok_or_else(|| {
                Error::system(format!(
                    "FMU {} has no variable \"{name}\"",
                    self.comps[0].name
                ))
            })?;
            (0, v)
        } else {
            let mut found = None;
            for (i, c) in self.comps.iter().enumerate() {
                if let Some(var) = name
                    .strip_prefix(c.name.as_str())
                    .and_then(|r| r.strip_prefix('.'))
                {
                    let v = c.inst.fmu().md.variable(var).ok_or_else(|| {
                        Error::system(format!("component {} has no variable \"{var}\"", c.name))
                    })?;
                    found = Some((i, v));
                    break;
                }
            }
            found.ok_or_else(|| {
                Error::system(format!("\"{name}\" does not name a component's variable"))
            })?
        };
        let k = match v.ty {
            VarType::Real => Some(0),
            VarType::Integer => Some(1),
            VarType::Boolean => Some(2),
            VarType::String => None,
        };
        let c = &self.comps[ci];
        let slot = k.and_then(|k| {
            c.out_vrs[k]
                .iter()
                .position(|&x| x == v.value_reference)
                .map(|j| c.out[k].start + j)
        });
        Ok((
            VarRef {
                comp: ci,
                vr: v.value_reference,
                ty: v.ty,
                slot,
            },
            v,
        ))
    }

    /// True if a connection feeds this variable (it is one of its component's connected inputs).
    pub fn is_connected_input(&self, r: VarRef) -> bool {
        let k = match r.ty {
            VarType::Real => 0,
            VarType::Integer => 1,
            VarType::Boolean => 2,
            VarType::String => {
                return self.str_conns.iter().any(|c| c.to == (r.comp, r.vr));
            }
        };
        self.comps[r.comp].in_vrs[k].contains(&r.vr)
    }

    /// Reads a variable: from the value buffers if it is read after every step (connected
    /// sources and recorded variables; no FMI call), else with one `fmi2Get*` call.
    pub fn get(&mut self, r: VarRef) -> Result<Value> {
        if let Some(s) = r.slot {
            return Ok(match r.ty {
                VarType::Real => Value::Real(self.real.out_f[s]),
                VarType::Integer => Value::Integer(self.int.out_vals[s]),
                VarType::Boolean => Value::Boolean(self.boolean.out_vals[s] != 0),
                VarType::String => unreachable!(),
            });
        }
        let inst = &mut self.comps[r.comp].inst;
        Ok(match r.ty {
            VarType::Real => {
                let mut x = [0.0];
                inst.get_real(&[r.vr], &mut x)?;
                Value::Real(x[0])
            }
            VarType::Integer => {
                let mut x = [0];
                inst.get_integer(&[r.vr], &mut x)?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [0];
                inst.get_boolean(&[r.vr], &mut x)?;
                Value::Boolean(x[0] != 0)
            }
            VarType::String => Value::String(inst.get_string(&[r.vr])?.remove(0)),
        })
    }

    /// The value of a buffered Real/Integer/Boolean variable as f64 without any FMI call
    /// (None if the variable is not read after every step; see [`System::get`]).
    #[inline]
    pub fn buffered(&self, r: VarRef) -> Option<f64> {
        let s = r.slot?;
        Some(match r.ty {
            VarType::Real => self.real.out_f[s],
            VarType::Integer => self.int.out_vals[s] as f64,
            VarType::Boolean => (self.boolean.out_vals[s] != 0) as i32 as f64,
            VarType::String => return None,
        })
    }

    /// Reads a variable by name (see [`System::get`]).
    pub fn value(&mut self, name: &str) -> Result<Value> {
        let r = self.var(name)?;
        self.get(r)
    }

    /// Reads a Real, Integer or Boolean variable by name as f64.
    pub fn real(&mut self, name: &str) -> Result<f64> {
        match self.value(name)? {
            Value::Real(x) => Ok(x),
            Value::Integer(x) => Ok(x as f64),
            Value::Boolean(x) => Ok(x as i32 as f64),
            Value::String(_) => Err(Error::system(format!("{name} is a String"))),
        }
    }

    /// Sets a variable between steps (tunable parameters, unconnected inputs). The value
    /// takes effect in the next step. A connected input cannot be set (the connection would
    /// overwrite it).
    pub fn set(&mut self, r: VarRef, value: &Value) -> Result<()> {
        let c = &self.comps[r.comp];
        if let Some(k) = match r.ty {
            VarType::Real => Some(0),
            VarType::Integer => Some(1),
            VarType::Boolean => Some(2),
            VarType::String => None,
        } {
            if c.in_vrs[k].contains(&r.vr) {
                return Err(Error::system(format!(
                    "{}: the variable with value reference {} is a connected input",
                    c.name, r.vr
                )));
            }
        }
        let inst = &mut self.comps[r.comp].inst;
        match (r.ty, value) {
            (VarType::Real, Value::Real(x)) => inst.set_real(&[r.vr], &[*x]),
            (VarType::Real, Value::Integer(x)) => inst.set_real(&[r.vr], &[*x as f64]),
            (VarType::Integer, Value::Integer(x)) => inst.set_integer(&[r.vr], &[*x]),
            (VarType::Boolean, Value::Boolean(x)) => inst.set_boolean(&[r.vr], &[*x as i32]),
            (VarType::String, Value::String(x)) => inst.set_string(&[r.vr], &[x.as_str()]),
            (ty, v) => Err(Error::system(format!(
                "value {v:?} does not fit a {} variable",
                type_name(ty)
            ))),
        }
    }

    /// Sets a variable by name (see [`System::set`]).
    pub fn set_value(&mut self, name: &str, value: Value) -> Result<()> {
        let r = self.var(name)?;
        self.set(r, &value).map_err(|e| match e {
            Error::System(m) => Error::system(format!("{name}: {m}")),
            e => e,
        })
    }

    /// Saves the state of every instance, the time and the exchanged values. FMUs that can
    /// serialize their state are saved as bytes; others keep an FMU state handle that is
    /// freed when the system is dropped (or with [`System::free_snapshot`]).
    pub fn save_state(&mut self) -> Result<Snapshot> {
        let mut states = Vec::with_capacity(self.comps.len());
        for i in 0..self.comps.len() {
            let cs = &self.comps[i].inst.fmu().md.co_simulation;
            let (ser, get) = (cs.can_serialize_fmu_state, cs.can_get_and_set_fmu_state);
            let inst = &mut self.comps[i].inst;
            if ser && get {
                states.push(SavedState::Bytes(inst.save_state_bytes()?));
            } else if get {
                let st = inst.get_fmu_state()?;
                self.handles.push(Some((i, st)));
                states.push(SavedState::Handle(self.handles.len() - 1));
            } else {
                return Err(Error::system(format!(
                    "component {}: the FMU cannot save its state (canGetAndSetFMUstate is false)",
                    self.comps[i].name
                )));
            }
        }
        Ok(Snapshot {
            system_id: self.id,
            layout: self.layout(),
            states,
            time: self.time,
            steps: self.steps,
            origin: self.origin,
            real: (self.real.out_f.clone(), self.real.in_f.clone()),
            int: (self.int.out_vals.clone(), self.int.in_vals.clone()),
            boolean: (self.boolean.out_vals.clone(), self.boolean.in_vals.clone()),
        })
    }

    fn layout(&self) -> Vec<(String, String)> {
        self.comps
            .iter()
            .map(|c| (c.name.clone(), c.inst.fmu().md.guid.clone()))
            .collect()
    }

    /// Restores a snapshot taken by this system, or (if all its states are serialized) by
    /// another system built from the same description.
    pub fn restore_state(&mut self, s: &Snapshot) -> Result<()> {
        if s.layout != self.layout() || s.real.0.len() != self.real.out_f.len() {
            return Err(Error::system(
                "snapshot was taken from a system with other components",
            ));
        }
        for (i, st) in s.states.iter().enumerate() {
            match st {
                SavedState::Bytes(b) => self.comps[i].inst.restore_state_bytes(b)?,
                SavedState::Handle(h) => {
                    if s.system_id != self.id {
                        return Err(Error::system(format!(
                            "component {}: its state is an FMU handle of another system",
                            self.comps[i].name
                        )));
                    }
                    let (c, st) = self.handles[*h]
                        .as_ref()
                        .ok_or_else(|| Error::system("snapshot was freed"))?;
                    debug_assert_eq!(*c, i);
                    let st: *const FmuState = st;
                    // SAFETY: the handle table is not touched while the reference lives.
                    self.comps[i].inst.set_fmu_state(unsafe { &*st })?;
                }
            }
            self.comps[i].inst.set_time(s.time);
        }
        self.time = s.time;
        self.steps = s.steps;
        self.origin = s.origin;
        self.real.out_f.clone_from(&s.real.0);
        self.real.in_f.clone_from(&s.real.1);
        self.int.out_vals.clone_from(&s.int.0);
        self.int.in_vals.clone_from(&s.int.1);
        self.boolean.out_vals.clone_from(&s.boolean.0);
        self.boolean.in_vals.clone_from(&s.boolean.1);
        Ok(())
    }

    /// Frees the FMU state handles of a snapshot early (serialized snapshots need nothing).
    pub fn free_snapshot(&mut self, s: Snapshot) -> Result<()> {
        if s.system_id != self.id {
            return Ok(());
        }
        for st in &s.states {
            if let SavedState::Handle(h) = st {
                if let Some((c, st)) = self.handles[*h].take() {
                    self.comps[c].inst.free_fmu_state(st)?;
                }
            }
        }
        Ok(())
    }

    /// Calls `fmi2Terminate` on every instance (dropping the system also does).
    pub fn terminate(&mut self) -> Result<()> {
        for c in &mut self.comps {
            c.inst.terminate()?;
        }
        Ok(())
    }
}

impl Drop for System {
    fn drop(&mut self) {
        for h in std::mem::take(&mut self.handles).into_iter().flatten() {
            let _ = self.comps[h.0].inst.free_fmu_state(h.1);
        }
    }
}

#[allow(dead_code)]
fn assert_send() {
    fn is_send<T: Send>() {}
    is_send::<System>();
    is_send::<Snapshot>();
}
