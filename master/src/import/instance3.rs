//! The FMI 3.0 side of [`Instance`]: the same methods as for FMI 2.0, on the scalar view
//! (value references are indices into the model description's variables, each naming an FMI
//! 3.0 variable or one element of an array variable).
//!
//! One get or set call per FMI 3.0 type present among the requested values (FMI 3.0 section
//! 2.2.6.2: `fmi3Get<Type>`/`fmi3Set<Type>` with `nValues` counting array elements). Arrays
//! are set whole: an array of which only some elements are set is read first, so the others
//! keep their values.

use super::super::functions3::{Fmi3Functions, Fmi3MeFunctions};
use super::super::logger::{gos_master_logger3, lossy, LogLevel};
use super::super::model_description3::{hex_decode, hex_encode};
use super::{Fmu, FmuState, Instance, LogSink};
use crate::error::{Error, Result};
use fmi2_abi::fmi3::functions::{GetFn, SetFn};
use fmi2_abi::fmi3::{Fmi3Status, Fmi3Type};
use fmi2_abi::{Fmi2CallbackFunctions, Fmi2Status, RawStatus};
use std::ffi::{c_void, CString};
use std::sync::Arc;

/// Real value references of one instance translated once for a get or set that a system
/// repeats every step: for an in-process FMI 3.0 instance whose references are all Float64
/// scalars, their FMI 3.0 value references, so each step makes one call with no lookup (the
/// others take the general path of [`Instance::get_real`] and [`Instance::set_real`]).
#[derive(Clone, Debug, Default)]
pub struct PreparedReals {
    vrs: Vec<u32>,
    native: Option<Vec<u32>>,
}

/// An FMI 3.0 get or set of scalars: instance, references, values, their count.
type ScalarFn<T> = unsafe extern "C" fn(*mut c_void, *const u32, usize, T, usize) -> RawStatus;

/// FMI 3.0 bookkeeping of an instance.
pub(in crate::import) struct V3 {
    pub(super) fns: Fmi3Functions,
    /// Set by `setup_experiment`, passed by `fmi3EnterInitializationMode`.
    start: f64,
    stop: Option<f64>,
    /// The FMI 3.0 value references of the current call's scalars (reused: the fast path
    /// allocates nothing once warm).
    refs: Vec<u32>,
    /// Booleans of the current call as FMI 3.0 passes them (one byte each).
    bools: Vec<u8>,
    /// Int32 scalars of the current call.
    ints: Vec<i32>,
}

/// The values of one FMI 3.0 type requested in one call: the variables (FMI 3.0 value
/// references), where each begins in the flat value array, and its length.
struct Group {
    ty: Fmi3Type,
    vrs: Vec<u32>,
    offsets: Vec<usize>,
    n: usize,
    /// Elements of this call in the group (less than `n`: arrays are read first when set).
    used: usize,
}

/// Per requested element: its group and its position in the group's flat values.
type Places = Vec<(usize, usize)>;

/// Values of a group as the master stores them.
enum Nums {
    F(Vec<f64>),
    I(Vec<i128>),
    B(Vec<bool>),
    S(Vec<String>),
}

fn st(raw: RawStatus) -> Fmi2Status {
    // FMI 3.0 statuses share FMI 2.0's values 0..=4 (2.2.3).
    Fmi2Status::from_raw(raw).unwrap_or(Fmi2Status::Fatal)
}

impl Fmu {
    /// The FMI 3.0 functions of an FMI 3.0 FMU.
    pub(in crate::import) fn fns3(&self) -> Option<&Fmi3Functions> {
        self.fns3.as_ref()
    }
}

macro_rules! check3 {
    ($self:ident, $name:literal, $raw:expr) => {{
        let raw = $raw;
        if raw != 0 {
            $self.status3(raw, $name)?;
        }
    }};
}

impl Instance {
    /// `fmi3InstantiateCoSimulation` (eventModeUsed and earlyReturnAllowed false, no
    /// intermediate update callback: FMI 3.0 section 4.3.1).
    pub(super) fn new3(
        fmu: Arc<Fmu>,
        name: &str,
        token: &str,
        level: LogLevel,
    ) -> Result<Instance> {
        let f = fmu
            .fns3()
            .expect("an FMI 3.0 FMU")
            .instantiate_co_simulation;
        Instance::instantiate3(
            fmu,
            name,
            token,
            level,
            "fmi3InstantiateCoSimulation",
            // SAFETY: NUL-terminated strings; the environment outlives the instance.
            |n, t, r, logging, env| unsafe {
                f(
                    n,
                    t,
                    r,
                    0,
                    logging,
                    0,
                    0,
                    std::ptr::null(),
                    0,
                    env,
                    Some(gos_master_logger3),
                    None,
                )
            },
        )
    }

    /// `fmi3InstantiateModelExchange` (FMI 3.0 section 3.2.1).
    pub(super) fn new3_me(
        fmu: Arc<Fmu>,
        name: &str,
        token: &str,
        level: LogLevel,
        me: &Fmi3MeFunctions,
    ) -> Result<Instance> {
        let f = me.instantiate_model_exchange;
        Instance::instantiate3(
            fmu,
            name,
            token,
            level,
            "fmi3InstantiateModelExchange",
            // SAFETY: NUL-terminated strings; the environment outlives the instance.
            |n, t, r, logging, env| unsafe {
                f(n, t, r, 0, logging, env, Some(gos_master_logger3))
            },
        )
    }

    /// An FMI 3.0 instance made by `make(name, token, resource path, loggingOn, environment)`.
    fn instantiate3(
        fmu: Arc<Fmu>,
        name: &str,
        token: &str,
        level: LogLevel,
        function: &'static str,
        make: impl FnOnce(
            *const std::ffi::c_char,
            *const std::ffi::c_char,
            *const std::ffi::c_char,
            u8,
            *mut c_void,
        ) -> *mut c_void,
    ) -> Result<Instance> {
        let fns = *fmu.fns3().expect("an FMI 3.0 FMU");
        let mut log = LogSink::new(name, level);
        log.fmi3 = true;
        let cname = CString::new(name).map_err(|_| Error::system("instance name contains NUL"))?;
        let ctoken =
            CString::new(token).map_err(|_| Error::system("instantiation token contains NUL"))?;
        let verbose = level == LogLevel::Verbose;
        // The sink outlives the instance (dropped after it).
        let c = make(
            cname.as_ptr(),
            ctoken.as_ptr(),
            fmu.resource_path.as_ptr(),
            verbose as u8,
            &*log as *const LogSink as *mut c_void,
        );
        if c.is_null() {
            return Err(Error::Fmi {
                instance: name.to_string(),
                function,
                time: 0.0,
                status: Fmi2Status::Error,
                messages: {
                    let mut m = log.take_errors();
                    if m.is_empty() {
                        m.push(format!("returned NULL (instantiationToken {token})"));
                    }
                    m
                },
            });
        }
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        });
        let mut inst = Instance::fresh(fmu, c, name, callbacks, log, None);
        inst.v3 = Some(Box::new(V3 {
            fns,
            start: 0.0,
            stop: None,
            refs: Vec::new(),
            bools: Vec::new(),
            ints: Vec::new(),
        }));
        if verbose {
            // SAFETY: valid instance; 0 categories means all.
            let s = unsafe { (fns.set_debug_logging)(c, 1, 0, std::ptr::null()) };
            check3!(inst, "fmi3SetDebugLogging", s);
        }
        inst.configure3()?;
        Ok(inst)
    }

    /// The FMU's structural parameters ([`Fmu::configured`]) set in Configuration Mode, the
    /// only state where a fixed one may change (FMI 3.0 section 2.3.2: "If the importer
    /// needs to change structural parameters, it must move the FMU into Configuration Mode";
    /// section 2.3.3): Instantiated, `fmi3EnterConfigurationMode`, the values,
    /// `fmi3ExitConfigurationMode`, Instantiated again. Nothing for an unconfigured FMU.
    fn configure3(&mut self) -> Result<()> {
        if self.fmu.structural.is_empty() {
            return Ok(());
        }
        let f = *self.f3();
        let enter = self.state_fn(f.enter_configuration_mode, "fmi3EnterConfigurationMode")?;
        let exit = self.state_fn(f.exit_configuration_mode, "fmi3ExitConfigurationMode")?;
        let md = &self.fmu.md;
        let (vrs, values): (Vec<u32>, Vec<i128>) = self
            .fmu
            .structural
            .iter()
            .filter_map(|&(r, x)| {
                let i = md
                    .variables
                    .iter()
                    .position(|v| v.fmi3.as_ref().is_some_and(|e| e.vr == r))?;
                Some((i as u32, x))
            })
            .unzip();
        // SAFETY: valid instance.
        let s = unsafe { enter(self.c) };
        check3!(self, "fmi3EnterConfigurationMode", s);
        self.set3(
            &vrs,
            |k, v, p| {
                if let Nums::I(x) = v {
                    x[p] = values[k];
                }
                Ok(())
            },
            |n| Nums::I(vec![0; n]),
        )?;
        // SAFETY: valid instance.
        let s = unsafe { exit(self.c) };
        check3!(self, "fmi3ExitConfigurationMode", s);
        Ok(())
    }

    #[inline]
    fn f3(&self) -> &Fmi3Functions {
        &self.v3.as_ref().expect("an FMI 3.0 instance").fns
    }

    #[cold]
    pub(super) fn status3(&mut self, raw: RawStatus, function: &'static str) -> Result<()> {
        match Fmi3Status::from_raw(raw) {
            Some(Fmi3Status::Ok) => Ok(()),
            Some(Fmi3Status::Warning) => {
                if self.log.level > LogLevel::Quiet {
                    log::warn!(
                        target: "master",
                        "{}: {function} returned fmi3Warning at t = {}",
                        self.name, self.time
                    );
                }
                Ok(())
            }
            s => {
                if !matches!(s, Some(Fmi3Status::Discard)) {
                    self.failed = true;
                }
                if matches!(s, Some(Fmi3Status::Fatal)) {
                    self.fatal = true;
                }
                let mut messages = self.log.take_errors();
                if s.is_none() {
                    messages.push(format!("unknown status value {raw}"));
                }
                Err(Error::Fmi {
                    instance: self.name.clone(),
                    function,
                    time: self.time,
                    status: st(raw),
                    messages,
                })
            }
        }
    }

    pub(super) fn setup_experiment3(&mut self, start: f64, stop: Option<f64>) {
        let v = self.v3.as_mut().expect("an FMI 3.0 instance");
        v.start = start;
        v.stop = stop;
    }

    /// `fmi3EnterInitializationMode(tolerance, start, stop)`.
    pub(super) fn enter_initialization_mode3(&mut self) -> Result<()> {
        let v = self.v3.as_ref().expect("an FMI 3.0 instance");
        let (start, stop) = (v.start, v.stop);
        let f = self.f3().enter_initialization_mode;
        // SAFETY: valid instance.
        let s = unsafe {
            f(
                self.c,
                self.tolerance.is_some() as u8,
                self.tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as u8,
                stop.unwrap_or(0.0),
            )
        };
        check3!(self, "fmi3EnterInitializationMode", s);
        Ok(())
    }

    /// `fmi3ExitInitializationMode`: then the FMU is in Step Mode (eventModeUsed false).
    pub(super) fn exit_initialization_mode3(&mut self) -> Result<()> {
        let f = self.f3().exit_initialization_mode;
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        self.initialized = true;
        check3!(self, "fmi3ExitInitializationMode", s);
        if self.me.is_some() {
            // FMI 3.0 section 3.2.1: Model Exchange goes on in Event Mode.
            self.me_after_initialization()?;
        }
        Ok(())
    }

    /// Groups the scalar view's value references by FMI 3.0 type; for each requested element,
    /// its group and position in the group's flat values.
    fn plan(&self, vrs: &[u32]) -> Result<(Vec<Group>, Places)> {
        let md = &self.fmu.md;
        let mut groups: Vec<Group> = Vec::new();
        let mut pos = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            let e = md
                .variables
                .get(vr as usize)
                .and_then(|v| v.fmi3.as_ref())
                .ok_or_else(|| {
                    Error::system(format!(
                        "{}: value reference {vr} is no variable of the FMI 3.0 FMU",
                        self.name
                    ))
                })?;
            // Enumerations travel as Int64 (2.2.6.2).
            let ty = if e.ty == Fmi3Type::Enumeration {
                Fmi3Type::Int64
            } else {
                e.ty
            };
            let g = match groups.iter().position(|g| g.ty == ty) {
                Some(g) => g,
                None => {
                    groups.push(Group {
                        ty,
                        vrs: Vec::new(),
                        offsets: Vec::new(),
                        n: 0,
                        used: 0,
                    });
                    groups.len() - 1
                }
            };
            let grp = &mut groups[g];
            let j = match grp.vrs.iter().position(|&x| x == e.vr) {
                Some(j) => j,
                None => {
                    grp.vrs.push(e.vr);
                    grp.offsets.push(grp.n);
                    grp.n += e.len;
                    grp.vrs.len() - 1
                }
            };
            grp.used += 1;
            pos.push((g, grp.offsets[j] + e.index));
        }
        Ok((groups, pos))
    }

    fn get_raw<T: Copy + Default>(
        &mut self,
        f: GetFn<T>,
        name: &'static str,
        g: &Group,
    ) -> Result<Vec<T>> {
        let mut out = vec![T::default(); g.n];
        // SAFETY: g.n values for the variables g.vrs (their element counts summed).
        let s = unsafe { f(self.c, g.vrs.as_ptr(), g.vrs.len(), out.as_mut_ptr(), g.n) };
        if s != 0 {
            self.status3(s, name)?;
        }
        Ok(out)
    }

    fn set_raw<T>(&mut self, f: SetFn<T>, name: &'static str, g: &Group, v: &[T]) -> Result<()> {
        // SAFETY: as many values as the variables have elements.
        let s = unsafe { f(self.c, g.vrs.as_ptr(), g.vrs.len(), v.as_ptr(), g.n) };
        if s != 0 {
            self.status3(s, name)?;
        }
        Ok(())
    }

    /// One `fmi3Get<Type>` call for a group.
    fn get_group(&mut self, g: &Group) -> Result<Nums> {
        let f = *self.f3();
        macro_rules! ints {
            ($f:ident, $n:literal) => {
                Nums::I(
                    self.get_raw(f.$f, $n, g)?
                        .into_iter()
                        .map(i128::from)
                        .collect(),
                )
            };
        }
        Ok(match g.ty {
            Fmi3Type::Float64 => Nums::F(self.get_raw(f.get_float64, "fmi3GetFloat64", g)?),
            Fmi3Type::Float32 => Nums::F(
                self.get_raw(f.get_float32, "fmi3GetFloat32", g)?
                    .into_iter()
                    .map(f64::from)
                    .collect(),
            ),
            Fmi3Type::Int8 => ints!(get_int8, "fmi3GetInt8"),
            Fmi3Type::UInt8 => ints!(get_uint8, "fmi3GetUInt8"),
            Fmi3Type::Int16 => ints!(get_int16, "fmi3GetInt16"),
            Fmi3Type::UInt16 => ints!(get_uint16, "fmi3GetUInt16"),
            Fmi3Type::Int32 => ints!(get_int32, "fmi3GetInt32"),
            Fmi3Type::UInt32 => ints!(get_uint32, "fmi3GetUInt32"),
            Fmi3Type::Int64 | Fmi3Type::Enumeration => ints!(get_int64, "fmi3GetInt64"),
            Fmi3Type::UInt64 => ints!(get_uint64, "fmi3GetUInt64"),
            Fmi3Type::Boolean => Nums::B(
                self.get_raw(f.get_boolean, "fmi3GetBoolean", g)?
                    .into_iter()
                    .map(|b| b != 0)
                    .collect(),
            ),
            Fmi3Type::String => Nums::S(
                self.get_raw(f.get_string, "fmi3GetString", g)?
                    .into_iter()
                    .map(lossy)
                    .collect(),
            ),
            Fmi3Type::Binary => {
                let mut sizes = vec![0usize; g.n];
                let mut ptrs: Vec<*const u8> = vec![std::ptr::null(); g.n];
                // SAFETY: g.n sizes and pointers for the variables g.vrs.
                let s = unsafe {
                    (f.get_binary)(
                        self.c,
                        g.vrs.as_ptr(),
                        g.vrs.len(),
                        sizes.as_mut_ptr(),
                        ptrs.as_mut_ptr(),
                        g.n,
                    )
                };
                check3!(self, "fmi3GetBinary", s);
                Nums::S(
                    ptrs.iter()
                        .zip(&sizes)
                        .map(|(&p, &n)| {
                            if p.is_null() || n == 0 {
                                String::new()
                            } else {
                                // SAFETY: the FMU hands out n bytes at p, valid until its next call.
                                hex_encode(unsafe { std::slice::from_raw_parts(p, n) })
                            }
                        })
                        .collect(),
                )
            }
            Fmi3Type::Clock => return Err(Error::system("Clock variables are not supported")),
        })
    }

    /// The name of the FMI 3.0 variable `vr` of a group (for errors).
    fn var_name(&self, vr: u32) -> String {
        self.fmu
            .md
            .variables
            .iter()
            .find(|v| v.fmi3.as_ref().is_some_and(|e| e.vr == vr))
            .map(|v| v.name.split('[').next().unwrap_or("").to_string())
            .unwrap_or_default()
    }

    /// One `fmi3Set<Type>` call for a group.
    fn set_group(&mut self, g: &Group, vals: Nums) -> Result<()> {
        let f = *self.f3();
        // Element i of the group's values belongs to the variable whose offset is the last <= i.
        let unfit = |i: usize, x: i128| {
            let j = g.offsets.partition_point(|&o| o <= i).saturating_sub(1);
            self.does_not_fit(x, g.ty.xml_name(), &self.var_name(g.vrs[j]))
        };
        macro_rules! ints {
            ($f:ident, $n:literal, $t:ty, $v:ident) => {{
                let v: Vec<$t> = $v
                    .into_iter()
                    .enumerate()
                    .map(|(i, x)| <$t>::try_from(x).map_err(|_| unfit(i, x)))
                    .collect::<Result<_>>()?;
                self.set_raw(f.$f, $n, g, &v)
            }};
        }
        match (g.ty, vals) {
            (Fmi3Type::Float64, Nums::F(v)) => self.set_raw(f.set_float64, "fmi3SetFloat64", g, &v),
            // Float32 stored as f64 is written back by `as f32` (exact for values read from it).
            (Fmi3Type::Float32, Nums::F(v)) => {
                let v: Vec<f32> = v.into_iter().map(|x| x as f32).collect();
                self.set_raw(f.set_float32, "fmi3SetFloat32", g, &v)
            }
            (Fmi3Type::Boolean, Nums::B(v)) => {
                let v: Vec<u8> = v.into_iter().map(u8::from).collect();
                self.set_raw(f.set_boolean, "fmi3SetBoolean", g, &v)
            }
            (Fmi3Type::String, Nums::S(v)) => {
                let owned: Vec<CString> = v
                    .into_iter()
                    .map(|s| {
                        CString::new(s).map_err(|_| {
                            Error::system(format!("{}: string value contains NUL", self.name))
                        })
                    })
                    .collect::<Result<_>>()?;
                let ptrs: Vec<*const std::ffi::c_char> = owned.iter().map(|c| c.as_ptr()).collect();
                self.set_raw(f.set_string, "fmi3SetString", g, &ptrs)
            }
            (Fmi3Type::Binary, Nums::S(v)) => {
                let bytes: Vec<Vec<u8>> = v
                    .iter()
                    .map(|s| {
                        hex_decode(s).map_err(|m| {
                            Error::system(format!(
                                "{}: Binary {}: {m}",
                                self.name,
                                self.var_name(g.vrs[0])
                            ))
                        })
                    })
                    .collect::<Result<_>>()?;
                let sizes: Vec<usize> = bytes.iter().map(Vec::len).collect();
                let ptrs: Vec<*const u8> = bytes.iter().map(|b| b.as_ptr()).collect();
                // SAFETY: g.n sizes and pointers; the bytes live across the call.
                let s = unsafe {
                    (f.set_binary)(
                        self.c,
                        g.vrs.as_ptr(),
                        g.vrs.len(),
                        sizes.as_ptr(),
                        ptrs.as_ptr(),
                        g.n,
                    )
                };
                check3!(self, "fmi3SetBinary", s);
                Ok(())
            }
            (Fmi3Type::Int8, Nums::I(v)) => ints!(set_int8, "fmi3SetInt8", i8, v),
            (Fmi3Type::UInt8, Nums::I(v)) => ints!(set_uint8, "fmi3SetUInt8", u8, v),
            (Fmi3Type::Int16, Nums::I(v)) => ints!(set_int16, "fmi3SetInt16", i16, v),
            (Fmi3Type::UInt16, Nums::I(v)) => ints!(set_uint16, "fmi3SetUInt16", u16, v),
            (Fmi3Type::Int32, Nums::I(v)) => ints!(set_int32, "fmi3SetInt32", i32, v),
            (Fmi3Type::UInt32, Nums::I(v)) => ints!(set_uint32, "fmi3SetUInt32", u32, v),
            (Fmi3Type::Int64, Nums::I(v)) => ints!(set_int64, "fmi3SetInt64", i64, v),
            (Fmi3Type::UInt64, Nums::I(v)) => ints!(set_uint64, "fmi3SetUInt64", u64, v),
            (ty, _) => Err(Error::system(format!(
                "{}: cannot set a {} variable with these values",
                self.name,
                ty.xml_name()
            ))),
        }
    }

    fn kind_error(&self, vr: u32, what: &str) -> Error {
        let v = &self.fmu.md.variables[vr as usize];
        Error::system(format!(
            "{}: variable {} ({}) is not {what}",
            self.name,
            v.name,
            v.fmi3.as_ref().map(|e| e.ty.xml_name()).unwrap_or("?")
        ))
    }

    /// Reads the requested elements, one call per FMI 3.0 type: the groups' values and,
    /// per element, its group and position.
    fn get3(&mut self, vrs: &[u32]) -> Result<(Vec<Nums>, Places)> {
        let (groups, pos) = self.plan(vrs)?;
        let mut vals = Vec::with_capacity(groups.len());
        for g in &groups {
            vals.push(self.get_group(g)?);
        }
        Ok((vals, pos))
    }

    /// Sets the requested elements, one call per FMI 3.0 type (arrays set only in part are
    /// read first). `take(k)` is element k's value.
    fn set3(
        &mut self,
        vrs: &[u32],
        mut take: impl FnMut(usize, &mut Nums, usize) -> Result<()>,
        empty: impl Fn(usize) -> Nums,
    ) -> Result<()> {
        let (groups, pos) = self.plan(vrs)?;
        let mut vals = Vec::with_capacity(groups.len());
        for g in &groups {
            vals.push(if g.used < g.n {
                self.get_group(g)?
            } else {
                empty(g.n)
            });
        }
        for (k, &(g, p)) in pos.iter().enumerate() {
            take(k, &mut vals[g], p)?;
        }
        for (g, v) in groups.iter().zip(vals) {
            self.set_group(g, v)?;
        }
        Ok(())
    }

    /// Fills the scratch references with the FMI 3.0 value references of `vrs` if every one is
    /// a scalar of type `ty`: the usual case of a system's step, done by one call without
    /// grouping (the general path handles arrays and mixed types).
    fn scalar_refs(&mut self, vrs: &[u32], ty: Fmi3Type) -> bool {
        let scalars = &self.fmu.scalars3;
        let v3 = self.v3.as_deref_mut().expect("an FMI 3.0 instance");
        v3.refs.clear();
        for &vr in vrs {
            match scalars.get(vr as usize) {
                Some(&Some((t, r))) if t == ty => v3.refs.push(r),
                _ => return false,
            }
        }
        true
    }

    /// `f` on the scratch references and `values` (`values.len()` of them, all scalars).
    fn call_scalars<T>(
        &mut self,
        f: ScalarFn<T>,
        name: &'static str,
        values: T,
        n: usize,
    ) -> Result<()> {
        let refs = &self.v3.as_ref().expect("an FMI 3.0 instance").refs;
        // SAFETY: one value per reference, each a scalar of the function's type.
        let s = unsafe { f(self.c, refs.as_ptr(), refs.len(), values, n) };
        self.scalars_status(s, name)
    }

    #[inline]
    fn scalars_status(&mut self, s: RawStatus, name: &'static str) -> Result<()> {
        if s != 0 {
            self.status3(s, name)?;
        }
        Ok(())
    }

    /// `f` on `refs` (FMI 3.0 references of scalars of its type) and `n` values.
    #[inline]
    fn call_refs<T>(
        &mut self,
        f: ScalarFn<T>,
        name: &'static str,
        refs: &[u32],
        values: T,
        n: usize,
    ) -> Result<()> {
        // SAFETY: one value per reference, each a scalar of the function's type.
        let s = unsafe { f(self.c, refs.as_ptr(), refs.len(), values, n) };
        self.scalars_status(s, name)
    }

    /// The references of a Real get or set repeated every step, translated once: see
    /// [`PreparedReals`].
    pub fn prepare_reals(&self, vrs: &[u32]) -> PreparedReals {
        let native = (self.v3.is_some() && self.remote.is_none())
            .then(|| {
                vrs.iter()
                    .map(|&vr| match self.fmu.scalars3.get(vr as usize) {
                        Some(&Some((Fmi3Type::Float64, r))) => Some(r),
                        _ => None,
                    })
                    .collect::<Option<Vec<u32>>>()
            })
            .flatten();
        PreparedReals {
            vrs: vrs.to_vec(),
            native,
        }
    }

    /// [`Instance::get_real`] of prepared references.
    #[inline]
    pub fn get_reals(&mut self, p: &PreparedReals, out: &mut [f64]) -> Result<()> {
        match &p.native {
            Some(refs) if out.len() == refs.len() => {
                let f = self.f3().get_float64;
                self.call_refs(f, "fmi3GetFloat64", refs, out.as_mut_ptr(), out.len())
            }
            _ => self.get_real(&p.vrs, out),
        }
    }

    /// [`Instance::set_real`] of prepared references.
    #[inline]
    pub fn set_reals(&mut self, p: &PreparedReals, values: &[f64]) -> Result<()> {
        self.me_values_set();
        match &p.native {
            Some(refs) if values.len() == refs.len() => {
                let f = self.f3().set_float64;
                self.call_refs(f, "fmi3SetFloat64", refs, values.as_ptr(), values.len())
            }
            _ => self.set_real(&p.vrs, values),
        }
    }

    pub(super) fn get_real3(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        if self.scalar_refs(vrs, Fmi3Type::Float64) {
            let f = self.f3().get_float64;
            return self.call_scalars(f, "fmi3GetFloat64", out.as_mut_ptr(), vrs.len());
        }
        let (vals, pos) = self.get3(vrs)?;
        for (k, &(g, p)) in pos.iter().enumerate() {
            match &vals[g] {
                Nums::F(x) => out[k] = x[p],
                _ => return Err(self.kind_error(vrs[k], "a Float32 or Float64")),
            }
        }
        Ok(())
    }

    pub(super) fn set_real3(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        // All scalars of the type: the check below holds.
        if self.scalar_refs(vrs, Fmi3Type::Float64) {
            let f = self.f3().set_float64;
            return self.call_scalars(f, "fmi3SetFloat64", values.as_ptr(), vrs.len());
        }
        for &vr in vrs {
            if self.fmu.md.variables.get(vr as usize).is_some_and(|v| {
                !matches!(
                    v.fmi3.as_ref().map(|e| e.ty),
                    Some(Fmi3Type::Float32 | Fmi3Type::Float64)
                )
            }) {
                return Err(self.kind_error(vr, "a Float32 or Float64"));
            }
        }
        self.set3(
            vrs,
            |k, v, p| {
                if let Nums::F(x) = v {
                    x[p] = values[k];
                }
                Ok(())
            },
            |n| Nums::F(vec![0.0; n]),
        )
    }

    pub(super) fn get_integer3(&mut self, vrs: &[u32], out: &mut [i128]) -> Result<()> {
        if self.scalar_refs(vrs, Fmi3Type::Int32) {
            let f = self.f3().get_int32;
            let mut ints = std::mem::take(&mut self.v3.as_deref_mut().expect("FMI 3.0").ints);
            ints.clear();
            ints.resize(vrs.len(), 0);
            let r = self.call_scalars(f, "fmi3GetInt32", ints.as_mut_ptr(), vrs.len());
            for (o, &x) in out.iter_mut().zip(&ints) {
                *o = x.into();
            }
            self.v3.as_deref_mut().expect("FMI 3.0").ints = ints;
            return r;
        }
        let (vals, pos) = self.get3(vrs)?;
        for (k, &(g, p)) in pos.iter().enumerate() {
            let Nums::I(x) = &vals[g] else {
                return Err(self.kind_error(vrs[k], "an integer or Enumeration"));
            };
            out[k] = x[p];
        }
        Ok(())
    }

    pub(super) fn set_integer3(&mut self, vrs: &[u32], values: &[i128]) -> Result<()> {
        let structural = |vr: u32| {
            self.fmu
                .md
                .variables
                .get(vr as usize)
                .filter(|v| v.fmi3.as_ref().is_some_and(|e| e.structural))
        };
        if vrs.iter().any(|&vr| structural(vr).is_some()) {
            // Structural parameters have their values from Configuration Mode (configure3):
            // the same value again is no call, another one is too late (FMI 3.0 section
            // 2.4.7.4: changed only in Configuration or Reconfiguration Mode).
            let mut rest = (Vec::new(), Vec::new());
            for (&vr, &x) in vrs.iter().zip(values) {
                match structural(vr) {
                    Some(v) if v.start != Some(fmi2_abi::Value::Integer(x)) => {
                        return Err(Error::system(format!(
                            "{}: {}: structural parameter {} = {x}: a structural parameter is set \
                             before initialization only, in Configuration Mode (FMI 3.0 section \
                             2.3.3): give {}={x} as a start value; it is {} in this run{}",
                            self.fmu.path.display(),
                            self.name,
                            v.name,
                            v.name,
                            match v.start {
                                Some(fmi2_abi::Value::Integer(n)) => n.to_string(),
                                _ => "unset".into(),
                            },
                            if v.variability == fmi2_abi::Variability::Tunable {
                                " (Reconfiguration Mode, where a tunable one may change during \
                                 the run, is not supported by this master)"
                            } else {
                                ""
                            }
                        )));
                    }
                    Some(_) => {}
                    None => {
                        rest.0.push(vr);
                        rest.1.push(x);
                    }
                }
            }
            if rest.0.is_empty() {
                return Ok(());
            }
            return self.set_integer3(&rest.0, &rest.1);
        }
        for &vr in vrs {
            if self.fmu.md.variables.get(vr as usize).is_some_and(|v| {
                v.fmi3
                    .as_ref()
                    .is_none_or(|e| e.ty.integer_range().is_none())
            }) {
                return Err(self.kind_error(vr, "an integer or Enumeration"));
            }
        }
        if self.scalar_refs(vrs, Fmi3Type::Int32) {
            let f = self.f3().set_int32;
            let mut ints = std::mem::take(&mut self.v3.as_deref_mut().expect("FMI 3.0").ints);
            ints.clear();
            let fit = values
                .iter()
                .try_for_each(|&x| i32::try_from(x).map(|x| ints.push(x)).map_err(|_| x));
            let r = match fit {
                Ok(()) => self.call_scalars(f, "fmi3SetInt32", ints.as_ptr(), vrs.len()),
                Err(x) => Err(self.does_not_fit(
                    x,
                    "Int32",
                    &self.fmu.md.variables[vrs[ints.len()] as usize].name,
                )),
            };
            self.v3.as_deref_mut().expect("FMI 3.0").ints = ints;
            return r;
        }
        self.set3(
            vrs,
            |k, v, p| {
                if let Nums::I(x) = v {
                    x[p] = values[k];
                }
                Ok(())
            },
            |n| Nums::I(vec![0; n]),
        )
    }

    pub(super) fn get_boolean3(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        if self.scalar_refs(vrs, Fmi3Type::Boolean) {
            let f = self.f3().get_boolean;
            let mut bools = std::mem::take(&mut self.v3.as_deref_mut().expect("FMI 3.0").bools);
            bools.clear();
            bools.resize(vrs.len(), 0);
            let r = self.call_scalars(f, "fmi3GetBoolean", bools.as_mut_ptr(), vrs.len());
            for (o, &b) in out.iter_mut().zip(&bools) {
                *o = (b != 0) as i32;
            }
            self.v3.as_deref_mut().expect("FMI 3.0").bools = bools;
            return r;
        }
        let (vals, pos) = self.get3(vrs)?;
        for (k, &(g, p)) in pos.iter().enumerate() {
            match &vals[g] {
                Nums::B(x) => out[k] = x[p] as i32,
                _ => return Err(self.kind_error(vrs[k], "a Boolean")),
            }
        }
        Ok(())
    }

    pub(super) fn set_boolean3(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        if self.scalar_refs(vrs, Fmi3Type::Boolean) {
            let f = self.f3().set_boolean;
            let mut bools = std::mem::take(&mut self.v3.as_deref_mut().expect("FMI 3.0").bools);
            bools.clear();
            bools.extend(values.iter().map(|&v| u8::from(v != 0)));
            let r = self.call_scalars(f, "fmi3SetBoolean", bools.as_ptr(), vrs.len());
            self.v3.as_deref_mut().expect("FMI 3.0").bools = bools;
            return r;
        }
        for &vr in vrs {
            if self
                .fmu
                .md
                .variables
                .get(vr as usize)
                .is_some_and(|v| v.fmi3.as_ref().map(|e| e.ty) != Some(Fmi3Type::Boolean))
            {
                return Err(self.kind_error(vr, "a Boolean"));
            }
        }
        self.set3(
            vrs,
            |k, v, p| {
                if let Nums::B(x) = v {
                    x[p] = values[k] != 0;
                }
                Ok(())
            },
            |n| Nums::B(vec![false; n]),
        )
    }

    /// Strings, and Binary values as hex digits.
    pub(super) fn get_string3(&mut self, vrs: &[u32]) -> Result<Vec<String>> {
        let (vals, pos) = self.get3(vrs)?;
        let mut out = Vec::with_capacity(vrs.len());
        for (k, &(g, p)) in pos.iter().enumerate() {
            match &vals[g] {
                Nums::S(x) => out.push(x[p].clone()),
                _ => return Err(self.kind_error(vrs[k], "a String or Binary")),
            }
        }
        Ok(out)
    }

    pub(super) fn set_string3(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        for &vr in vrs {
            if self.fmu.md.variables.get(vr as usize).is_some_and(|v| {
                !matches!(
                    v.fmi3.as_ref().map(|e| e.ty),
                    Some(Fmi3Type::String | Fmi3Type::Binary)
                )
            }) {
                return Err(self.kind_error(vr, "a String or Binary"));
            }
        }
        self.set3(
            vrs,
            |k, v, p| {
                if let Nums::S(x) = v {
                    x[p] = values[k].to_string();
                }
                Ok(())
            },
            |n| Nums::S(vec![String::new(); n]),
        )
    }

    /// `fmi3DoStep` (FMI 3.0 section 4.2.1.2). terminateSimulation ends the run at
    /// lastSuccessfulTime as FMI 2.0's fmi2Terminated does; eventHandlingNeeded is an error
    /// (the master does not use Event Mode); early return is never allowed.
    #[inline]
    pub(super) fn do_step3(&mut self, t: f64, h: f64) -> Result<()> {
        let commit = (!self.may_restore) as u8;
        let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, f64::NAN);
        let f = self.f3().do_step;
        // SAFETY: valid instance, out pointers.
        let s = unsafe {
            f(
                self.c,
                t,
                h,
                commit,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if s != 0 || (event | terminate | early) != 0 {
            return self.step_ended3(t, h, s, [event, terminate, early], last);
        }
        self.time = t + h;
        Ok(())
    }

    /// The rest of [`Instance::do_step3`] for a step that did not simply end with `fmi3OK`.
    #[cold]
    #[inline(never)]
    fn step_ended3(
        &mut self,
        t: f64,
        h: f64,
        s: RawStatus,
        [event, terminate, early]: [u8; 3],
        last: f64,
    ) -> Result<()> {
        if terminate != 0 && s <= Fmi3Status::Discard as RawStatus {
            let t_end = if last.is_finite() { last } else { t };
            self.time = t_end;
            return Err(Error::Terminated {
                instance: self.name.clone(),
                by: crate::error::TerminatedBy::Fmi3DoStep,
                time: t_end,
                messages: self.log.take_errors(),
            });
        }
        check3!(self, "fmi3DoStep", s);
        // Neither was allowed at instantiation (eventModeUsed, earlyReturnAllowed false).
        let refused = if event != 0 {
            Some("eventHandlingNeeded is true: Event Mode is not supported by this master")
        } else if early != 0 {
            Some("earlyReturn is true: early return is not supported by this master")
        } else {
            None
        };
        if let Some(m) = refused {
            self.failed = true;
            return Err(Error::Fmi {
                instance: self.name.clone(),
                function: "fmi3DoStep",
                time: t,
                status: Fmi2Status::Error,
                messages: vec![m.into()],
            });
        }
        self.time = t + h;
        Ok(())
    }

    pub(super) fn terminate3(&mut self) -> Result<()> {
        let f = self.f3().terminate;
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        check3!(self, "fmi3Terminate", s);
        Ok(())
    }

    pub(super) fn reset3(&mut self) -> Result<()> {
        let f = self.f3().reset;
        // SAFETY: valid instance.
        let s = unsafe { f(self.c) };
        check3!(self, "fmi3Reset", s);
        // FMI 3.0 section 2.3.1: reset gives every variable its start value, structural
        // parameters too: configured again.
        self.configure3()
    }

    fn state_fn<T>(&self, f: Option<T>, name: &'static str) -> Result<T> {
        f.ok_or_else(|| self.missing(name))
    }

    pub(super) fn get_fmu_state3(&mut self) -> Result<FmuState> {
        let f = self.state_fn(self.f3().get_fmu_state, "fmi3GetFMUState")?;
        let mut ptr: *mut c_void = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: valid instance, out pointer (NULL: a new state).
        let s = unsafe { f(self.c, &mut ptr) };
        check3!(self, "fmi3GetFMUState", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
            me: self.me_mark(),
        })
    }

    pub(super) fn set_fmu_state3(&mut self, state: &FmuState) -> Result<()> {
        let f = self.state_fn(self.f3().set_fmu_state, "fmi3SetFMUState")?;
        self.may_restore = true;
        // SAFETY: a state of this instance.
        let s = unsafe { f(self.c, state.ptr) };
        check3!(self, "fmi3SetFMUState", s);
        if self.me.is_some() {
            self.me_restored(state.me)?;
        }
        Ok(())
    }

    pub(super) fn free_fmu_state3(&mut self, state: FmuState) -> Result<()> {
        let f = self.state_fn(self.f3().free_fmu_state, "fmi3FreeFMUState")?;
        let mut ptr = state.ptr;
        // SAFETY: a state of this instance, freed once.
        let s = unsafe { f(self.c, &mut ptr) };
        check3!(self, "fmi3FreeFMUState", s);
        Ok(())
    }

    pub(super) fn serialize_fmu_state3(&mut self, state: &FmuState) -> Result<Vec<u8>> {
        let size_f = self.state_fn(
            self.f3().serialized_fmu_state_size,
            "fmi3SerializedFMUStateSize",
        )?;
        let ser_f = self.state_fn(self.f3().serialize_fmu_state, "fmi3SerializeFMUState")?;
        let mut size = 0usize;
        // SAFETY: valid state, out pointer.
        let s = unsafe { size_f(self.c, state.ptr, &mut size) };
        check3!(self, "fmi3SerializedFMUStateSize", s);
        let mut buf = vec![0u8; size];
        // SAFETY: a buffer of the announced size.
        let s = unsafe { ser_f(self.c, state.ptr, buf.as_mut_ptr(), size) };
        check3!(self, "fmi3SerializeFMUState", s);
        Ok(buf)
    }

    pub(super) fn deserialize_fmu_state3(&mut self, bytes: &[u8]) -> Result<FmuState> {
        let f = self.state_fn(self.f3().deserialize_fmu_state, "fmi3DeserializeFMUState")?;
        let mut ptr: *mut c_void = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: buffer and length match.
        let s = unsafe { f(self.c, bytes.as_ptr(), bytes.len(), &mut ptr) };
        check3!(self, "fmi3DeserializeFMUState", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
            me: None,
        })
    }

    /// Teardown: `fmi3Terminate` if initialized, then `fmi3FreeInstance` (not after Fatal).
    pub(super) fn drop3(&mut self) {
        let fns = *self.f3();
        if self.initialized && !self.terminated && !self.failed {
            // SAFETY: valid instance.
            unsafe { (fns.terminate)(self.c) };
        }
        if self.fatal {
            return;
        }
        // SAFETY: freed exactly once.
        unsafe { (fns.free_instance)(self.c) };
    }
}
