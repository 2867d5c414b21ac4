//! The importer side of FMI 2.0: loading an FMU and calling it.
//!
//! - `archive`: unpacking `.fmu`/`.ssp` zips safely (path checks, a byte limit).
//! - [`model_description`]: the modelDescription.xml parser.
//! - `functions`: the binary's FMI functions, resolved as the `fmi2_abi` types.
//! - `load`: [`Fmu::load`] (unpack, parse, load, check) and [`preload_library`].
//! - `logger`: the `fmi2CallbackLogger` the master hands to FMUs (C shim `logger.c`).
//! - `instance`: the safe API of one instance ([`Instance`], [`FmuState`]).

mod archive;
mod functions;
mod functions3;
mod instance;
mod load;
mod logger;
pub mod model_description;
pub mod model_description3;

pub(crate) use archive::unzip;
pub use archive::{parse_size, remove_unpacked, LoadOptions, DEFAULT_UNPACK_LIMIT};
pub(crate) use functions::{missing_functions, CO_SIMULATION_FUNCTIONS};
pub use functions::{Fmi2Functions, Fmi2MeFunctions, MissingSymbol};
pub use functions3::Fmi3Functions;
pub use instance::{EventRow, FmuState, Instance, InterfaceType, MeOptions, PreparedReals, Solver};
pub use load::{preload_library, preloaded, Fmu};
pub use logger::LogLevel;
pub use model_description::{ModelDescription, ModelExchange, ScalarVariable};
