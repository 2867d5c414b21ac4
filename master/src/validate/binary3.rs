//! FMI 3.0 binaries: what only loading the binary shows. Every FMI 3.0 function is exported
//! (the lists of `fmi2_abi::fmi3::names`), `fmi3GetVersion` says "3.0", and
//! `fmi3InstantiateCoSimulation` (of a Model Exchange only FMU `fmi3InstantiateModelExchange`)
//! accepts the model description's instantiationToken.

use super::*;
use fmi2_abi::fmi3::functions::{
    FreeInstanceFn, GetVersionFn, InstantiateCoSimulationFn, InstantiateModelExchangeFn,
};
use fmi2_abi::fmi3::{names, Fmi3InstanceEnvironment, Fmi3String, FMI3_FALSE};
use fmi2_abi::RawStatus;
use std::ffi::CString;

/// The archive path of an FMI 3.0 binary for this platform (FMI 3.0 section 2.5.1).
pub(super) fn binary_path3(id: &str) -> String {
    format!("binaries/x86_64-linux/{id}.so")
}

/// A `<CoSimulation>` capability flag of the description is "true" (or "1").
fn flag(cs: Option<&Element>, name: &str) -> bool {
    cs.and_then(|c| c.attr(name))
        .is_some_and(|v| matches!(v.trim(), "true" | "1"))
}

/// The binary's exported functions and version; then, if nothing a run needs is missing and
/// `instantiate` holds, one instantiation with the token and `resources`.
pub(super) fn check_binary3(
    so: &Path,
    xml: &str,
    resources: Option<&Path>,
    instantiate: bool,
    p: &mut Vec<String>,
) {
    let Ok(root) = xmltree::parse(xml, Path::new("modelDescription.xml")) else {
        return;
    };
    // A Model Exchange only FMU's flags are on <ModelExchange> (FMI 3.0 section 3.3).
    let me_only = root.child("CoSimulation").is_none();
    let cs = root.child("CoSimulation").or(root.child("ModelExchange"));
    // SAFETY: loading an FMU binary runs its initialisers, as any master does.
    let lib = match unsafe { libloading::Library::new(so) } {
        Ok(l) => l,
        Err(e) => {
            let reason = std::error::Error::source(&e)
                .map(|s| format!(": {s}"))
                .unwrap_or_default();
            p.push(format!("the binary cannot be loaded: {e}{reason}"));
            return;
        }
    };
    let exported = |name: &str| {
        // SAFETY: only looked up, never called through this type.
        unsafe { lib.get::<unsafe extern "C" fn()>(format!("{name}\0").as_bytes()) }.is_ok()
    };
    let missing = |list: &[&'static str]| -> Vec<&'static str> {
        list.iter().copied().filter(|n| !exported(n)).collect()
    };
    let state = flag(cs, "canGetAndSetFMUState");
    let serialize = flag(cs, "canSerializeFMUState");
    let mut needed = missing(names::CO_SIMULATION);
    let mut rest = missing(names::OTHER);
    let mut promised = Vec::new();
    for (list, declared, attr) in [
        (names::FMU_STATE, state, "canGetAndSetFMUState"),
        (
            names::SERIALIZE_FMU_STATE,
            serialize,
            "canSerializeFMUState",
        ),
    ] {
        let m = missing(list);
        if declared && !m.is_empty() {
            promised.push((m, attr));
        } else {
            rest.extend(m);
        }
    }
    if !needed.is_empty() {
        p.push(format!(
            "the binary does not export {} (every Co-Simulation FMU needs them, FMI 3.0 sections 2.3 and 4.2)",
            needed.join(", ")
        ));
    }
    for (m, attr) in &promised {
        p.push(format!(
            "the binary does not export {}, which {attr}=\"true\" promises (FMI 3.0 section 2.3)",
            m.join(", ")
        ));
        needed.extend(m);
    }
    if !rest.is_empty() {
        p.push(format!(
            "the binary does not export {} (FMI 3.0 section 2.2.1: every function is exported, supported or not; fmpy does not load such a binary)",
            rest.join(", ")
        ));
    }
    // SAFETY: fmi3GetVersion takes nothing and returns a static C string (FMI 3.0 2.3.1).
    let version = unsafe {
        lib.get::<GetVersionFn>(b"fmi3GetVersion\0")
            .ok()
            .map(|g| g())
            .filter(|s| !s.is_null())
            .map(|s| CStr::from_ptr(s).to_string_lossy().into_owned())
    };
    match version {
        Some(v) if v.starts_with("3.") => {}
        Some(v) => p.push(format!(
            "fmi3GetVersion() returns \"{v}\", expected \"3.0\""
        )),
        None if needed.contains(&"fmi3GetVersion") => {}
        None => p.push("fmi3GetVersion() returns NULL".into()),
    }
    if !needed.is_empty() || !instantiate {
        return;
    }
    let token = root.attr("instantiationToken").unwrap_or("");
    if let Err(why) = instantiate3(&lib, token, resources, me_only) {
        let f = if me_only {
            "fmi3InstantiateModelExchange"
        } else {
            "fmi3InstantiateCoSimulation"
        };
        p.push(format!(
            "{f} with the model description's instantiationToken failed: {why}"
        ));
    }
}

/// Collects the FMU's log messages during the instantiation (the environment is a
/// `Vec<String>`).
unsafe extern "C" fn collect_log(
    env: Fmi3InstanceEnvironment,
    _status: RawStatus,
    category: Fmi3String,
    message: Fmi3String,
) {
    let text = |s: Fmi3String| {
        if s.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings valid during the call.
            unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the `Vec<String>` that `instantiate3` passed and still owns.
    let log = unsafe { &mut *(env as *mut Vec<String>) };
    log.push(format!("[{}] {}", text(category), text(message)));
}

/// One `fmi3InstantiateCoSimulation` (no event mode, no early return, no intermediate
/// variables), or `fmi3InstantiateModelExchange` if `me`, and `fmi3FreeInstance`.
fn instantiate3(
    lib: &libloading::Library,
    token: &str,
    resources: Option<&Path>,
    me: bool,
) -> Result<(), String> {
    // SAFETY: the symbols exist (checked by the caller) with the standard's signatures.
    let (inst_fn, me_fn, free_fn) = unsafe {
        (
            *lib.get::<InstantiateCoSimulationFn>(b"fmi3InstantiateCoSimulation\0")
                .map_err(|e| e.to_string())?,
            *lib.get::<InstantiateModelExchangeFn>(b"fmi3InstantiateModelExchange\0")
                .map_err(|e| e.to_string())?,
            *lib.get::<FreeInstanceFn>(b"fmi3FreeInstance\0")
                .map_err(|e| e.to_string())?,
        )
    };
    let c = |s: &str| CString::new(s).map_err(|_| format!("{s:?} contains a NUL byte"));
    let name = c("validate")?;
    let token_c = c(token)?;
    // FMI 3.0 section 2.3.1: an absolute path of the resources folder with a trailing separator.
    let res = resources
        .map(|r| format!("{}/", r.display()))
        .map(|r| c(&r))
        .transpose()?;
    let mut log: Vec<String> = Vec::new();
    let env = &mut log as *mut Vec<String> as Fmi3InstanceEnvironment;
    let res_ptr = res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr());
    // SAFETY: valid C strings and a logger whose environment outlives the instance.
    let inst = unsafe {
        if me {
            me_fn(
                name.as_ptr(),
                token_c.as_ptr(),
                res_ptr,
                FMI3_FALSE,
                FMI3_FALSE,
                env,
                Some(collect_log),
            )
        } else {
            inst_fn(
                name.as_ptr(),
                token_c.as_ptr(),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                FMI3_FALSE,
                FMI3_FALSE,
                FMI3_FALSE,
                FMI3_FALSE,
                std::ptr::null(),
                0,
                env,
                Some(collect_log),
                None,
            )
        }
    };
    if inst.is_null() {
        return Err(if log.is_empty() {
            "it returned NULL".into()
        } else {
            format!("it returned NULL: {}", log.join("; "))
        });
    }
    // SAFETY: the instance came from this library's fmi3InstantiateCoSimulation.
    unsafe { free_fn(inst) };
    Ok(())
}
