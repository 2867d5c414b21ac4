//! Loading an FMU (unzip, parse, dlopen, resolve) and the safe API of one instance.

use crate::error::{Error, Result};
use crate::md::ModelDescription;
use fmi2::abi::*;
use std::collections::BTreeSet;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fs::File;
use std::io::Read;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// How much of what FMUs log is printed to stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum LogLevel {
    /// Nothing is printed; errors still end up in the error messages.
    Quiet,
    /// Warnings are printed; error messages go into the error of the failing call.
    #[default]
    Normal,
    /// Everything is printed and the FMUs' debug logging is switched on (all categories).
    Verbose,
}

/// Loads a shared library with `RTLD_GLOBAL` and keeps it loaded for the life of the process,
/// so that FMUs loaded afterwards can resolve its symbols (pythonfmu FMUs need libpython).
pub fn preload_library(path: &Path) -> Result<()> {
    use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: running the library's initialisers is what the user asked for.
    let lib = unsafe { Library::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }
        .map_err(|e| Error::archive(path, format!("cannot preload the library: {e}")))?;
    // Deliberately never unloaded: FMUs may hold pointers into it until the process ends.
    std::mem::forget(lib);
    Ok(())
}

/// Default of [`unpack_limit`]: 1 GiB.
pub const DEFAULT_UNPACK_LIMIT: u64 = 1 << 30;

static UNPACK_LIMIT: AtomicU64 = AtomicU64::new(DEFAULT_UNPACK_LIMIT);

/// The most bytes that unpacking one archive (an FMU, or an SSP with its FMUs packed inside)
/// may write to disk. An archive is untrusted input: a small zip can expand to any size.
pub fn unpack_limit() -> u64 {
    UNPACK_LIMIT.load(Ordering::Relaxed)
}

/// Sets [`unpack_limit`] for every archive loaded from now on in this process.
pub fn set_unpack_limit(bytes: u64) {
    UNPACK_LIMIT.store(bytes, Ordering::Relaxed);
}

/// Parses a size such as `1073741824`, `500M`, `2G` or `64k` (binary units) for `--unpack-limit`.
pub fn parse_size(text: &str) -> std::result::Result<u64, String> {
    let t = text.trim();
    let (num, mult) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => {
            let m: u64 = match c.to_ascii_lowercase() {
                'k' => 1 << 10,
                'm' => 1 << 20,
                'g' => 1 << 30,
                't' => 1 << 40,
                _ => return Err(format!("\"{text}\": unknown unit '{c}' (use k, M, G or T)")),
            };
            (&t[..i], m)
        }
        _ => (t, 1),
    };
    let n: u64 = num
        .parse()
        .map_err(|_| format!("\"{text}\" is not a size (bytes, or a number with k, M, G, T)"))?;
    n.checked_mul(mult)
        .ok_or_else(|| format!("\"{text}\" is too large"))
}

/// `n` bytes as a short text (`3.0 GiB`).
fn human(n: u64) -> String {
    const UNITS: [&str; 4] = ["KiB", "MiB", "GiB", "TiB"];
    if n < 1024 {
        return format!("{n} bytes");
    }
    let mut x = n as f64 / 1024.0;
    let mut u = 0;
    while x >= 1024.0 && u + 1 < UNITS.len() {
        x /= 1024.0;
        u += 1;
    }
    format!("{x:.1} {}", UNITS[u])
}

/// The error of an archive that unpacks to more than the limit.
fn too_large(archive: &Path, entry: &str, limit: u64) -> Error {
    Error::archive(
        archive,
        format!(
            "unpacking \"{entry}\" would exceed the unpack limit of {} ({limit} bytes); \
             raise it with --unpack-limit SIZE if the archive is trusted",
            human(limit)
        ),
    )
}

/// Extracts a zip archive into `dest`, refusing entries that would land outside it and
/// stopping with an error once more than [`unpack_limit`] bytes were written.
pub(crate) fn unzip(archive: &Path, dest: &Path) -> Result<()> {
    unzip_filtered(archive, dest, |_| true).map(|_| ())
}

/// What of an FMU a run needs (FMI 2.0, section 2.3: the archive's layout): the model
/// description, this platform's binaries (the FMU's own library and any library shipped next
/// to it) and `resources/`. Documentation, sources, other platforms' binaries and model
/// files stay in the zip.
fn fmu_entry_needed(name: &str) -> bool {
    name == "modelDescription.xml"
        || name.starts_with("binaries/linux64/")
        || name.starts_with("resources/")
}

/// Extracts the entries `keep` selects; returns the names of all entries.
fn unzip_filtered(archive: &Path, dest: &Path, keep: impl Fn(&str) -> bool) -> Result<Vec<String>> {
    let file = File::open(archive).map_err(|e| Error::io(archive, e))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| Error::archive(archive, format!("not a zip archive ({e})")))?;
    let limit = unpack_limit();
    let mut written = 0u64;
    let mut names = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| Error::archive(archive, format!("cannot read zip entry {i}: {e}")))?;
        let raw = entry.name().to_string();
        names.push(raw.clone());
        let rel = PathBuf::from(&raw);
        let safe = !raw.contains('\\')
            && entry.enclosed_name().is_some()
            && rel
                .components()
                .all(|c| matches!(c, Component::Normal(_) | Component::CurDir));
        // Checked for every entry, extracted or not: such an archive is hostile.
        if !safe {
            return Err(Error::archive(
                archive,
                format!("refusing zip entry \"{raw}\": its path leaves the extraction folder"),
            ));
        }
        if !keep(&raw) {
            continue;
        }
        let out = dest.join(&rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
        }
        // The declared size is checked first (cheap, before writing), the bytes really
        // written after: a forged header can understate them.
        if entry.size() > limit - written {
            return Err(too_large(archive, &raw, limit));
        }
        let mut f = File::create(&out).map_err(|e| Error::io(&out, e))?;
        let budget = limit - written;
        let n = std::io::copy(&mut (&mut entry).take(budget + 1), &mut f)
            .map_err(|e| Error::archive(archive, format!("cannot extract \"{raw}\": {e}")))?;
        if n > budget {
            drop(f);
            let _ = std::fs::remove_file(&out);
            return Err(too_large(archive, &raw, limit));
        }
        written += n;
    }
    Ok(names)
}

fn list_files(root: &Path, dir: &Path, out: &mut Vec<String>) {
    if let Ok(rd) = std::fs::read_dir(dir) {
        let mut entries: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                list_files(root, &p, out);
            } else if let Ok(rel) = p.strip_prefix(root) {
                out.push(rel.to_string_lossy().into_owned());
            }
        }
    }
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
    pub(crate) fns: Fmi2Functions,
    resource_uri: CString,
    // Field order matters: the library is unloaded before its folder is deleted.
    _lib: libloading::Library,
    dir: Option<tempfile::TempDir>,
    root: PathBuf,
}

/// Folders of the FMUs this process unpacked and still holds. A process that exits without
/// unwinding (a second interrupt, a step that outlives `--timeout`) runs no destructor, so the
/// exit paths remove them with [`remove_unpacked`].
static UNPACKED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn register_unpacked(dir: &Path) {
    UNPACKED
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .push(dir.to_path_buf());
}

/// Removes the folders of every FMU still unpacked (before `std::process::exit`).
pub fn remove_unpacked() {
    let dirs = std::mem::take(
        &mut *UNPACKED
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner),
    );
    for d in dirs {
        let _ = std::fs::remove_dir_all(d);
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        if self.dir.is_some() {
            UNPACKED
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .retain(|d| *d != self.root);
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

impl Fmu {
    /// Loads a `.fmu` archive (unzipped into a private temporary folder) or an already
    /// unpacked FMU folder.
    pub fn load(path: &Path) -> Result<Arc<Fmu>> {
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
            entries = Some(unzip_filtered(path, dir.path(), fmu_entry_needed)?);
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
        let id = &md.co_simulation.model_identifier;
        let bin_dir = root.join("binaries").join("linux64");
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
                    "no binary binaries/linux64/{id}.so for modelIdentifier \"{id}\" ({found})"
                ),
            ));
        }
        // SAFETY: loading an FMU binary runs its initialisers; that is the point of a master.
        let lib = unsafe { libloading::Library::new(&so) }.map_err(|e| {
            // libloading keeps the loader's reason (e.g. an undefined symbol) in the source.
            let reason = std::error::Error::source(&e)
                .map(|s| format!(": {s}"))
                .unwrap_or_default();
            let hint = if reason.contains("undefined symbol: Py") {
                " (the FMU needs libpython: pass --preload with the path of libpython3.x.so)"
            } else {
                ""
            };
            Error::archive(
                path,
                format!("cannot load binaries/linux64/{id}.so: {e}{reason}{hint}"),
            )
        })?;
        let absent = missing_functions(&lib);
        let cs = &md.co_simulation;
        // Refused: what the master calls in every run, and the FMU-state functions the
        // capability flags promise (the master relies on the flags).
        let needed = |f: &str| {
            REQUIRED_FUNCTIONS.contains(&f)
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
        let fns = unsafe { Fmi2Functions::load(&lib) }
            .map_err(|e| Error::archive(path, format!("binaries/linux64/{id}.so: {e}")))?;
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
        let abs = std::fs::canonicalize(&root)
            .unwrap_or(root.clone())
            .join("resources");
        let uri = format!("file://{}", percent_encode(&abs.to_string_lossy()));
        Ok(Arc::new(Fmu {
            path: path.to_path_buf(),
            md,
            missing_functions: absent,
            warned_missing: AtomicBool::new(false),
            fns,
            resource_uri: CString::new(uri).expect("paths have no NUL"),
            _lib: lib,
            dir,
            root,
        }))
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

    /// Creates a Co-Simulation instance (GUID from the model description).
    pub fn instantiate(self: &Arc<Self>, name: &str, log_level: LogLevel) -> Result<Instance> {
        Instance::new(self.clone(), name, &self.md.guid.clone(), log_level)
    }

    /// Warns once per loaded FMU about the functions its binary lacks.
    fn warn_missing(&self, level: LogLevel) {
        if self.missing_functions.is_empty()
            || level == LogLevel::Quiet
            || self.warned_missing.swap(true, Ordering::Relaxed)
        {
            return;
        }
        eprintln!(
            "warning: {}: binaries/linux64/{}.so does not export {} (not conforming to FMI 2.0, \
             whose fmi2Functions.h declares all of them; the master goes on without them)",
            self.path.display(),
            self.md.co_simulation.model_identifier,
            self.missing_functions.join(", ")
        );
    }

    /// Like [`Fmu::instantiate`] but with an explicit GUID (tests of GUID checks).
    pub fn instantiate_with_guid(
        self: &Arc<Self>,
        name: &str,
        guid: &str,
        log_level: LogLevel,
    ) -> Result<Instance> {
        Instance::new(self.clone(), name, guid, log_level)
    }
}

/// The functions every run calls (`fmi2Instantiate` to `fmi2FreeInstance`).
const REQUIRED_FUNCTIONS: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2DoStep",
];
const STATE_FUNCTIONS: &[&str] = &["fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate"];
const SERIALIZE_FUNCTIONS: &[&str] = &[
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
];

/// The FMI 2.0 Co-Simulation functions (all 34 of `fmi2Functions.h`) that `lib` lacks.
/// The FMI 2.0 CS functions (of all 34) the library does not export.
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

/// Where an instance's log messages go (the logger's `componentEnvironment`).
pub(crate) struct LogSink {
    name: String,
    level: LogLevel,
    /// Messages of status Discard/Error/Fatal, kept for the error message of the failing call.
    errors: Mutex<Vec<String>>,
}

impl LogSink {
    /// A boxed sink, registered as live until it is dropped.
    fn new(name: &str, level: LogLevel) -> Box<LogSink> {
        let sink = Box::new(LogSink {
            name: name.to_string(),
            level,
            errors: Mutex::new(Vec::new()),
        });
        live_sinks().insert(&*sink as *const LogSink as usize);
        sink
    }

    fn take_errors(&self) -> Vec<String> {
        std::mem::take(&mut *self.errors.lock().unwrap_or_else(|p| p.into_inner()))
    }
}

impl Drop for LogSink {
    fn drop(&mut self) {
        live_sinks().remove(&(self as *const LogSink as usize));
    }
}

/// Addresses of the sinks of the live instances: the only `componentEnvironment` values the
/// logger dereferences. Held while a message is handled, so a sink cannot be freed meanwhile.
fn live_sinks() -> std::sync::MutexGuard<'static, BTreeSet<usize>> {
    static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());
    LIVE.lock().unwrap_or_else(|p| p.into_inner())
}

unsafe extern "C" {
    fn gos_master_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
    fn gos_master_calloc(nobj: usize, size: usize) -> *mut c_void;
    fn gos_master_free(obj: *mut c_void);
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: non-null C strings handed over by the FMU or the C logger.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Set once a foreign environment pointer was seen (warned about once per process).
static FOREIGN_ENV_SEEN: AtomicBool = AtomicBool::new(false);

/// Receives every formatted message from `logger.c`.
#[unsafe(no_mangle)]
extern "C" fn gos_master_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    text: *const c_char,
) {
    // Never unwind into C.
    let _ = std::panic::catch_unwind(|| {
        let status = Fmi2Status::from_raw(status).unwrap_or(Fmi2Status::Fatal);
        let text = lossy(text);
        let category = lossy(category);
        let live = live_sinks();
        if !live.contains(&(env as usize)) {
            // NULL, or a pointer the master never handed out (a non-conforming FMU): never
            // dereferenced; the message is attributed by the instance name the FMU gave.
            if !env.is_null() && !FOREIGN_ENV_SEEN.swap(true, Ordering::Relaxed) {
                eprintln!(
                    "warning: instance \"{}\" called the logger with a componentEnvironment \
                     the master never gave ({env:p}); its messages are shown by instance name",
                    lossy(instance)
                );
            }
            if status >= Fmi2Status::Warning {
                eprintln!("[{}] {}: {text}", lossy(instance), status.name());
            }
            return;
        }
        // SAFETY: env is the LogSink box of a live instance (registered in LogSink::new, and
        // the registry's lock, held here, keeps it from being dropped meanwhile).
        let sink = unsafe { &*(env as *const LogSink) };
        let show = match sink.level {
            LogLevel::Quiet => false,
            // Errors are not printed: they go into the error message of the failing call.
            LogLevel::Normal => status == Fmi2Status::Warning,
            LogLevel::Verbose => true,
        };
        if show {
            eprintln!("[{}] {} {category}: {text}", sink.name, status.name());
        }
        if status >= Fmi2Status::Discard {
            let mut e = sink.errors.lock().unwrap_or_else(|p| p.into_inner());
            if e.len() >= 16 {
                e.remove(0);
            }
            e.push(text);
        }
    });
}

/// An FMU state held by the FMU (`fmi2GetFMUstate`); free it with [`Instance::free_fmu_state`].
#[derive(Debug)]
pub struct FmuState {
    ptr: Fmi2FmuState,
    owner: usize,
}

// SAFETY: an FMU state is an opaque token; it is only used through its owning instance.
unsafe impl Send for FmuState {}

/// One Co-Simulation instance. All calls take `&mut self`: an FMI component may be used from
/// any thread, but never concurrently. Dropping it calls `fmi2Terminate` (if initialized)
/// and `fmi2FreeInstance`.
pub struct Instance {
    fmu: Arc<Fmu>,
    c: Fmi2Component,
    name: String,
    time: f64,
    initialized: bool,
    terminated: bool,
    /// A call returned Error or Fatal: only fmi2FreeInstance is left to call.
    failed: bool,
    /// A call returned Fatal: the standard allows no further call, not even fmi2FreeInstance.
    fatal: bool,
    /// Relative tolerance for `fmi2SetupExperiment` (the DefaultExperiment's unless set).
    tolerance: Option<f64>,
    /// An FMU state was taken or set: an earlier state may be restored, so steps must not be
    /// committed (`noSetFMUStatePriorToCurrentPoint` false).
    may_restore: bool,
    // Both must outlive the component: FMUs may keep the pointers (FMI 2.0 allows it).
    _callbacks: Box<Fmi2CallbackFunctions>,
    log: Box<LogSink>,
}

// SAFETY: FMI 2.0 allows calling a component from another thread than the one that created it;
// `&mut self` on every call rules out concurrent use.
unsafe impl Send for Instance {}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("time", &self.time)
            .finish()
    }
}

macro_rules! check {
    ($self:ident, $name:literal, $raw:expr) => {{
        let raw = $raw;
        if raw != 0 {
            $self.status(raw, $name)?;
        }
    }};
}

impl Instance {
    fn new(fmu: Arc<Fmu>, name: &str, guid: &str, level: LogLevel) -> Result<Instance> {
        fmu.warn_missing(level);
        let log = LogSink::new(name, level);
        let callbacks = Box::new(Fmi2CallbackFunctions {
            logger: Some(gos_master_logger),
            allocate_memory: Some(gos_master_calloc),
            free_memory: Some(gos_master_free),
            step_finished: None,
            component_environment: &*log as *const LogSink as *mut c_void,
        });
        let cname = CString::new(name).map_err(|_| Error::system("instance name contains NUL"))?;
        let cguid = CString::new(guid).map_err(|_| Error::system("GUID contains NUL"))?;
        // SAFETY: all strings are NUL-terminated and the callbacks outlive the component.
        let c = unsafe {
            (fmu.fns.instantiate)(
                cname.as_ptr(),
                FMI2_CO_SIMULATION,
                cguid.as_ptr(),
                fmu.resource_uri.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                if level == LogLevel::Verbose {
                    FMI2_TRUE
                } else {
                    FMI2_FALSE
                },
            )
        };
        if c.is_null() {
            return Err(Error::Fmi {
                instance: name.to_string(),
                function: "fmi2Instantiate",
                time: 0.0,
                status: Fmi2Status::Error,
                messages: {
                    let mut m = log.take_errors();
                    if m.is_empty() {
                        m.push(format!("returned NULL (GUID {guid})"));
                    }
                    m
                },
            });
        }
        let mut inst = Instance {
            tolerance: fmu.md.default_experiment.tolerance,
            fmu,
            c,
            name: name.to_string(),
            time: 0.0,
            initialized: false,
            terminated: false,
            failed: false,
            fatal: false,
            may_restore: false,
            _callbacks: callbacks,
            log,
        };
        if level == LogLevel::Verbose {
            // SAFETY: valid component; 0 categories means all.
            let s =
                unsafe { (inst.fmu.fns.set_debug_logging)(inst.c, FMI2_TRUE, 0, std::ptr::null()) };
            check!(inst, "fmi2SetDebugLogging", s);
        }
        Ok(inst)
    }

    #[cold]
    fn status(&mut self, raw: RawStatus, function: &'static str) -> Result<()> {
        let status = Fmi2Status::from_raw(raw);
        match status {
            Some(Fmi2Status::Ok) => Ok(()),
            Some(Fmi2Status::Warning) => {
                if self.log.level > LogLevel::Quiet {
                    eprintln!(
                        "warning: {}: {function} returned fmi2Warning at t = {}",
                        self.name, self.time
                    );
                }
                Ok(())
            }
            _ => {
                if matches!(
                    status,
                    Some(Fmi2Status::Error) | Some(Fmi2Status::Fatal) | None
                ) {
                    self.failed = true;
                }
                let mut messages = self.log.take_errors();
                if status.is_none() {
                    messages.push(format!("unknown status value {raw}"));
                }
                Err(Error::Fmi {
                    instance: self.name.clone(),
                    function,
                    time: self.time,
                    status: status.unwrap_or(Fmi2Status::Fatal),
                    messages,
                })
            }
        }
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// The current communication point as the master knows it.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The relative tolerance passed to `fmi2SetupExperiment` (`None`: toleranceDefined
    /// false). Defaults to the DefaultExperiment's, as fmpy does.
    pub fn set_tolerance(&mut self, tolerance: Option<f64>) {
        self.tolerance = tolerance;
    }

    /// The tolerance [`Instance::setup_experiment`] passes.
    pub fn tolerance(&self) -> Option<f64> {
        self.tolerance
    }

    /// `fmi2SetupExperiment` with the instance's tolerance ([`Instance::set_tolerance`]).
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Result<()> {
        self.time = start_time;
        // SAFETY: valid component.
        let s = unsafe {
            (self.fmu.fns.setup_experiment)(
                self.c,
                self.tolerance.is_some() as Fmi2Boolean,
                self.tolerance.unwrap_or(0.0),
                start_time,
                stop_time.is_some() as Fmi2Boolean,
                stop_time.unwrap_or(0.0),
            )
        };
        check!(self, "fmi2SetupExperiment", s);
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns.enter_initialization_mode)(self.c) };
        check!(self, "fmi2EnterInitializationMode", s);
        Ok(())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns.exit_initialization_mode)(self.c) };
        self.initialized = true;
        check!(self, "fmi2ExitInitializationMode", s);
        Ok(())
    }

    fn lengths(&self, function: &str, n: usize, m: usize) -> Result<()> {
        if n != m {
            return Err(Error::system(format!(
                "{}: {function}: {n} value references but {m} values",
                self.name
            )));
        }
        Ok(())
    }

    /// `fmi2GetReal`.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        self.lengths("fmi2GetReal", vrs.len(), out.len())?;
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        check!(self, "fmi2GetReal", s);
        Ok(())
    }

    /// `fmi2SetReal`.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        self.lengths("fmi2SetReal", vrs.len(), values.len())?;
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        check!(self, "fmi2SetReal", s);
        Ok(())
    }

    /// `fmi2GetInteger`.
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.lengths("fmi2GetInteger", vrs.len(), out.len())?;
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check!(self, "fmi2GetInteger", s);
        Ok(())
    }

    /// `fmi2SetInteger`.
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.lengths("fmi2SetInteger", vrs.len(), values.len())?;
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        check!(self, "fmi2SetInteger", s);
        Ok(())
    }

    /// `fmi2GetBoolean`; values are fmi2Boolean ints (0 = false).
    #[inline]
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        self.lengths("fmi2GetBoolean", vrs.len(), out.len())?;
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        check!(self, "fmi2GetBoolean", s);
        Ok(())
    }

    /// `fmi2SetBoolean`; values are fmi2Boolean ints.
    #[inline]
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        self.lengths("fmi2SetBoolean", vrs.len(), values.len())?;
        // SAFETY: slices of equal length.
        let s =
            unsafe { (self.fmu.fns.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        check!(self, "fmi2SetBoolean", s);
        Ok(())
    }

    /// `fmi2GetString` (copies the strings; allocates).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>> {
        let mut ptrs: Vec<Fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: slices of equal length.
        let s = unsafe {
            (self.fmu.fns.get_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr())
        };
        check!(self, "fmi2GetString", s);
        Ok(ptrs.into_iter().map(lossy).collect())
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        self.lengths("fmi2SetString", vrs.len(), values.len())?;
        let owned: Vec<CString> = values
            .iter()
            .map(|v| {
                CString::new(*v)
                    .map_err(|_| Error::system(format!("{}: string value contains NUL", self.name)))
            })
            .collect::<Result<_>>()?;
        let ptrs: Vec<Fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: slices of equal length; the CStrings live across the call.
        let s =
            unsafe { (self.fmu.fns.set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) };
        check!(self, "fmi2SetString", s);
        Ok(())
    }

    /// `fmi2DoStep` from `t` to `t + h`. `noSetFMUStatePriorToCurrentPoint` (FMI 2.0,
    /// 4.2.2) is true, so the FMU may commit the step (fmpy and libcosim pass true too; some
    /// exporters keep a step provisional otherwise), unless an FMU state of this instance was
    /// taken or set: then an earlier state may still be restored, and it is false.
    ///
    /// `fmi2Discard` with `fmi2GetBooleanStatus(fmi2Terminated)` true (4.2.3) is
    /// [`Error::Terminated`] at `fmi2LastSuccessfulTime`; any other Discard is an error.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        self.time = t;
        let commit = if self.may_restore {
            FMI2_FALSE
        } else {
            FMI2_TRUE
        };
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns.do_step)(self.c, t, h, commit) };
        if s == Fmi2Status::Discard as RawStatus {
            if let Some(t_end) = self.terminated_at() {
                self.time = t_end;
                return Err(Error::Terminated {
                    instance: self.name.clone(),
                    time: t_end,
                    messages: self.log.take_errors(),
                });
            }
        }
        check!(self, "fmi2DoStep", s);
        self.time = t + h;
        Ok(())
    }

    /// After a discarded step: `fmi2LastSuccessfulTime` if `fmi2Terminated` is true.
    #[cold]
    fn terminated_at(&mut self) -> Option<f64> {
        let fns = &self.fmu.fns;
        let (get_bool, get_real) = (fns.get_boolean_status?, fns.get_real_status?);
        let mut terminated: Fmi2Boolean = FMI2_FALSE;
        // SAFETY: valid component, out pointer.
        let s = unsafe { get_bool(self.c, FMI2_TERMINATED, &mut terminated) };
        if s != Fmi2Status::Ok as RawStatus || terminated == FMI2_FALSE {
            return None;
        }
        let mut t = f64::NAN;
        // SAFETY: valid component, out pointer.
        let s = unsafe { get_real(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
        (s == Fmi2Status::Ok as RawStatus && t.is_finite()).then_some(t)
    }

    /// `fmi2Terminate` (once; later calls do nothing).
    pub fn terminate(&mut self) -> Result<()> {
        if self.terminated {
            return Ok(());
        }
        self.terminated = true;
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns.terminate)(self.c) };
        check!(self, "fmi2Terminate", s);
        Ok(())
    }

    /// `fmi2Reset`: back to the instantiated state.
    pub fn reset(&mut self) -> Result<()> {
        // SAFETY: valid component.
        let s = unsafe { (self.fmu.fns.reset)(self.c) };
        check!(self, "fmi2Reset", s);
        self.initialized = false;
        self.terminated = false;
        Ok(())
    }

    fn owner_id(&self) -> usize {
        &*self.log as *const LogSink as usize
    }

    fn missing(&self, function: &'static str) -> Error {
        Error::system(format!(
            "{}: the FMU does not provide {function}",
            self.name
        ))
    }

    fn own(&self, state: &FmuState) -> Result<()> {
        if state.owner != self.owner_id() {
            return Err(Error::system(format!(
                "{}: FMU state belongs to another instance",
                self.name
            )));
        }
        Ok(())
    }

    /// `fmi2GetFMUstate`: a new state owned by the FMU.
    pub fn get_fmu_state(&mut self) -> Result<FmuState> {
        let f = self
            .fmu
            .fns
            .get_fmu_state
            .ok_or_else(|| self.missing("fmi2GetFMUstate"))?;
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: valid component, out pointer.
        let s = unsafe { f(self.c, &mut ptr) };
        check!(self, "fmi2GetFMUstate", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn set_fmu_state(&mut self, state: &FmuState) -> Result<()> {
        self.own(state)?;
        let f = self
            .fmu
            .fns
            .set_fmu_state
            .ok_or_else(|| self.missing("fmi2SetFMUstate"))?;
        self.may_restore = true;
        // SAFETY: a state of this instance.
        let s = unsafe { f(self.c, state.ptr) };
        check!(self, "fmi2SetFMUstate", s);
        Ok(())
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_fmu_state(&mut self, state: FmuState) -> Result<()> {
        self.own(&state)?;
        let f = self
            .fmu
            .fns
            .free_fmu_state
            .ok_or_else(|| self.missing("fmi2FreeFMUstate"))?;
        let mut ptr = state.ptr;
        // SAFETY: a state of this instance, freed once (consumed).
        let s = unsafe { f(self.c, &mut ptr) };
        check!(self, "fmi2FreeFMUstate", s);
        Ok(())
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> Result<Vec<u8>> {
        self.own(state)?;
        let size_f = self
            .fmu
            .fns
            .serialized_fmu_state_size
            .ok_or_else(|| self.missing("fmi2SerializedFMUstateSize"))?;
        let ser_f = self
            .fmu
            .fns
            .serialize_fmu_state
            .ok_or_else(|| self.missing("fmi2SerializeFMUstate"))?;
        let mut size = 0usize;
        // SAFETY: valid state, out pointer.
        let s = unsafe { size_f(self.c, state.ptr, &mut size) };
        check!(self, "fmi2SerializedFMUstateSize", s);
        let mut buf = vec![0u8; size];
        // SAFETY: buffer of the announced size.
        let s = unsafe { ser_f(self.c, state.ptr, buf.as_mut_ptr() as *mut Fmi2Byte, size) };
        check!(self, "fmi2SerializeFMUstate", s);
        Ok(buf)
    }

    /// `fmi2DeSerializeFMUstate`: a new state owned by the FMU.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<FmuState> {
        let f = self
            .fmu
            .fns
            .de_serialize_fmu_state
            .ok_or_else(|| self.missing("fmi2DeSerializeFMUstate"))?;
        let mut ptr: Fmi2FmuState = std::ptr::null_mut();
        self.may_restore = true;
        // SAFETY: buffer and length match.
        let s = unsafe {
            f(
                self.c,
                bytes.as_ptr() as *const Fmi2Byte,
                bytes.len(),
                &mut ptr,
            )
        };
        check!(self, "fmi2DeSerializeFMUstate", s);
        Ok(FmuState {
            ptr,
            owner: self.owner_id(),
        })
    }

    /// The whole state as bytes (get, serialize, free).
    pub fn save_state_bytes(&mut self) -> Result<Vec<u8>> {
        let st = self.get_fmu_state()?;
        let bytes = self.serialize_fmu_state(&st);
        self.free_fmu_state(st)?;
        bytes
    }

    /// Restores a state saved with [`Instance::save_state_bytes`] (deserialize, set, free).
    pub fn restore_state_bytes(&mut self, bytes: &[u8]) -> Result<()> {
        let st = self.deserialize_fmu_state(bytes)?;
        let r = self.set_fmu_state(&st);
        self.free_fmu_state(st)?;
        r
    }

    /// Sets the time the master reports in errors (after restoring a state).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if self.initialized && !self.terminated && !self.failed {
            // SAFETY: valid component; errors at teardown are only logged by the FMU.
            unsafe { (self.fmu.fns.terminate)(self.c) };
        }
        if self.fatal {
            // Leaked on purpose (FMI 2.0, 2.1.3: after fmi2Fatal no function may be called).
            return;
        }
        // SAFETY: freed exactly once; the callbacks box outlives this call.
        unsafe { (self.fmu.fns.free_instance)(self.c) };
    }
}
