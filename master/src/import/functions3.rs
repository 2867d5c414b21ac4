//! The FMI 3.0 functions of a loaded binary (Co-Simulation and Model Exchange), resolved
//! with `libloading` as the ABI crate's `fmi3::functions` types.

use super::functions::MissingSymbol;
use fmi2_abi::fmi3::functions::*;
use fmi2_abi::fmi3::{Fmi3Boolean, Fmi3Float64, Fmi3Instance, Fmi3Status};
use fmi2_abi::RawStatus;
use std::ffi::c_void;

macro_rules! function_table3 {
    (required { $($req:ident : $rty:ty = $rname:literal),* $(,)? }
     co_simulation { $($cs:ident : $cty:ty = $cname:literal => $stub:expr),* $(,)? }
     optional { $($opt:ident : $oty:ty = $oname:literal),* $(,)? }) => {
        /// The FMI 3.0 functions the master calls on an FMU. Required ones must exist, the
        /// Co-Simulation ones in a Co-Simulation FMU; the FMU-state functions may be missing
        /// (refused at load when the capability flags promise them). Valid while the library
        /// is loaded.
        #[derive(Clone, Copy, Debug)]
        pub struct Fmi3Functions {
            $(pub $req: $rty,)*
            $(pub $cs: $cty,)*
            $(pub $opt: Option<$oty>,)*
        }

        impl Fmi3Functions {
            /// Resolves every function; the error names the first required one missing. A
            /// Model Exchange only FMU (not `co_simulation`) may lack the Co-Simulation
            /// ones: stand-ins that fail take their place (its instances never call them).
            ///
            /// # Safety
            /// `lib` must be an FMI 3.0 binary whose symbols have the standard's signatures.
            pub unsafe fn load(
                lib: &libloading::Library,
                co_simulation: bool,
            ) -> Result<Self, MissingSymbol> {
                Ok(Fmi3Functions {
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

            /// The optional functions' names.
            pub const OPTIONAL_NAMES: &'static [&'static str] = &[$($oname,)*];
        }
    };
}

function_table3! {
    required {
        get_version: GetVersionFn = "fmi3GetVersion",
        set_debug_logging: SetDebugLoggingFn = "fmi3SetDebugLogging",
        free_instance: FreeInstanceFn = "fmi3FreeInstance",
        enter_initialization_mode: EnterInitializationModeFn = "fmi3EnterInitializationMode",
        exit_initialization_mode: ExitInitializationModeFn = "fmi3ExitInitializationMode",
        terminate: TerminateFn = "fmi3Terminate",
        reset: ResetFn = "fmi3Reset",
        get_float32: GetFloat32Fn = "fmi3GetFloat32",
        get_float64: GetFloat64Fn = "fmi3GetFloat64",
        get_int8: GetInt8Fn = "fmi3GetInt8",
        get_uint8: GetUInt8Fn = "fmi3GetUInt8",
        get_int16: GetInt16Fn = "fmi3GetInt16",
        get_uint16: GetUInt16Fn = "fmi3GetUInt16",
        get_int32: GetInt32Fn = "fmi3GetInt32",
        get_uint32: GetUInt32Fn = "fmi3GetUInt32",
        get_int64: GetInt64Fn = "fmi3GetInt64",
        get_uint64: GetUInt64Fn = "fmi3GetUInt64",
        get_boolean: GetBooleanFn = "fmi3GetBoolean",
        get_string: GetStringFn = "fmi3GetString",
        get_binary: GetBinaryFn = "fmi3GetBinary",
        set_float32: SetFloat32Fn = "fmi3SetFloat32",
        set_float64: SetFloat64Fn = "fmi3SetFloat64",
        set_int8: SetInt8Fn = "fmi3SetInt8",
        set_uint8: SetUInt8Fn = "fmi3SetUInt8",
        set_int16: SetInt16Fn = "fmi3SetInt16",
        set_uint16: SetUInt16Fn = "fmi3SetUInt16",
        set_int32: SetInt32Fn = "fmi3SetInt32",
        set_uint32: SetUInt32Fn = "fmi3SetUInt32",
        set_int64: SetInt64Fn = "fmi3SetInt64",
        set_uint64: SetUInt64Fn = "fmi3SetUInt64",
        set_boolean: SetBooleanFn = "fmi3SetBoolean",
        set_string: SetStringFn = "fmi3SetString",
        set_binary: SetBinaryFn = "fmi3SetBinary",
    }
    co_simulation {
        instantiate_co_simulation: InstantiateCoSimulationFn = "fmi3InstantiateCoSimulation"
            => no_instantiate_co_simulation,
        do_step: DoStepFn = "fmi3DoStep" => no_do_step,
    }
    optional {
        get_fmu_state: GetFmuStateFn = "fmi3GetFMUState",
        set_fmu_state: SetFmuStateFn = "fmi3SetFMUState",
        free_fmu_state: FreeFmuStateFn = "fmi3FreeFMUState",
        serialized_fmu_state_size: SerializedFmuStateSizeFn = "fmi3SerializedFMUStateSize",
        serialize_fmu_state: SerializeFmuStateFn = "fmi3SerializeFMUState",
        deserialize_fmu_state: DeserializeFmuStateFn = "fmi3DeserializeFMUState",
        get_directional_derivative: GetDirectionalDerivativeFn = "fmi3GetDirectionalDerivative",
        enter_configuration_mode: EnterConfigurationModeFn = "fmi3EnterConfigurationMode",
        exit_configuration_mode: ExitConfigurationModeFn = "fmi3ExitConfigurationMode",
    }
}

/// The stand-in `fmi3InstantiateCoSimulation` of a Model Exchange only FMU.
#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn no_instantiate_co_simulation(
    _: fmi2_abi::fmi3::Fmi3String,
    _: fmi2_abi::fmi3::Fmi3String,
    _: fmi2_abi::fmi3::Fmi3String,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: Fmi3Boolean,
    _: *const u32,
    _: usize,
    _: *mut c_void,
    _: fmi2_abi::fmi3::Fmi3LogMessageCallback,
    _: fmi2_abi::fmi3::Fmi3IntermediateUpdateCallback,
) -> Fmi3Instance {
    std::ptr::null_mut()
}

/// The stand-in `fmi3DoStep` of a Model Exchange only FMU.
#[allow(clippy::too_many_arguments)]
unsafe extern "C" fn no_do_step(
    _: Fmi3Instance,
    _: Fmi3Float64,
    _: Fmi3Float64,
    _: Fmi3Boolean,
    _: *mut Fmi3Boolean,
    _: *mut Fmi3Boolean,
    _: *mut Fmi3Boolean,
    _: *mut Fmi3Float64,
) -> RawStatus {
    Fmi3Status::Error as RawStatus
}

/// The Model Exchange functions of an FMI 3.0 binary (FMI 3.0 section 3.2).
#[derive(Clone, Copy, Debug)]
pub struct Fmi3MeFunctions {
    pub instantiate_model_exchange: InstantiateModelExchangeFn,
    pub enter_event_mode: EnterEventModeFn,
    pub update_discrete_states: UpdateDiscreteStatesFn,
    pub enter_continuous_time_mode: EnterContinuousTimeModeFn,
    pub completed_integrator_step: CompletedIntegratorStepFn,
    pub set_time: SetTimeFn,
    pub set_continuous_states: SetContinuousStatesFn,
    pub get_continuous_state_derivatives: GetContinuousStateDerivativesFn,
    pub get_event_indicators: GetEventIndicatorsFn,
    pub get_continuous_states: GetContinuousStatesFn,
    pub get_nominals_of_continuous_states: GetNominalsOfContinuousStatesFn,
    pub get_number_of_event_indicators: GetNumberOfEventIndicatorsFn,
    pub get_number_of_continuous_states: GetNumberOfContinuousStatesFn,
}

impl Fmi3MeFunctions {
    /// Resolves all of them; the error names the first missing one.
    ///
    /// # Safety
    /// `lib` must be an FMI 3.0 binary whose symbols have the standard's signatures.
    pub unsafe fn load(lib: &libloading::Library) -> Result<Self, MissingSymbol> {
        use super::functions::symbol as get;
        Ok(Fmi3MeFunctions {
            instantiate_model_exchange: get(lib, "fmi3InstantiateModelExchange")?,
            enter_event_mode: get(lib, "fmi3EnterEventMode")?,
            update_discrete_states: get(lib, "fmi3UpdateDiscreteStates")?,
            enter_continuous_time_mode: get(lib, "fmi3EnterContinuousTimeMode")?,
            completed_integrator_step: get(lib, "fmi3CompletedIntegratorStep")?,
            set_time: get(lib, "fmi3SetTime")?,
            set_continuous_states: get(lib, "fmi3SetContinuousStates")?,
            get_continuous_state_derivatives: get(lib, "fmi3GetContinuousStateDerivatives")?,
            get_event_indicators: get(lib, "fmi3GetEventIndicators")?,
            get_continuous_states: get(lib, "fmi3GetContinuousStates")?,
            get_nominals_of_continuous_states: get(lib, "fmi3GetNominalsOfContinuousStates")?,
            get_number_of_event_indicators: get(lib, "fmi3GetNumberOfEventIndicators")?,
            get_number_of_continuous_states: get(lib, "fmi3GetNumberOfContinuousStates")?,
        })
    }
}
