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

mod build;
mod builder;
mod run;
mod snapshot;
mod values;

/// The engine's rule for where a connection starts: at a variable that gives a value (an
/// output, a parameter or a calculated parameter).
pub fn connection_starts_at(c: fmi2_abi::Causality) -> bool {
    use fmi2_abi::Causality::*;
    matches!(c, Output | Parameter | CalculatedParameter)
}

/// The engine's rule for where a connection ends: at an input (the master sets no parameter
/// from a connection).
pub fn connection_ends_at(c: fmi2_abi::Causality) -> bool {
    c == fmi2_abi::Causality::Input
}

pub use builder::SystemBuilder;
pub use snapshot::Snapshot;

use crate::error::{Error, Result};
use crate::import::model_description::VarType;
use crate::import::{FmuState, Instance, PreparedReals};
use std::ops::Range;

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
    IntegerMap(Vec<(i128, i128)>),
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
    fn map_int(&self, x: i128) -> Option<i128> {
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

/// Flat value buffers of one base type. Reals use `out_f`/`in_f`; Integers (`T` = i128, the
/// master's one integer type) and Booleans (`T` = i32: fmi2Boolean is an int) use
/// `out_vals`/`in_vals`.
#[derive(Default, Clone, Debug)]
struct TypedBuffers<T = i32> {
    out_f: Vec<f64>,
    in_f: Vec<f64>,
    out_vals: Vec<T>,
    in_vals: Vec<T>,
    /// For every input slot, the output slot it copies.
    in_src: Vec<usize>,
    /// Inputs whose connection transforms the value (applied after the copy).
    xf: Vec<XfSlot>,
}

impl TypedBuffers {
    /// The same layout holding the master's integers (the builder lays out all three types
    /// alike).
    fn widened(self) -> TypedBuffers<i128> {
        TypedBuffers {
            out_f: self.out_f,
            in_f: self.in_f,
            out_vals: self.out_vals.into_iter().map(i128::from).collect(),
            in_vals: self.in_vals.into_iter().map(i128::from).collect(),
            in_src: self.in_src,
            xf: self.xf,
        }
    }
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
    /// `out_vrs[0]` and `in_vrs[0]` prepared for the calls of every step.
    real_out: PreparedReals,
    real_in: PreparedReals,
    /// Its transformed inputs: ranges into the buffers' `xf`.
    xf: [Range<usize>; 3],
    /// Whether any of its inputs is transformed.
    has_xf: bool,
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
    int: TypedBuffers<i128>,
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
    record_src: RecordSources,
    row: Vec<f64>,
    /// The recorded integers of the current row, exactly.
    row_ints: Vec<i128>,
    /// FMU states held by the FMUs for handle snapshots: (component, state); freed on drop.
    handles: Vec<Option<(usize, FmuState)>>,
    define_stop_time: bool,
    /// (time, steps) where the current step-size grid starts.
    origin: (f64, u64),
    /// Checked once per macro step by `advance_to_with`; none: the run never stops early.
    stop: Option<crate::StopToken>,
    /// Some instance is isolated: Jacobi starts their steps before waiting for any.
    isolated: bool,
    /// A single Model Exchange FMU's event rows are recorded ([`crate::MeOptions::record_events`]).
    events: bool,
}

/// Per buffer (Real, Integer, Boolean): the recorded variables as (column, index in that
/// buffer's outputs). One loop per type, so that recording a row does not branch per value.
pub(crate) type RecordSources = [Vec<(usize, usize)>; 3];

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
