//! The FMI 3.0 Co-Simulation face: the bodies of the `fmi3*` functions that
//! [`export_fmus!`](crate::export_fmus) stamps. The instance, state machine, logging, value
//! store and FMU states are those of the FMI 2.0 face; this file only translates FMI 3.0
//! arguments (value references of whole arrays, `nValues`, 1-byte booleans, the non-variadic
//! logger) and says which FMI 3.0 features the models do not have.
//!
//! States (FMI 3.0, section 4.2, Co-Simulation state machine): Instantiated,
//! Initialization Mode, Step Mode (the FMI 2.0 face's stepComplete; a discarded step leaves
//! stepFailed, in which only getters, FMU states, `fmi3Terminate` and `fmi3Reset` are legal),
//! Terminated. No Event Mode (`hasEventMode="false"`), no Configuration Mode (no structural
//! parameters), no clocks: those calls return `fmi3Error` with a log line and change nothing.

use super::erased_model::ModelEntry;
use super::fmu_state as st;
use super::instance::{check_array, slice, with_instance, CallResult, Instance};
use super::lifecycle::{
    enter_initialization, exit_initialization_mode_as, free_instance_as, new_instance, reset_as,
    set_debug_logging_as, set_experiment, step, terminate_as,
};
use super::logging::{call_logger3, to_cstring, Fmi3Callback, Sink};
use super::machine::{GET_STATES, INSTANTIATED, SET_STATES};
use super::values::{check_c_string, check_integer, check_real, write_c_string};
use crate::abi::fmi3::*;
use crate::abi::{Fmi2Status, RawStatus, FMI2_FALSE, FMI2_TRUE};
use crate::model::Values;
use crate::spec::{Fmi3Variable, VarType, Variable};
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `fmi3GetVersion`.
pub fn get_version3() -> *const c_char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateCoSimulation`: picks the model of `models` by instantiation token.
///
/// # Safety
/// String arguments NULL or NUL-terminated; `logger` NULL or callable with `env`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation(
    models: &[ModelEntry],
    instance_name: Fmi3String,
    token: Fmi3String,
    resource_path: Fmi3String,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    early_return_allowed: Fmi3Boolean,
    env: Fmi3InstanceEnvironment,
    logger: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    const CALL: &str = "fmi3InstantiateCoSimulation";
    let cb = Fmi3Callback { env, logger };
    let r = catch_unwind(AssertUnwindSafe(|| {
        let fail = |msg: &str| {
            call_logger3(
                &cb,
                Fmi2Status::Error,
                "logStatusError",
                &format!("{CALL}: {msg}"),
            );
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return fail("instanceName is NULL");
        }
        let c_name = CStr::from_ptr(instance_name).to_owned();
        let name = c_name.to_string_lossy().into_owned();
        if token.is_null() {
            return fail("instantiationToken is NULL");
        }
        let token = CStr::from_ptr(token).to_string_lossy().into_owned();
        let Some(entry) = models.iter().find(|m| (m.spec)().fmi3.token == token) else {
            let known: Vec<String> = models
                .iter()
                .map(|m| format!("{} {}", (m.spec)().model_identifier, (m.spec)().fmi3.token))
                .collect();
            return fail(&format!(
                "unknown instantiationToken {token}: this binary contains {} (the FMU's modelDescription.xml and binary disagree?)",
                known.join(", ")
            ));
        };
        let spec = (entry.spec)();
        if event_mode_used != FMI3_FALSE {
            return fail(&format!(
                "{}: eventModeUsed = true, but the FMU has no Event Mode (hasEventMode=\"false\")",
                spec.model_identifier
            ));
        }
        // earlyReturnAllowed is a permission; the FMU never returns early, so it is ignored.
        let _ = early_return_allowed;
        // FMI 3.0, 2.3.1: resourcePath is an absolute file path ending in a separator.
        let resource_dir = (!resource_path.is_null())
            .then(|| CStr::from_ptr(resource_path).to_string_lossy().into_owned())
            .filter(|p| !p.is_empty())
            .map(std::path::PathBuf::from);
        match new_instance(
            entry,
            name,
            c_name,
            Sink::Fmi3(cb),
            resource_dir,
            logging_on != FMI3_FALSE,
            true,
        ) {
            Ok(inst) => {
                inst.log.event(format_args!(
                    "{CALL}: {} {}",
                    spec.model_identifier, spec.fmi3.token
                ));
                Box::into_raw(inst) as Fmi3Instance
            }
            Err(m) => fail(&m),
        }
    }));
    match r {
        Ok(p) => p,
        Err(_) => {
            call_logger3(
                &cb,
                Fmi2Status::Fatal,
                "logStatusFatal",
                &format!("{CALL}: internal error (panic)"),
            );
            std::ptr::null_mut()
        }
    }
}

/// `fmi3InstantiateModelExchange`/`fmi3InstantiateScheduledExecution`: NULL and a log line.
///
/// # Safety
/// `logger` NULL or callable with `env`.
pub unsafe fn instantiate_refused(
    call: &str,
    env: Fmi3InstanceEnvironment,
    logger: Fmi3LogMessageCallback,
) -> Fmi3Instance {
    let cb = Fmi3Callback { env, logger };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        call_logger3(
            &cb,
            Fmi2Status::Error,
            "logStatusError",
            &format!("{call}: this FMU supports only Co-Simulation"),
        )
    }));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`.
///
/// # Safety
/// `c` NULL or an instance of this binary not freed before.
pub unsafe fn free_instance3(c: Fmi3Instance) {
    free_instance_as("fmi3FreeInstance", c)
}

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// `categories` points to `n` strings (or NULL if n = 0).
pub unsafe fn set_debug_logging3(
    c: Fmi3Instance,
    on: Fmi3Boolean,
    n: usize,
    categories: *const Fmi3String,
) -> RawStatus {
    let on = if on != FMI3_FALSE {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    };
    set_debug_logging_as("fmi3SetDebugLogging", c, on, n, categories)
}

/// `fmi3EnterInitializationMode`: the experiment (FMI 2.0's `fmi2SetupExperiment`) and the
/// mode in one call.
pub fn enter_initialization_mode3(
    c: Fmi3Instance,
    tol_defined: Fmi3Boolean,
    tol: Fmi3Float64,
    start: Fmi3Float64,
    stop_defined: Fmi3Boolean,
    stop: Fmi3Float64,
) -> RawStatus {
    const CALL: &str = "fmi3EnterInitializationMode";
    with_instance(c, CALL, |inst| {
        inst.require(CALL, INSTANTIATED)?;
        let tolerance = (tol_defined != FMI3_FALSE).then_some(tol);
        let stop = (stop_defined != FMI3_FALSE).then_some(stop);
        set_experiment(inst, CALL, tolerance, start, stop)?;
        enter_initialization(inst, CALL)
    })
}

/// `fmi3ExitInitializationMode`: into Step Mode (no Event Mode).
pub fn exit_initialization_mode3(c: Fmi3Instance) -> RawStatus {
    exit_initialization_mode_as("fmi3ExitInitializationMode", c)
}

/// `fmi3Terminate`.
pub fn terminate3(c: Fmi3Instance) -> RawStatus {
    terminate_as("fmi3Terminate", c)
}

/// `fmi3Reset`.
pub fn reset3(c: Fmi3Instance) -> RawStatus {
    reset_as("fmi3Reset", c)
}

/// A function of a feature this FMU does not have: `fmi3Error` and a log line naming the
/// feature; the state is unchanged (the call was not executed).
pub fn refused(c: Fmi3Instance, call: &'static str, why: &'static str) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.log.error(&format!("{call} is not supported: {why}"));
        Err(Fmi2Status::Error)
    })
}

/// The FMI 3.0 variables of `vrs`, all of type `ty`, whose sizes must add up to `n_values`
/// (FMI 3.0, 2.2.6.2: `nValues` counts array elements). `None` for a type the model has no
/// variable of.
#[inline(always)]
fn resolve(
    inst: &mut Instance,
    call: &str,
    ty: Option<VarType>,
    vrs: &[Fmi3ValueReference],
    n_values: usize,
) -> Result<(), Fmi2Status> {
    let slots = &inst.spec.fmi3.slots;
    let mut total = 0usize;
    for &r in vrs {
        match (slots.get(r as usize), ty) {
            (Some(v), Some(t)) if v.ty == t => total += v.len as usize,
            _ => {
                let m = bad_reference(inst, call, r, inst.spec.fmi3.variables.get(r as usize));
                return Err(inst.fail(&m));
            }
        }
    }
    if total != n_values {
        return Err(inst.fail(&format!(
            "{call}: nValues = {n_values}, but the {} value references have {total} values",
            vrs.len()
        )));
    }
    Ok(())
}

#[cold]
#[inline(never)]
fn bad_reference(
    inst: &Instance,
    call: &str,
    r: Fmi3ValueReference,
    found: Option<&Fmi3Variable>,
) -> String {
    let model = &inst.spec.model_identifier;
    match found {
        Some(v) => format!(
            "{call}: value reference {r} is '{}' of type {}",
            v.name,
            crate::xml3::type_name(v.ty)
        ),
        None => format!(
            "{call}: unknown value reference {r}: model {model} has value references 0..{}",
            inst.spec.fmi3.variables.len() - 1
        ),
    }
}

/// Whether every one of `vrs` is a scalar of type `ty` (not `time`), one value each: the
/// usual call of a master's step, which takes a path without the array bookkeeping.
#[inline(always)]
fn all_scalars(
    inst: &Instance,
    ty: Option<VarType>,
    vrs: &[Fmi3ValueReference],
    n_values: usize,
) -> bool {
    let slots = &inst.spec.fmi3.slots;
    vrs.len() == n_values
        && ty.is_some_and(|t| {
            vrs.iter().all(|&r| {
                slots
                    .get(r as usize)
                    .is_some_and(|s| s.ty == t && s.len == 1 && !s.is_time)
            })
        })
}

/// The body of every fixed-size `fmi3Get<Type>`: `read` gives an element from the FMI 2.0
/// store index, `time` the value of `time` (vr 0, Float64 only).
///
/// # Safety
/// `vr` an array of `nvr`, `out` of `n_values` elements (checked for NULL).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn get3<E>(
    c: Fmi3Instance,
    call: &'static str,
    ty: Option<VarType>,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    out: *mut E,
    n_values: usize,
    read: impl Fn(&Values, usize) -> E,
    time: impl Fn(f64) -> E,
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, GET_STATES)?;
        check_array(inst, call, "valueReferences", vr, nvr)?;
        check_array(inst, call, "values", out as *const E, n_values)?;
        let vrs = slice(vr, nvr);
        if all_scalars(inst, ty, vrs, n_values) {
            inst.hook(call)?;
            inst.refresh_initial_outputs(call)?;
            for (k, &r) in vrs.iter().enumerate() {
                let first = inst.spec.fmi3.slots[r as usize].first as usize;
                out.add(k).write(read(&inst.values, first));
            }
            return Ok(inst.ok());
        }
        resolve(inst, call, ty, vrs, n_values)?;
        inst.hook(call)?;
        inst.refresh_initial_outputs(call)?;
        let mut k = 0;
        for &r in vrs {
            let slot = inst.spec.fmi3.slots[r as usize];
            if slot.is_time {
                out.add(k).write(time(inst.clock.time));
                k += 1;
                continue;
            }
            for i in 0..slot.len as usize {
                out.add(k)
                    .write(read(&inst.values, slot.first as usize + i));
                k += 1;
            }
        }
        Ok(inst.ok())
    })
}

/// The body of every fixed-size `fmi3Set<Type>`: every element is checked (settable in this
/// state, `check`) before the hook runs and anything is written, so a failing call changes
/// nothing.
///
/// # Safety
/// `vr` an array of `nvr`, `vals` of `n_values` elements (checked for NULL).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub unsafe fn set3<E: Copy>(
    c: Fmi3Instance,
    call: &'static str,
    ty: Option<VarType>,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    vals: *const E,
    n_values: usize,
    check: impl Fn(&Variable, E) -> Result<(), String>,
    write: impl Fn(&mut Values, usize, E),
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, SET_STATES)?;
        check_array(inst, call, "valueReferences", vr, nvr)?;
        check_array(inst, call, "values", vals, n_values)?;
        let vrs = slice(vr, nvr);
        let xs = slice(vals, n_values);
        if all_scalars(inst, ty, vrs, n_values) {
            for (&r, &x) in vrs.iter().zip(xs) {
                let e = &inst.spec.fmi3.variables[r as usize].elements[0];
                if let Err(m) = inst.check_settable(call, e).and_then(|_| check(e, x)) {
                    return Err(inst.fail(&m));
                }
            }
            inst.hook(call)?;
            for (&r, &x) in vrs.iter().zip(xs) {
                let first = inst.spec.fmi3.slots[r as usize].first as usize;
                write(&mut inst.values, first, x);
            }
            inst.initial_outputs_stale = true;
            return Ok(inst.ok());
        }
        // Arrays, or an error: one pass counts and checks the elements (a system's every step comes here); on any
        // error `resolve` runs, so a bad reference or a wrong nValues is reported first, as
        // the checks of the values come after those of the references.
        let mut k = 0;
        let mut refused = None;
        let mut counted = true;
        'refs: for &r in vrs {
            let var = match inst.spec.fmi3.variables.get(r as usize) {
                Some(v) if Some(v.ty) == ty && k + v.elements.len() <= n_values => v,
                _ => {
                    counted = false;
                    break;
                }
            };
            for e in &var.elements {
                if let Err(m) = inst.check_settable(call, e).and_then(|_| check(e, xs[k])) {
                    refused = Some(m);
                    break 'refs;
                }
                k += 1;
            }
        }
        if !counted || refused.is_some() || k != n_values {
            resolve(inst, call, ty, vrs, n_values)?;
            let m = refused.expect("resolve accepts only a full count");
            return Err(inst.fail(&m));
        }
        inst.hook(call)?;
        let mut k = 0;
        for &r in vrs {
            let slot = inst.spec.fmi3.slots[r as usize];
            for i in 0..slot.len as usize {
                write(&mut inst.values, slot.first as usize + i, xs[k]);
                k += 1;
            }
        }
        inst.initial_outputs_stale = true;
        Ok(inst.ok())
    })
}

/// `fmi3GetFloat64`.
///
/// # Safety
/// As [`get3`].
pub unsafe fn get_float64(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    out: *mut Fmi3Float64,
    n: usize,
) -> RawStatus {
    let ty = Some(VarType::Real);
    get3(
        c,
        "fmi3GetFloat64",
        ty,
        vr,
        nvr,
        out,
        n,
        |v, k| v.reals[k],
        |t| t,
    )
}

/// `fmi3SetFloat64`: finite values in the declared range.
///
/// # Safety
/// As [`set3`].
pub unsafe fn set_float64(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    vals: *const Fmi3Float64,
    n: usize,
) -> RawStatus {
    const CALL: &str = "fmi3SetFloat64";
    let ty = Some(VarType::Real);
    set3(
        c,
        CALL,
        ty,
        vr,
        nvr,
        vals,
        n,
        |var, x| check_real(CALL, var, x),
        |v, k, x| v.reals[k] = x,
    )
}

/// `fmi3GetInt32`.
///
/// # Safety
/// As [`get3`].
pub unsafe fn get_int32(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    out: *mut Fmi3Int32,
    n: usize,
) -> RawStatus {
    let ty = Some(VarType::Integer);
    get3(
        c,
        "fmi3GetInt32",
        ty,
        vr,
        nvr,
        out,
        n,
        |v, k| v.integers[k],
        |_| 0,
    )
}

/// `fmi3SetInt32`: values in the declared range.
///
/// # Safety
/// As [`set3`].
pub unsafe fn set_int32(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    vals: *const Fmi3Int32,
    n: usize,
) -> RawStatus {
    const CALL: &str = "fmi3SetInt32";
    let ty = Some(VarType::Integer);
    set3(
        c,
        CALL,
        ty,
        vr,
        nvr,
        vals,
        n,
        |var, x| check_integer(CALL, var, x),
        |v, k, x| v.integers[k] = x,
    )
}

/// `fmi3GetBoolean` (`fmi3Boolean` is C's 1-byte `bool`).
///
/// # Safety
/// As [`get3`].
pub unsafe fn get_boolean3(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    out: *mut Fmi3Boolean,
    n: usize,
) -> RawStatus {
    let ty = Some(VarType::Boolean);
    get3(
        c,
        "fmi3GetBoolean",
        ty,
        vr,
        nvr,
        out,
        n,
        |v, k| v.booleans[k] as Fmi3Boolean,
        |_| 0,
    )
}

/// `fmi3SetBoolean`: only 0 and 1 are booleans (C's `bool`).
///
/// # Safety
/// As [`set3`].
pub unsafe fn set_boolean3(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    vals: *const Fmi3Boolean,
    n: usize,
) -> RawStatus {
    const CALL: &str = "fmi3SetBoolean";
    let ty = Some(VarType::Boolean);
    set3(
        c,
        CALL,
        ty,
        vr,
        nvr,
        vals,
        n,
        |var, x| {
            if x > 1 {
                return Err(format!(
                    "{CALL}: value {x} of '{}' (vr {}) is not a bool (0 or 1)",
                    var.name, var.vr
                ));
            }
            Ok(())
        },
        |v, k, x| v.booleans[k] = x != FMI3_FALSE,
    )
}

/// `fmi3GetString`: the pointers stay valid until the next `fmi3GetString` (or reset/free).
///
/// # Safety
/// As [`get3`].
pub unsafe fn get_string3(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    out: *mut Fmi3String,
    n: usize,
) -> RawStatus {
    const CALL: &str = "fmi3GetString";
    with_instance(c, CALL, |inst| {
        inst.require(CALL, GET_STATES)?;
        check_array(inst, CALL, "valueReferences", vr, nvr)?;
        check_array(inst, CALL, "values", out as *const Fmi3String, n)?;
        let vrs = slice(vr, nvr);
        resolve(inst, CALL, Some(VarType::String), vrs, n)?;
        inst.hook(CALL)?;
        inst.refresh_initial_outputs(CALL)?;
        inst.string_out.clear();
        for &r in vrs {
            let var = &inst.spec.fmi3.variables[r as usize];
            for i in 0..var.elements.len() {
                let s = to_cstring(&inst.values.strings[var.first as usize + i]);
                inst.string_out.push(s);
            }
        }
        for (i, s) in inst.string_out.iter().enumerate() {
            out.add(i).write(s.as_ptr());
        }
        Ok(inst.ok())
    })
}

/// `fmi3SetString`: NULL and non-UTF-8 strings and values outside an enum are refused.
///
/// # Safety
/// As [`set3`]; each string NUL-terminated.
pub unsafe fn set_string3(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    vals: *const Fmi3String,
    n: usize,
) -> RawStatus {
    const CALL: &str = "fmi3SetString";
    let ty = Some(VarType::String);
    set3(
        c,
        CALL,
        ty,
        vr,
        nvr,
        vals,
        n,
        |var, s| check_c_string(CALL, var, s),
        |v, k, s| write_c_string(v, k, s),
    )
}

/// `fmi3GetBinary`/`fmi3SetBinary`: the models have no Binary variable, so any value
/// reference is an error (an empty call is legal in the getter's/setter's states).
///
/// # Safety
/// `vr` an array of `nvr` elements (checked for NULL).
pub unsafe fn binary(
    c: Fmi3Instance,
    call: &'static str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    n_values: usize,
    set: bool,
) -> RawStatus {
    with_instance(c, call, |inst| {
        inst.require(call, if set { SET_STATES } else { GET_STATES })?;
        check_array(inst, call, "valueReferences", vr, nvr)?;
        resolve(inst, call, None, slice(vr, nvr), n_values)?;
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi3DoStep`: the FMI 2.0 step with FMI 3.0's outputs. A discarded step returns
/// `fmi3Discard` with `lastSuccessfulTime` the start of the step; a model that asks to stop
/// sets `terminateSimulation` (FMI 3.0, 4.2.4). No events, no early return.
///
/// # Safety
/// The four output pointers writable (checked for NULL).
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step3(
    c: Fmi3Instance,
    t: Fmi3Float64,
    h: Fmi3Float64,
    no_set_prior: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> RawStatus {
    const CALL: &str = "fmi3DoStep";
    with_instance(c, CALL, |inst| {
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            return null_step_outputs(inst);
        }
        let r: CallResult = step(inst, CALL, t, h, no_set_prior != FMI3_FALSE);
        event_handling_needed.write(FMI3_FALSE);
        early_return.write(FMI3_FALSE);
        terminate_simulation.write(inst.wants_termination as Fmi3Boolean);
        last_successful_time.write(inst.clock.last_successful_time);
        r
    })
}

#[cold]
#[inline(never)]
fn null_step_outputs(inst: &mut Instance) -> CallResult {
    const CALL: &str = "fmi3DoStep";
    inst.require(CALL, super::machine::STEP_COMPLETE)?;
    Err(inst.fail(&format!(
        "{CALL}: eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be NULL"
    )))
}

/// `fmi3GetFMUState`.
///
/// # Safety
/// As `fmi2GetFMUstate`.
pub unsafe fn get_fmu_state3(c: Fmi3Instance, s: *mut Fmi3FmuState) -> RawStatus {
    st::get_fmu_state_as("fmi3GetFMUState", c, s)
}

/// `fmi3SetFMUState`.
///
/// # Safety
/// As `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state3(c: Fmi3Instance, s: Fmi3FmuState) -> RawStatus {
    st::set_fmu_state_as("fmi3SetFMUState", c, s)
}

/// `fmi3FreeFMUState`.
///
/// # Safety
/// As `fmi2FreeFMUstate`.
pub unsafe fn free_fmu_state3(c: Fmi3Instance, s: *mut Fmi3FmuState) -> RawStatus {
    st::free_fmu_state_as("fmi3FreeFMUState", c, s)
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// As `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size3(
    c: Fmi3Instance,
    s: Fmi3FmuState,
    size: *mut usize,
) -> RawStatus {
    st::serialized_fmu_state_size_as("fmi3SerializedFMUStateSize", c, s, size)
}

/// `fmi3SerializeFMUState`.
///
/// # Safety
/// As `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state3(
    c: Fmi3Instance,
    s: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> RawStatus {
    st::serialize_fmu_state_as("fmi3SerializeFMUState", c, s, bytes as *mut c_char, size)
}

/// `fmi3DeserializeFMUState`.
///
/// # Safety
/// As `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize_fmu_state3(
    c: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    s: *mut Fmi3FmuState,
) -> RawStatus {
    st::de_serialize_fmu_state_as(
        "fmi3DeserializeFMUState",
        c,
        bytes as *const c_char,
        size,
        s,
    )
}

/// `fmi3GetNumberOfVariableDependencies`: outputs depend on no input (they change only in
/// `fmi3DoStep`, as `<Output dependencies="">` says); other references are no dependents.
///
/// # Safety
/// `n` writable (checked for NULL).
pub unsafe fn number_of_variable_dependencies(
    c: Fmi3Instance,
    vr: Fmi3ValueReference,
    n: *mut usize,
) -> RawStatus {
    const CALL: &str = "fmi3GetNumberOfVariableDependencies";
    with_instance(c, CALL, |inst| {
        check_dependent(inst, CALL, vr)?;
        if n.is_null() {
            return Err(inst.fail(&format!("{CALL}: nDependencies is NULL")));
        }
        n.write(0);
        Ok(Fmi2Status::Ok)
    })
}

/// `fmi3GetVariableDependencies`: no dependencies, so `nDependencies` must be 0.
pub fn variable_dependencies(
    c: Fmi3Instance,
    vr: Fmi3ValueReference,
    n_dependencies: usize,
) -> RawStatus {
    const CALL: &str = "fmi3GetVariableDependencies";
    with_instance(c, CALL, |inst| {
        check_dependent(inst, CALL, vr)?;
        if n_dependencies != 0 {
            return Err(inst.fail(&format!(
                "{CALL}: nDependencies = {n_dependencies}, but vr {vr} has 0 dependencies"
            )));
        }
        Ok(Fmi2Status::Ok)
    })
}

fn check_dependent(
    inst: &mut Instance,
    call: &str,
    vr: Fmi3ValueReference,
) -> Result<(), Fmi2Status> {
    use crate::spec::Causality;
    match inst.spec.fmi3.variables.get(vr as usize) {
        Some(v) if v.elements[0].causality == Causality::Output => Ok(()),
        found => {
            let m = match found {
                Some(v) => format!("{call}: vr {vr} ('{}') is not an output", v.name),
                None => bad_reference(inst, call, vr, None),
            };
            Err(inst.fail(&m))
        }
    }
}
