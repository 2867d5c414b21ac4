//! One function-pointer type per FMI 2.0 Co-Simulation function (`fmi2FunctionTypes.h`), in
//! the order of the standard's header. The export layer ties every function it exports to its
//! type here (a wrong signature does not compile); the importer resolves symbols as these types.

use crate::types::*;
use std::ffi::c_char;

/// `fmi2GetTypesPlatform`.
pub type GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
/// `fmi2GetVersion`.
pub type GetVersionFn = unsafe extern "C" fn() -> *const c_char;
/// `fmi2SetDebugLogging`.
pub type SetDebugLoggingFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> RawStatus;
/// `fmi2Instantiate`.
pub type InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
/// `fmi2FreeInstance`.
pub type FreeInstanceFn = unsafe extern "C" fn(Fmi2Component);
/// `fmi2SetupExperiment`.
pub type SetupExperimentFn = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    Fmi2Real,
    Fmi2Real,
    Fmi2Boolean,
    Fmi2Real,
) -> RawStatus;
/// `fmi2EnterInitializationMode`.
pub type EnterInitializationModeFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
/// `fmi2ExitInitializationMode`.
pub type ExitInitializationModeFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
/// `fmi2Terminate`.
pub type TerminateFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
/// `fmi2Reset`.
pub type ResetFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
/// `fmi2GetReal`.
pub type GetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Real,
) -> RawStatus;
/// `fmi2GetInteger`.
pub type GetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Integer,
) -> RawStatus;
/// `fmi2GetBoolean`.
pub type GetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Boolean,
) -> RawStatus;
/// `fmi2GetString`.
pub type GetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2String,
) -> RawStatus;
/// `fmi2SetReal`.
pub type SetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
) -> RawStatus;
/// `fmi2SetInteger`.
pub type SetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
) -> RawStatus;
/// `fmi2SetBoolean`.
pub type SetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Boolean,
) -> RawStatus;
/// `fmi2SetString`.
pub type SetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2String,
) -> RawStatus;
/// `fmi2GetFMUstate`.
pub type GetFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> RawStatus;
/// `fmi2SetFMUstate`.
pub type SetFmuStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> RawStatus;
/// `fmi2FreeFMUstate`.
pub type FreeFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> RawStatus;
/// `fmi2SerializedFMUstateSize`.
pub type SerializedFmuStateSizeFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> RawStatus;
/// `fmi2SerializeFMUstate`.
pub type SerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> RawStatus;
/// `fmi2DeSerializeFMUstate`.
pub type DeSerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> RawStatus;
/// `fmi2GetDirectionalDerivative`.
pub type GetDirectionalDerivativeFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
    *mut Fmi2Real,
) -> RawStatus;
/// `fmi2SetRealInputDerivatives`.
pub type SetRealInputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *const Fmi2Real,
) -> RawStatus;
/// `fmi2GetRealOutputDerivatives`.
pub type GetRealOutputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *mut Fmi2Real,
) -> RawStatus;
/// `fmi2DoStep`.
pub type DoStepFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> RawStatus;
/// `fmi2CancelStep`.
pub type CancelStepFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
/// `fmi2GetStatus`.
pub type GetStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut RawStatus) -> RawStatus;
/// `fmi2GetRealStatus`.
pub type GetRealStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Real) -> RawStatus;
/// `fmi2GetIntegerStatus`.
pub type GetIntegerStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Integer) -> RawStatus;
/// `fmi2GetBooleanStatus`.
pub type GetBooleanStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Boolean) -> RawStatus;
/// `fmi2GetStringStatus`.
pub type GetStringStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2String) -> RawStatus;

/// `gosFmuModelDescription(index)`: not part of FMI. This project's binaries export it so
/// that the modelDescription.xml shipped in an FMU is always the one the binary was built
/// with; NULL past the last model of the binary.
pub type GosFmuModelDescriptionFn = unsafe extern "C" fn(usize) -> *const c_char;

/// The Model Exchange functions (FMI 2.0 section 3.2, `fmi2FunctionTypes.h`).
pub mod model_exchange {
    use crate::types::*;

    /// `fmi2EnterEventMode`.
    pub type EnterEventModeFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
    /// `fmi2NewDiscreteStates`.
    pub type NewDiscreteStatesFn =
        unsafe extern "C" fn(Fmi2Component, *mut Fmi2EventInfo) -> RawStatus;
    /// `fmi2EnterContinuousTimeMode`.
    pub type EnterContinuousTimeModeFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
    /// `fmi2CompletedIntegratorStep`.
    pub type CompletedIntegratorStepFn = unsafe extern "C" fn(
        Fmi2Component,
        Fmi2Boolean,
        *mut Fmi2Boolean,
        *mut Fmi2Boolean,
    ) -> RawStatus;
    /// `fmi2SetTime`.
    pub type SetTimeFn = unsafe extern "C" fn(Fmi2Component, Fmi2Real) -> RawStatus;
    /// `fmi2SetContinuousStates`.
    pub type SetContinuousStatesFn =
        unsafe extern "C" fn(Fmi2Component, *const Fmi2Real, usize) -> RawStatus;
    /// `fmi2GetDerivatives`, `fmi2GetEventIndicators`, `fmi2GetContinuousStates` and
    /// `fmi2GetNominalsOfContinuousStates`: one vector out.
    pub type GetVectorFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2Real, usize) -> RawStatus;
}
