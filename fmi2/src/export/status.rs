//! The status queries (`fmi2GetStatus`, `fmi2GetRealStatus`, ...): what a master asks after a
//! step, e.g. `fmi2LastSuccessfulTime` and `fmi2Terminated` after a discarded one.

use super::instance::{with_instance, Instance};
use super::machine::{S, STATUS_STATES};
use crate::abi::*;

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
/// simulation ([`crate::Severity::Terminate`]); false after any other discard (the master may
/// retry from a restored state with a smaller step, FMI 2.0 section 4.2.3).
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
