//! FMU archives and binaries: the archive, the model description in it, and what only loading
//! the binary shows (the platform's binary named after the modelIdentifier, every FMI 2.0 CS
//! function exported, the version and types platform, instantiation with the GUID). FMI 3.0
//! binaries are checked by [`super::binary3`].

use super::*;

pub(super) fn read_limited(r: impl Read, limit: u64) -> std::io::Result<Vec<u8>> {
    let mut out = Vec::new();
    r.take(limit + 1).read_to_end(&mut out)?;
    if out.len() as u64 > limit {
        return Err(std::io::Error::other(format!("larger than {limit} bytes")));
    }
    Ok(out)
}

/// Validates a `.fmu` archive (or an unpacked FMU folder).
pub fn validate_fmu(path: &Path) -> Vec<String> {
    let mut p = Vec::new();
    let (xml, binary): (String, Option<PathBuf>);
    let tmp = match tempfile::Builder::new().prefix("gos-validate-").tempdir() {
        Ok(t) => t,
        Err(e) => return vec![format!("cannot create a temporary folder: {e}")],
    };
    // FMI 3.0 section 2.5.1 names the platform folder otherwise than FMI 2.0 section 2.3.
    let binary_of = |xml: &str, id: &str| {
        if is_fmi3(xml) {
            binary3::binary_path3(id)
        } else {
            format!("binaries/linux64/{id}.so")
        }
    };
    let id_of = |xml: &str| {
        xmltree::parse(xml, Path::new("modelDescription.xml"))
            .ok()
            .and_then(|r| {
                r.child("CoSimulation")
                    .or(r.child("ModelExchange"))
                    .and_then(|c| c.attr("modelIdentifier").map(str::to_string))
            })
    };
    if path.is_dir() {
        match std::fs::read_to_string(path.join("modelDescription.xml")) {
            Ok(t) => xml = t,
            Err(e) => return vec![format!("modelDescription.xml: {e}")],
        }
        binary = id_of(&xml).map(|id| path.join(binary_of(&xml, &id)));
    } else {
        let file = match std::fs::File::open(path) {
            Ok(f) => f,
            Err(e) => return vec![format!("cannot open: {e}")],
        };
        let mut zip = match zip::ZipArchive::new(file) {
            Ok(z) => z,
            Err(e) => return vec![format!("not a zip archive: {e}")],
        };
        let names: Vec<String> = zip.file_names().map(str::to_string).collect();
        for n in &names {
            if n.contains('\\') {
                p.push(format!("the archive path \"{n}\" contains a backslash"));
            }
        }
        xml = match zip.by_name("modelDescription.xml") {
            Ok(f) => match read_limited(f, MAX_XML_BYTES) {
                Ok(b) => match String::from_utf8(b) {
                    Ok(s) => s,
                    Err(_) => return vec!["modelDescription.xml is not UTF-8".into()],
                },
                Err(e) => return vec![format!("modelDescription.xml: {e}")],
            },
            Err(_) => return vec!["no modelDescription.xml at the root of the archive".into()],
        };
        binary = match id_of(&xml) {
            None => None,
            Some(id) => {
                let want = binary_of(&xml, &id);
                if names.contains(&want) {
                    let out = tmp.path().join(format!("{id}.so"));
                    let r = zip
                        .by_name(&want)
                        .map_err(std::io::Error::other)
                        .and_then(|f| read_limited(f, MAX_BINARY_BYTES))
                        .and_then(|b| std::fs::write(&out, b));
                    match r {
                        Ok(()) => Some(out),
                        Err(e) => {
                            p.push(format!("{want}: {e}"));
                            None
                        }
                    }
                } else {
                    let found: Vec<&String> = names
                        .iter()
                        .filter(|n| n.starts_with("binaries/") && !n.ends_with('/'))
                        .collect();
                    p.push(format!(
                        "no binary {want} for modelIdentifier \"{id}\" ({})",
                        if found.is_empty() {
                            "the archive has no binaries".to_string()
                        } else {
                            format!(
                                "binaries found: {}",
                                found
                                    .iter()
                                    .map(|s| s.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        }
                    ));
                    None
                }
            }
        };
    }
    p.extend(check_model_description(&xml));
    let Some(so) = binary else {
        return p;
    };
    if !so.is_file() {
        p.push(format!("no binary {}", so.display()));
        return p;
    }
    if is_fmi3(&xml) {
        // Instantiated only from a description without problems, with its resources unpacked.
        let md_ok = p.is_empty();
        let resources = if path.is_dir() {
            Some(path.join("resources"))
        } else {
            let dir = tmp.path().join("fmu");
            match crate::import::unzip(path, &dir, crate::import::DEFAULT_UNPACK_LIMIT) {
                Ok(()) => Some(dir.join("resources")),
                Err(e) => {
                    p.push(format!("unpacking: {e}"));
                    None
                }
            }
        };
        binary3::check_binary3(&so, &xml, resources.as_deref(), md_ok, &mut p);
        return p;
    }
    // A Model Exchange only FMU (FMI 2.0 section 3) exports the common and the ME functions.
    let me_only = xmltree::parse(&xml, Path::new("modelDescription.xml"))
        .is_ok_and(|r| r.child("CoSimulation").is_none() && r.child("ModelExchange").is_some());
    let binary_ok = check_binary(&so, me_only, &mut p);
    let md_ok = p.is_empty();
    if binary_ok && md_ok {
        // The master's own loader: unpacks, loads, and instantiates with the GUID.
        match Fmu::load(path) {
            Err(e) => p.push(format!("loading as a master would: {e}")),
            Ok(fmu) => match if me_only {
                fmu.instantiate_me("validate", LogLevel::Quiet, Default::default())
            } else {
                fmu.instantiate("validate", LogLevel::Quiet)
            } {
                Ok(inst) => drop(inst),
                Err(e) => p.push(format!(
                    "fmi2Instantiate with the model description's GUID failed: {e}"
                )),
            },
        }
    }
    p
}

/// The binary's exported functions and version strings; true if instantiation can be tried.
fn check_binary(so: &Path, me_only: bool, p: &mut Vec<String>) -> bool {
    // SAFETY: loading an FMU binary runs its initialisers, as any master does.
    let lib = match unsafe { libloading::Library::new(so) } {
        Ok(l) => l,
        Err(e) => {
            let reason = std::error::Error::source(&e)
                .map(|s| format!(": {s}"))
                .unwrap_or_default();
            let hint = if reason.contains("undefined symbol: Py")
                || reason.contains("undefined symbol: _Py")
            {
                " (the FMU needs libpython: pass --preload with the path of libpython3.x.so)"
            } else {
                ""
            };
            p.push(format!("the binary cannot be loaded: {e}{reason}{hint}"));
            return false;
        }
    };
    // Every function must be exported, supported or not (FMI 2.0 sections 2.1 and 4.2).
    let mut missing = crate::import::missing_functions(&lib);
    if me_only {
        missing.retain(|f| !crate::import::CO_SIMULATION_FUNCTIONS.contains(f));
        missing.extend(crate::import::Fmi2MeFunctions::NAMES.iter().filter(|f| {
            // SAFETY: only looked up, never called through this type.
            unsafe { lib.get::<unsafe extern "C" fn()>(format!("{f}\0").as_bytes()) }.is_err()
        }));
    }
    if !missing.is_empty() {
        p.push(format!(
            "the binary does not export {} (FMI 2.0 requires every function, supported or not)",
            missing.join(", ")
        ));
    }
    type StrFn = unsafe extern "C" fn() -> *const c_char;
    for (f, want) in [
        ("fmi2GetVersion", "2.0"),
        ("fmi2GetTypesPlatform", "default"),
    ] {
        // SAFETY: both functions take nothing and return a static C string (FMI 2.0 2.1.4).
        let got = unsafe {
            lib.get::<StrFn>(format!("{f}\0").as_bytes())
                .ok()
                .map(|g| g())
                .filter(|s| !s.is_null())
                .map(|s| CStr::from_ptr(s).to_string_lossy().into_owned())
        };
        match got {
            Some(v) if v == want => {}
            Some(v) => p.push(format!("{f}() returns \"{v}\", expected \"{want}\"")),
            None if missing.contains(&f) => {}
            None => p.push(format!("{f}() returns NULL")),
        }
    }
    missing.is_empty()
}

// ---------------------------------------------------------------------------------------------
// Systems
