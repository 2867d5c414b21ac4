//! The C types of the FMI 2.0 headers (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) and a
//! table of the functions of a loaded FMU binary. Shared by the export layer and the master.

use std::ffi::{c_char, c_double, c_int, c_uint, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = c_double;
pub type Fmi2Integer = c_int;
pub type Fmi2Boolean = c_int;
pub type Fmi2Char = c_char;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Fmi2Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Fmi2Status {
    /// The C enum value as the name the standard gives it.
    pub fn name(self) -> &'static str {
        match self {
            Fmi2Status::Ok => "fmi2OK",
            Fmi2Status::Warning => "fmi2Warning",
            Fmi2Status::Discard => "fmi2Discard",
            Fmi2Status::Error => "fmi2Error",
            Fmi2Status::Fatal => "fmi2Fatal",
            Fmi2Status::Pending => "fmi2Pending",
        }
    }

    /// Reads a status returned by foreign code, which may be any integer.
    pub fn from_raw(raw: c_int) -> Option<Fmi2Status> {
        Some(match raw {
            0 => Fmi2Status::Ok,
            1 => Fmi2Status::Warning,
            2 => Fmi2Status::Discard,
            3 => Fmi2Status::Error,
            4 => Fmi2Status::Fatal,
            5 => Fmi2Status::Pending,
            _ => return None,
        })
    }
}

/// `fmi2Type`.
pub type Fmi2Type = c_int;
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// Statuses cross the C boundary as plain ints: a foreign FMU may return any value.
pub type RawStatus = c_int;

/// `fmi2CallbackLogger`: printf-style, hence variadic (callable from Rust, not definable).
pub type Fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        env: Fmi2ComponentEnvironment,
        instance_name: Fmi2String,
        status: RawStatus,
        category: Fmi2String,
        message: Fmi2String,
        ...
    ),
>;
pub type Fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type Fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type Fmi2StepFinished =
    Option<unsafe extern "C" fn(env: Fmi2ComponentEnvironment, status: RawStatus)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct Fmi2CallbackFunctions {
    pub logger: Fmi2CallbackLogger,
    pub allocate_memory: Fmi2CallbackAllocateMemory,
    pub free_memory: Fmi2CallbackFreeMemory,
    pub step_finished: Fmi2StepFinished,
    pub component_environment: Fmi2ComponentEnvironment,
}

// Function pointer types, one per FMI 2.0 CS function.
pub type GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
pub type GetVersionFn = unsafe extern "C" fn() -> *const c_char;
pub type SetDebugLoggingFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> RawStatus;
pub type InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
pub type FreeInstanceFn = unsafe extern "C" fn(Fmi2Component);
pub type SetupExperimentFn = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    Fmi2Real,
    Fmi2Real,
    Fmi2Boolean,
    Fmi2Real,
) -> RawStatus;
pub type ComponentFn = unsafe extern "C" fn(Fmi2Component) -> RawStatus;
pub type GetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Real,
) -> RawStatus;
pub type GetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Integer,
) -> RawStatus;
pub type GetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2Boolean,
) -> RawStatus;
pub type GetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *mut Fmi2String,
) -> RawStatus;
pub type SetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
) -> RawStatus;
pub type SetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
) -> RawStatus;
pub type SetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Boolean,
) -> RawStatus;
pub type SetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2String,
) -> RawStatus;
pub type GetFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> RawStatus;
pub type SetFmuStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> RawStatus;
pub type FreeFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> RawStatus;
pub type SerializedFmuStateSizeFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> RawStatus;
pub type SerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> RawStatus;
pub type DeSerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> RawStatus;
pub type GetDirectionalDerivativeFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Real,
    *mut Fmi2Real,
) -> RawStatus;
pub type RealInputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *const Fmi2Real,
) -> RawStatus;
pub type RealOutputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    usize,
    *const Fmi2Integer,
    *mut Fmi2Real,
) -> RawStatus;
pub type DoStepFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> RawStatus;
pub type GetStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut RawStatus) -> RawStatus;
pub type GetRealStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Real) -> RawStatus;
pub type GetIntegerStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Integer) -> RawStatus;
pub type GetBooleanStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Boolean) -> RawStatus;
pub type GetStringStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2String) -> RawStatus;

/// A symbol that a binary does not export.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingSymbol(pub &'static str);

impl std::fmt::Display for MissingSymbol {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the binary does not export the function {}", self.0)
    }
}

impl std::error::Error for MissingSymbol {}

macro_rules! function_table {
    (required { $($req:ident : $rty:ty = $rname:literal),* $(,)? }
     optional { $($opt:ident : $oty:ty = $oname:literal),* $(,)? }) => {
        /// The FMI 2.0 CS functions of one loaded binary. Required functions must exist;
        /// optional ones (FMU state, derivatives, status queries) may be missing in foreign FMUs.
        /// The pointers are valid while the `libloading::Library` they came from is loaded.
        #[derive(Clone, Copy, Debug)]
        pub struct Fmi2Functions {
            $(pub $req: $rty,)*
            $(pub $opt: Option<$oty>,)*
        }

        impl Fmi2Functions {
            /// Resolves every function; the error names the first required one that is missing.
            ///
            /// # Safety
            /// `lib` must be an FMI 2.0 binary whose symbols have the standard's signatures.
            pub unsafe fn load(lib: &libloading::Library) -> Result<Self, MissingSymbol> {
                Ok(Fmi2Functions {
                    $($req: *lib
                        .get::<$rty>(concat!($rname, "\0").as_bytes())
                        .map_err(|_| MissingSymbol($rname))?,)*
                    $($opt: lib.get::<$oty>(concat!($oname, "\0").as_bytes()).ok().map(|s| *s),)*
                })
            }

            /// Names of all 34 functions of FMI 2.0 CS, in the order of the standard's header.
            pub const ALL_NAMES: &'static [&'static str] = &[$($rname,)* $($oname,)*];
        }
    };
}

function_table! {
    required {
        get_types_platform: GetTypesPlatformFn = "fmi2GetTypesPlatform",
        get_version: GetVersionFn = "fmi2GetVersion",
        set_debug_logging: SetDebugLoggingFn = "fmi2SetDebugLogging",
        instantiate: InstantiateFn = "fmi2Instantiate",
        free_instance: FreeInstanceFn = "fmi2FreeInstance",
        setup_experiment: SetupExperimentFn = "fmi2SetupExperiment",
        enter_initialization_mode: ComponentFn = "fmi2EnterInitializationMode",
        exit_initialization_mode: ComponentFn = "fmi2ExitInitializationMode",
        terminate: ComponentFn = "fmi2Terminate",
        reset: ComponentFn = "fmi2Reset",
        get_real: GetRealFn = "fmi2GetReal",
        get_integer: GetIntegerFn = "fmi2GetInteger",
        get_boolean: GetBooleanFn = "fmi2GetBoolean",
        get_string: GetStringFn = "fmi2GetString",
        set_real: SetRealFn = "fmi2SetReal",
        set_integer: SetIntegerFn = "fmi2SetInteger",
        set_boolean: SetBooleanFn = "fmi2SetBoolean",
        set_string: SetStringFn = "fmi2SetString",
        do_step: DoStepFn = "fmi2DoStep",
    }
    optional {
        get_fmu_state: GetFmuStateFn = "fmi2GetFMUstate",
        set_fmu_state: SetFmuStateFn = "fmi2SetFMUstate",
        free_fmu_state: FreeFmuStateFn = "fmi2FreeFMUstate",
        serialized_fmu_state_size: SerializedFmuStateSizeFn = "fmi2SerializedFMUstateSize",
        serialize_fmu_state: SerializeFmuStateFn = "fmi2SerializeFMUstate",
        de_serialize_fmu_state: DeSerializeFmuStateFn = "fmi2DeSerializeFMUstate",
        get_directional_derivative: GetDirectionalDerivativeFn = "fmi2GetDirectionalDerivative",
        set_real_input_derivatives: RealInputDerivativesFn = "fmi2SetRealInputDerivatives",
        get_real_output_derivatives: RealOutputDerivativesFn = "fmi2GetRealOutputDerivatives",
        cancel_step: ComponentFn = "fmi2CancelStep",
        get_status: GetStatusFn = "fmi2GetStatus",
        get_real_status: GetRealStatusFn = "fmi2GetRealStatus",
        get_integer_status: GetIntegerStatusFn = "fmi2GetIntegerStatus",
        get_boolean_status: GetBooleanStatusFn = "fmi2GetBooleanStatus",
        get_string_status: GetStringStatusFn = "fmi2GetStringStatus",
    }
}
