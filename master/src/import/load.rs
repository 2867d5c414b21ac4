//! Loading an FMU: unpack, parse the model description, load the binary, resolve its
//! functions and check what the master relies on.

use super::archive::{
    fmu_entry_needed, list_files, register_unpacked, unregister_unpacked, unzip_filtered,
    LoadOptions,
};
use super::functions::{
    missing_functions, Fmi2Functions, Fmi2MeFunctions, CO_SIMULATION_FUNCTIONS, REQUIRED_FUNCTIONS,
    SERIALIZE_FUNCTIONS, STATE_FUNCTIONS,
};
use super::functions3::{Fmi3Functions, Fmi3MeFunctions};
use super::logger::LogLevel;
use super::model_description::ModelDescription;
use crate::error::{Error, Result};
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// Loads a shared library with `RTLD_GLOBAL` and keeps it loaded for the life of the process,
/// so that FMUs loaded afterwards can resolve its symbols (pythonfmu FMUs need libpython).
pub fn preload_library(path: &Path) -> Result<()> {
    use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: running the library's initialisers is what the user asked for.
    let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| Error::archive(path, format!("cannot preload the library: {e}")))?;
    // Deliberately never unloaded: FMUs may hold pointers into it until the process ends.
    std::mem::forget(lib);
    PRELOADED
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .push(path.to_path_buf());
    Ok(())
}

/// What [`preload_library`] loaded, in order (isolated instances' processes load them too).
static PRELOADED: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

/// The libraries [`preload_library`] loaded so far.
pub fn preloaded() -> Vec<PathBuf> {
    PRELOADED.lock().unwrap_or_else(|p| p.into_inner()).clone()
}

/// A loaded FMU: its unpacked files, model description and binary. Shared (via `Arc`) by all
/// its instances; the binary stays loaded while any instance lives.
pub struct Fmu {
    /// The `.fmu` file (or folder) it was loaded from.
    pub path: PathBuf,
    /// The parsed model description.
    pub md: ModelDescription,
    /// FMI 2.0 CS functions the binary does not export (only ones the master can do
    /// without: it warns once at the first instantiation, and a call is an error).
    pub missing_functions: Vec<&'static str>,
    warned_missing: AtomicBool,
    pub(super) fns2: Option<Fmi2Functions>,
    /// FMI 2.0 Model Exchange: its functions, if the FMU declares `<ModelExchange>` (with the
    /// binary of the Co-Simulation one) and exports them all.
    pub(super) fns_me: Option<Fmi2MeFunctions>,
    /// FMI 3.0: the functions (then `fns2` is `None`).
    pub(super) fns3: Option<Fmi3Functions>,
    /// FMI 3.0 Model Exchange functions (from the same binary as the Co-Simulation ones).
    pub(super) fns_me3: Option<Fmi3MeFunctions>,
    /// FMI 3.0: per scalar-view value reference, the type and FMI 3.0 value reference of a
    /// scalar variable (`None` for an array element): what a step's get and set calls look
    /// up, kept compact.
    pub(super) scalars3: Vec<Option<(fmi2_abi::fmi3::Fmi3Type, u32)>>,
    /// FMI 3.0: the resources folder path handed to `fmi3InstantiateCoSimulation`.
    pub(super) resource_path: CString,
    pub(super) resource_uri: CString,
    /// FMI 3.0: the text of modelDescription.xml, from which [`Fmu::configured`] makes the
    /// scalar view of other structural parameter values.
    md_text: Option<String>,
    /// FMI 3.0: the structural parameters (FMI 3.0 value reference, value) that every instance
    /// gets in Configuration Mode; `md` has the arrays' sizes they give.
    pub(super) structural: Vec<(u32, i128)>,
    // Field order matters: the library is unloaded before its folder is deleted.
    _lib: Arc<libloading::Library>,
    dir: Option<tempfile::TempDir>,
    /// A configured FMU: the loaded one whose files it uses.
    _base: Option<Arc<Fmu>>,
    root: PathBuf,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if self.dir.is_some() {
            unregister_unpacked(&self.root);
        }
    }
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.path)
            .field("model", &self.md.model_name)
            .finish()
    }
}

/// Opens an FMU binary; `rel` names it inside the FMU in the error, with the loader's reason.
fn open_library(path: &Path, so: &Path, rel: &str) -> Result<libloading::Library> {
    // SAFETY: loading an FMU binary runs its initialisers; that is the point of a master.
    unsafe { libloading::Library::new(so) }.map_err(|e| {
        // libloading keeps the loader's reason (e.g. an undefined symbol) in the source.
        let reason = std::error::Error::source(&e)
            .map(|s| format!(": {s}"))
            .unwrap_or_default();
        let hint = if reason.contains("undefined symbol: Py") {
            " (the FMU needs libpython: pass --preload with the path of libpython3.x.so)"
        } else {
            ""
        };
        Error::archive(path, format!("cannot load {rel}: {e}{reason}{hint}"))
    })
}

/// The absolute path of an unpacked FMU's `resources` folder.
fn resources_dir(root: &Path) -> PathBuf {
    std::fs::canonicalize(root)
        .unwrap_or(root.to_path_buf())
        .join("resources")
}

impl Fmu {
    /// Loads a `.fmu` archive (unzipped into a private temporary folder) or an already
    /// unpacked FMU folder, with the default [`LoadOptions`].
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
        Fmu::load_with(path, &LoadOptions::default())
    }

    /// [`Fmu::load`] with the given options (the unpack limit).
    pub fn load_with(path: &Path, opts: &LoadOptions) -> Result<Arc<Fmu>> {
        if !path.exists() {
            return Err(Error::archive(path, "no such file"));
        }
        let mut entries = None;
        let (dir, root) = if path.is_dir() {
            (None, path.to_path_buf())
        } else {
            let dir = tempfile::Builder::new()
                .prefix("gos-fmu-")
                .tempdir()
                .map_err(|e| Error::io(std::env::temp_dir(), e))?;
            register_unpacked(dir.path());
            entries = Some(unzip_filtered(
                path,
                dir.path(),
                opts.unpack_limit,
                fmu_entry_needed,
            )?);
            let root = dir.path().to_path_buf();
            (Some(dir), root)
        };
        let md_path = root.join("modelDescription.xml");
        if !md_path.is_file() {
            return Err(Error::archive(path, "no modelDescription.xml in the FMU"));
        }
        let text = std::fs::read_to_string(&md_path).map_err(|e| Error::io(&md_path, e))?;
        // Errors name the FMU and the file inside it.
        let md = ModelDescription::parse(&text, &path.join("modelDescription.xml"))?;
        let md_text = md.is_fmi3().then_some(text);
        let id = &md.co_simulation.model_identifier;
        // FMI 3.0 section 2.5.1.4: binaries/<platform tuple>; FMI 2.0: binaries/linux64.
        let platform = if md.is_fmi3() {
            "x86_64-linux"
        } else {
            "linux64"
        };
        let bin_dir = root.join("binaries").join(platform);
        let so = bin_dir.join(format!("{id}.so"));
        if !so.is_file() {
            // From the zip: other platforms' binaries are not unpacked.
            let mut found: Vec<String> = match &entries {
                Some(names) => names
                    .iter()
                    .filter(|n| n.starts_with("binaries/") && !n.ends_with('/'))
                    .cloned()
                    .collect(),
                None => {
                    let mut found = Vec::new();
                    list_files(&root, &root.join("binaries"), &mut found);
                    found
                }
            };
            found.sort();
            let found = if found.is_empty() {
                "no binaries at all".to_string()
            } else {
                format!("binaries found: {}", found.join(", "))
            };
            return Err(Error::archive(
                path,
                format!(
                    "no binary binaries/{platform}/{id}.so for modelIdentifier \"{id}\" ({found})"
                ),
            ));
        }
        let lib = open_library(path, &so, &format!("binaries/{platform}/{id}.so"))?;
        if let Some(text) = md_text {
            return Fmu::load3(path, md, text, lib, dir, root);
        }
        let mut absent = missing_functions(&lib);
        if !md.has_co_simulation {
            absent.retain(|f| !CO_SIMULATION_FUNCTIONS.contains(f));
        }
        let cs = &md.co_simulation;
        // Refused: what the master calls in every run, and the FMU-state functions the
        // capability flags promise (the master relies on the flags).
        let needed = |f: &str| {
            (REQUIRED_FUNCTIONS.contains(&f) && !CO_SIMULATION_FUNCTIONS.contains(&f))
                || (md.has_co_simulation && f == "fmi2DoStep")
                || (cs.can_get_and_set_fmu_state && STATE_FUNCTIONS.contains(&f))
                || (cs.can_serialize_fmu_state && SERIALIZE_FUNCTIONS.contains(&f))
        };
        let refused: Vec<&str> = absent.iter().copied().filter(|f| needed(f)).collect();
        if !refused.is_empty() {
            return Err(Error::archive(
                path,
                format!(
                    "binaries/linux64/{id}.so does not export the function {}{} (needed by the master{})",
                    refused[0],
                    if refused.len() > 1 {
                        format!(" (nor {})", refused[1..].join(", "))
                    } else {
                        String::new()
                    },
                    if refused.iter().any(|f| !REQUIRED_FUNCTIONS.contains(f)) {
                        "; the modelDescription declares canGetAndSetFMUstate/canSerializeFMUstate"
                    } else {
                        ""
                    }
                ),
            ));
        }
        // SAFETY: the binary claims to be an FMI 2.0 FMU; symbols are typed by the standard.
        let fns = unsafe { Fmi2Functions::load_for(&lib, md.has_co_simulation) }
            .map_err(|e| Error::archive(path, format!("binaries/linux64/{id}.so: {e}")))?;
        // The ME functions come from the same binary only if both elements name it.
        let fns_me = match &md.model_exchange {
            Some(me) if me.model_identifier == *id => {
                // SAFETY: as above.
                match unsafe { Fmi2MeFunctions::load(&lib) } {
                    Ok(f) => Some(f),
                    Err(e) if !md.has_co_simulation => {
                        return Err(Error::archive(
                            path,
                            format!("binaries/linux64/{id}.so: {e} (a Model Exchange FMU)"),
                        ))
                    }
                    Err(_) => None,
                }
            }
            _ => None,
        };
        // SAFETY: fmi2GetVersion returns a static C string.
        let version = unsafe { CStr::from_ptr((fns.get_version)()) }
            .to_string_lossy()
            .into_owned();
        if !version.starts_with("2.") {
            return Err(Error::archive(
                path,
                format!("binaries/linux64/{id}.so reports fmi2GetVersion() = \"{version}\", expected 2.0"),
            ));
        }
        let abs = resources_dir(&root);
        let uri = format!("file://{}", percent_encode(&abs.to_string_lossy()));
        Ok(Arc::new(Fmu {
            path: path.to_path_buf(),
            md,
            missing_functions: absent,
            warned_missing: AtomicBool::new(false),
            fns2: Some(fns),
            fns_me,
            fns3: None,
            fns_me3: None,
            scalars3: Vec::new(),
            resource_path: CString::default(),
            resource_uri: CString::new(uri).expect("paths have no NUL"),
            md_text: None,
            structural: Vec::new(),
            _lib: Arc::new(lib),
            dir,
            _base: None,
            root,
        }))
    }

    /// The FMI 2.0 functions (an FMI 3.0 FMU's instances never call this).
    #[inline]
    pub(super) fn fns(&self) -> &Fmi2Functions {
        self.fns2
            .as_ref()
            .expect("FMI 2.0 functions of an FMI 3.0 FMU")
    }

    /// True for an FMI 3.0 FMU.
    pub fn is_fmi3(&self) -> bool {
        self.fns3.is_some()
    }

    /// Loads the binary of an FMI 3.0 FMU whose model description is parsed.
    fn load3(
        path: &Path,
        md: ModelDescription,
        md_text: String,
        lib: libloading::Library,
        dir: Option<tempfile::TempDir>,
        root: PathBuf,
    ) -> Result<Arc<Fmu>> {
        let id = md.co_simulation.model_identifier.clone();
        // SAFETY: the model description says FMI 3.0; symbols are typed by the standard.
        let fns = unsafe { Fmi3Functions::load(&lib, md.has_co_simulation) }
            .map_err(|e| Error::archive(path, format!("binaries/x86_64-linux/{id}.so: {e}")))?;
        let fns_me3 = match &md.model_exchange {
            Some(me) if me.model_identifier == id => {
                // SAFETY: as above.
                match unsafe { Fmi3MeFunctions::load(&lib) } {
                    Ok(f) => Some(f),
                    Err(e) if !md.has_co_simulation => {
                        return Err(Error::archive(
                            path,
                            format!("binaries/x86_64-linux/{id}.so: {e} (a Model Exchange FMU)"),
                        ))
                    }
                    Err(_) => None,
                }
            }
            _ => None,
        };
        let cs = &md.co_simulation;
        let promised = |f: &str| {
            (cs.can_get_and_set_fmu_state
                && ["fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState"].contains(&f))
                || (cs.can_serialize_fmu_state
                    && [
                        "fmi3SerializedFMUStateSize",
                        "fmi3SerializeFMUState",
                        "fmi3DeserializeFMUState",
                    ]
                    .contains(&f))
        };
        let absent: Vec<&'static str> = Fmi3Functions::OPTIONAL_NAMES
            .iter()
            .copied()
            .filter(|name| {
                let sym = format!("{name}\0");
                // SAFETY: only looked up, never called through this type.
                unsafe { lib.get::<unsafe extern "C" fn()>(sym.as_bytes()) }.is_err()
            })
            .collect();
        if let Some(f) = absent.iter().find(|f| promised(f)) {
            return Err(Error::archive(
                path,
                format!(
                    "binaries/x86_64-linux/{id}.so does not export the function {f} (needed by \
                     the master; the modelDescription declares canGetAndSetFMUState/canSerializeFMUState)"
                ),
            ));
        }
        // SAFETY: fmi3GetVersion returns a static C string.
        let version = unsafe { CStr::from_ptr((fns.get_version)()) }
            .to_string_lossy()
            .into_owned();
        if !version.starts_with("3.") {
            return Err(Error::archive(
                path,
                format!("binaries/x86_64-linux/{id}.so reports fmi3GetVersion() = \"{version}\", expected 3.0"),
            ));
        }
        // FMI 3.0 section 2.3.1: resourcePath is an absolute file path ending in a separator.
        let abs = resources_dir(&root);
        let resource_path = format!("{}/", abs.display());
        let uri = format!("file://{}", percent_encode(&abs.to_string_lossy()));
        let scalars3 = scalars3(&md);
        Ok(Arc::new(Fmu {
            path: path.to_path_buf(),
            md,
            missing_functions: absent,
            warned_missing: AtomicBool::new(true),
            fns2: None,
            fns_me: None,
            fns3: Some(fns),
            fns_me3,
            scalars3,
            resource_path: CString::new(resource_path)
                .map_err(|_| Error::archive(path, "the FMU's path contains NUL"))?,
            resource_uri: CString::new(uri).expect("paths have no NUL"),
            md_text: Some(md_text),
            structural: Vec::new(),
            _lib: Arc::new(lib),
            dir,
            _base: None,
            root,
        }))
    }

    /// This FMI 3.0 FMU with the structural parameters `values` (FMI 3.0 value reference,
    /// value; later ones win) in place of their start values: its scalar view has the arrays'
    /// new sizes, and its instances get the values in Configuration Mode (FMI 3.0 section
    /// 2.3.3) before anything else. The same binary and files; an error names the FMU, the
    /// parameter and the value that does not fit.
    pub fn configured(self: &Arc<Self>, values: &[(u32, i128)]) -> Result<Arc<Fmu>> {
        let Some(text) = &self.md_text else {
            return Err(Error::archive(
                &self.path,
                "structural parameters are FMI 3.0 only",
            ));
        };
        let mut all = self.structural.clone();
        for &(vr, x) in values {
            all.retain(|&(r, _)| r != vr);
            all.push((vr, x));
        }
        let md = ModelDescription::parse_configured(
            text,
            &self.path.join("modelDescription.xml"),
            &all,
        )?;
        Ok(Arc::new(Fmu {
            path: self.path.clone(),
            scalars3: scalars3(&md),
            md,
            missing_functions: self.missing_functions.clone(),
            warned_missing: AtomicBool::new(true),
            fns2: self.fns2,
            fns_me: self.fns_me,
            fns3: self.fns3,
            fns_me3: self.fns_me3,
            resource_path: self.resource_path.clone(),
            resource_uri: self.resource_uri.clone(),
            md_text: self.md_text.clone(),
            structural: all,
            _lib: self._lib.clone(),
            dir: None,
            _base: Some(self._base.clone().unwrap_or_else(|| self.clone())),
            root: self.root.clone(),
        }))
    }

    /// FMI 3.0: the structural parameters (FMI 3.0 value reference, value) set in
    /// Configuration Mode by [`Fmu::configured`] (empty: the start values).
    pub fn structural_values(&self) -> &[(u32, i128)] {
        &self.structural
    }

    /// The folder the FMU is unpacked in.
    pub fn root(&self) -> &Path {
        let _ = &self.dir;
        &self.root
    }

    /// The resource location URI handed to `fmi2Instantiate` (`file:///abs/path/resources`).
    pub fn resource_uri(&self) -> &str {
        self.resource_uri.to_str().unwrap_or("")
    }

    /// Warns once per loaded FMU about the functions its binary lacks.
    pub(super) fn warn_missing(&self, level: LogLevel) {
        if self.missing_functions.is_empty()
            || level == LogLevel::Quiet
            || self.warned_missing.swap(true, Ordering::Relaxed)
        {
            return;
        }
        log::warn!(
            target: "master",
            "{}: binaries/linux64/{}.so does not export {} (not conforming to FMI 2.0, \
             whose fmi2Functions.h declares all of them; the master goes on without them)",
            self.path.display(),
            self.md.co_simulation.model_identifier,
            self.missing_functions.join(", ")
        );
    }
}

/// Per scalar-view value reference, the type and FMI 3.0 value reference of a scalar.
fn scalars3(md: &ModelDescription) -> Vec<Option<(fmi2_abi::fmi3::Fmi3Type, u32)>> {
    md.variables
        .iter()
        .map(|v| v.fmi3.as_ref().filter(|e| e.len == 1).map(|e| (e.ty, e.vr)))
        .collect()
}

fn percent_encode(path: &str) -> String {
    let mut out = String::with_capacity(path.len());
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}
