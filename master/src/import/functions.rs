//! The FMI 2.0 CS functions of a loaded binary, resolved with `libloading` as the ABI crate's
//! function-pointer types.

use fmi2_abi::*;

/// A symbol that a binary does not export.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MissingSymbol(pub &'static str);

impl std::fmt::Display for MissingSymbol {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "the binary does not export the function {}", self.0)
    }
}

impl std::error::Error for MissingSymbol {}

/// The function `name` of `lib` as the pointer type `T`.
///
/// # Safety
/// `T` must be the symbol's C signature.
pub(super) unsafe fn symbol<T: Copy>(
    lib: &libloading::Library,
    name: &'static str,
) -> Result<T, MissingSymbol> {
    let sym = format!("{name}\0");
    lib.get::<T>(sym.as_bytes())
        .map(|s| *s)
        .map_err(|_| MissingSymbol(name))
}

macro_rules! function_table {
    (required { $($req:ident : $rty:ty = $rname:literal),* $(,)? }
     co_simulation { $($cs:ident : $cty:ty = $cname:literal => $stub:expr),* $(,)? }
     optional { $($opt:ident : $oty:ty = $oname:literal),* $(,)? }) => {
        /// The FMI 2.0 CS functions of one loaded binary. Required functions must exist;
        /// optional ones (FMU state, derivatives, status queries) may be missing in foreign FMUs.
        /// The pointers are valid while the `libloading::Library` they came from is loaded.
        #[derive(Clone, Copy, Debug)]
        pub struct Fmi2Functions {
            $(pub $req: $rty,)*
            $(pub $cs: $cty,)*
            $(pub $opt: Option<$oty>,)*
        }

        impl Fmi2Functions {
            /// Resolves every function; the error names the first required one that is missing.
            ///
            /// # Safety
            /// `lib` must be an FMI 2.0 binary whose symbols have the standard's signatures.
            pub unsafe fn load(lib: &libloading::Library) -> Result<Self, MissingSymbol> {
                Self::load_for(lib, true)
            }

            /// [`Fmi2Functions::load`] for a Co-Simulation FMU (`co_simulation`) or a Model
            /// Exchange only one, whose missing Co-Simulation functions are stand-ins that
            /// return fmi2Error (its instances never call them).
            ///
            /// # Safety
            /// As [`Fmi2Functions::load`].
            pub unsafe fn load_for(
                lib: &libloading::Library,
                co_simulation: bool,
            ) -> Result<Self, MissingSymbol> {
                Ok(Fmi2Functions {
                    $($req: *lib
                        .get::<$rty>(concat!($rname, "\0").as_bytes())
                        .map_err(|_| MissingSymbol($rname))?,)*
                    $($cs: match lib.get::<$cty>(concat!($cname, "\0").as_bytes()) {
                        Ok(f) => *f,
                        Err(_) if !co_simulation => $stub,
                        Err(_) => return Err(MissingSymbol($cname)),
                    },)*
                    $($opt: lib.get::<$oty>(concat!($oname, "\0").as_bytes()).ok().map(|s| *s),)*
                })
            }

            /// Names of all 34 functions of FMI 2.0 CS, in the order of the standard's header.
            pub const ALL_NAMES: &'static [&'static str] = &[$($rname,)* $($cname,)* $($oname,)*];

            /// The functions every run calls (`fmi2Instantiate` to `fmi2FreeInstance`): a
            /// binary without one of them is refused.
            pub const REQUIRED_NAMES: &'static [&'static str] = &[$($rname,)* $($cname,)*];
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
        enter_initialization_mode: EnterInitializationModeFn = "fmi2EnterInitializationMode",
        exit_initialization_mode: ExitInitializationModeFn = "fmi2ExitInitializationMode",
        terminate: TerminateFn = "fmi2Terminate",
        reset: ResetFn = "fmi2Reset",
        get_real: GetRealFn = "fmi2GetReal",
        get_integer: GetIntegerFn = "fmi2GetInteger",
        get_boolean: GetBooleanFn = "fmi2GetBoolean",
        get_string: GetStringFn = "fmi2GetString",
        set_real: SetRealFn = "fmi2SetReal",
        set_integer: SetIntegerFn = "fmi2SetInteger",
        set_boolean: SetBooleanFn = "fmi2SetBoolean",
        set_string: SetStringFn = "fmi2SetString",
    }
    co_simulation {
        do_step: DoStepFn = "fmi2DoStep" => no_do_step,
    }
    optional {
        get_fmu_state: GetFmuStateFn = "fmi2GetFMUstate",
        set_fmu_state: SetFmuStateFn = "fmi2SetFMUstate",
        free_fmu_state: FreeFmuStateFn = "fmi2FreeFMUstate",
        serialized_fmu_state_size: SerializedFmuStateSizeFn = "fmi2SerializedFMUstateSize",
        serialize_fmu_state: SerializeFmuStateFn = "fmi2SerializeFMUstate",
        de_serialize_fmu_state: DeSerializeFmuStateFn = "fmi2DeSerializeFMUstate",
        get_directional_derivative: GetDirectionalDerivativeFn = "fmi2GetDirectionalDerivative",
        set_real_input_derivatives: SetRealInputDerivativesFn = "fmi2SetRealInputDerivatives",
        get_real_output_derivatives: GetRealOutputDerivativesFn = "fmi2GetRealOutputDerivatives",
        cancel_step: CancelStepFn = "fmi2CancelStep",
        get_status: GetStatusFn = "fmi2GetStatus",
        get_real_status: GetRealStatusFn = "fmi2GetRealStatus",
        get_integer_status: GetIntegerStatusFn = "fmi2GetIntegerStatus",
        get_boolean_status: GetBooleanStatusFn = "fmi2GetBooleanStatus",
        get_string_status: GetStringStatusFn = "fmi2GetStringStatus",
    }
}

/// The stand-in `fmi2DoStep` of a Model Exchange only FMU.
unsafe extern "C" fn no_do_step(_: Fmi2Component, _: f64, _: f64, _: Fmi2Boolean) -> RawStatus {
    Fmi2Status::Error as RawStatus
}

/// The Co-Simulation-only functions (FMI 2.0 section 4.2), which a Model Exchange only FMU
/// need not export.
pub(crate) const CO_SIMULATION_FUNCTIONS: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The Model Exchange functions of a loaded binary (FMI 2.0 section 3.2.1).
#[derive(Clone, Copy, Debug)]
pub struct Fmi2MeFunctions {
    pub enter_event_mode: me::EnterEventModeFn,
    pub new_discrete_states: me::NewDiscreteStatesFn,
    pub enter_continuous_time_mode: me::EnterContinuousTimeModeFn,
    pub completed_integrator_step: me::CompletedIntegratorStepFn,
    pub set_time: me::SetTimeFn,
    pub set_continuous_states: me::SetContinuousStatesFn,
    pub get_derivatives: me::GetVectorFn,
    pub get_event_indicators: me::GetVectorFn,
    pub get_continuous_states: me::GetVectorFn,
    pub get_nominals_of_continuous_states: me::GetVectorFn,
}

use fmi2_abi::functions::model_exchange as me;

impl Fmi2MeFunctions {
    /// Their names, in the order of the standard's header.
    pub const NAMES: &'static [&'static str] = &[
        "fmi2EnterEventMode",
        "fmi2NewDiscreteStates",
        "fmi2EnterContinuousTimeMode",
        "fmi2CompletedIntegratorStep",
        "fmi2SetTime",
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2GetEventIndicators",
        "fmi2GetContinuousStates",
        "fmi2GetNominalsOfContinuousStates",
    ];

    /// Resolves all of them; the error names the first missing one.
    ///
    /// # Safety
    /// `lib` must be an FMI 2.0 binary whose symbols have the standard's signatures.
    pub unsafe fn load(lib: &libloading::Library) -> Result<Self, MissingSymbol> {
        use symbol as get;
        let n = Self::NAMES;
        Ok(Fmi2MeFunctions {
            enter_event_mode: get(lib, n[0])?,
            new_discrete_states: get(lib, n[1])?,
            enter_continuous_time_mode: get(lib, n[2])?,
            completed_integrator_step: get(lib, n[3])?,
            set_time: get(lib, n[4])?,
            set_continuous_states: get(lib, n[5])?,
            get_derivatives: get(lib, n[6])?,
            get_event_indicators: get(lib, n[7])?,
            get_continuous_states: get(lib, n[8])?,
            get_nominals_of_continuous_states: get(lib, n[9])?,
        })
    }
}

/// The functions every run calls (`fmi2Instantiate` to `fmi2FreeInstance`).
pub(crate) const REQUIRED_FUNCTIONS: &[&str] = Fmi2Functions::REQUIRED_NAMES;
/// The functions `canGetAndSetFMUstate` promises.
pub(crate) const STATE_FUNCTIONS: &[&str] =
    &["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"];
/// The functions `canSerializeFMUstate` promises.
pub(crate) const SERIALIZE_FUNCTIONS: &[&str] = &[
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
];

/// The FMI 2.0 Co-Simulation functions (of all 34 of `fmi2Functions.h`) that `lib` lacks.
pub(crate) fn missing_functions(lib: &libloading::Library) -> Vec<&'static str> {
    Fmi2Functions::ALL_NAMES
        .iter()
        .copied()
        .filter(|name| {
            let sym = format!("{name}\0");
            // SAFETY: only looked up, never called through this type.
            unsafe { lib.get::<unsafe extern "C" fn()>(sym.as_bytes()) }.is_err()
        })
        .collect()
}
