//! Helpers shared by the system tests: locating built FMUs, unzipping and loading their
//! binaries through the real C ABI, a recording logger, and a small reader of the
//! modelDescription.xml inside the zip.
//!
//! This is a second FMU host, independent of the master's (`master::import`) on purpose: it is
//! the referee of the export layer, so it must not share the master's assumptions. A host
//! written separately finds what the master's host would hide (the master tolerates and
//! works around non-conforming FMUs, skips calls it does not need, and keeps only the errors of
//! the log). This one calls every function as the tests say, records every message, and reads
//! the XML with its own parser. It shares with the master only what the standard fixes: the
//! ABI types (`fmi2_abi`), the symbol table of a binary (`master::import::Fmi2Functions`, typed
//! by that crate) and the C logger shim that formats printf-style messages.
//!
//! FMUs are built by `cargo xtask fmus`: shipped ones into `$GOS_FMU_DIR` (default
//! `<workspace>/target/fmu`), test-only ones into `$GOS_FMU_TEST_DIR` (default the sibling
//! `fmu-test` of the FMU directory).

pub mod checks;
pub mod child;
pub mod fuzz_state;
pub mod mutate;

use fmi2::abi::*;
pub use master::import::Fmi2Functions;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Where shipped FMUs are: `$GOS_FMU_DIR`, else `<workspace>/target/fmu`.
pub fn fmu_dir() -> PathBuf {
    std::env::var_os("GOS_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target").join("fmu"))
}

/// Where test-only FMUs are: `$GOS_FMU_TEST_DIR`, else `fmu-test` beside [`fmu_dir`].
pub fn test_fmu_dir() -> PathBuf {
    std::env::var_os("GOS_FMU_TEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let d = fmu_dir();
            d.parent()
                .map_or_else(|| PathBuf::from("fmu-test"), |p| p.join("fmu-test"))
        })
}

/// The `.fmu` of model `id`, shipped or test-only. Panics with the command to build it.
pub fn fmu_path(id: &str) -> PathBuf {
    let candidates = [
        fmu_dir().join(format!("{id}.fmu")),
        test_fmu_dir().join(format!("{id}.fmu")),
    ];
    for c in &candidates {
        if c.is_file() {
            return c.clone();
        }
    }
    panic!(
        "FMU {id} not found (looked at {} and {}): run `cargo xtask fmus` first (cargo xtask test does it)",
        candidates[0].display(),
        candidates[1].display()
    );
}

/// Whether the FMU of `id` has been built (for tests of FMUs another crate may not have yet).
pub fn fmu_exists(id: &str) -> bool {
    fmu_dir().join(format!("{id}.fmu")).is_file()
        || test_fmu_dir().join(format!("{id}.fmu")).is_file()
}

// ---------------------------------------------------------------------------------------------
// Model description.

/// One `ScalarVariable` of a modelDescription.xml.
#[derive(Clone, Debug, PartialEq)]
pub struct XmlVar {
    pub name: String,
    pub vr: u32,
    /// `Real`, `Integer`, `Boolean` or `String`.
    pub ty: String,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
}

/// What the tests need of a modelDescription.xml.
#[derive(Clone, Debug, Default)]
pub struct ModelDescription {
    pub guid: String,
    pub model_name: String,
    pub model_identifier: String,
    pub log_categories: Vec<String>,
    pub vars: Vec<XmlVar>,
    /// (index, dependencies) of `ModelStructure/Outputs`.
    pub outputs: Vec<usize>,
    pub initial_unknowns: Vec<usize>,
}

impl ModelDescription {
    /// Parses the XML (panics on malformed XML: a test failure).
    pub fn parse(xml: &str) -> ModelDescription {
        use quick_xml::events::Event;
        let mut r = quick_xml::Reader::from_str(xml);
        let mut md = ModelDescription::default();
        let mut current: Option<XmlVar> = None;
        let mut section = String::new();
        loop {
            let ev = r.read_event().expect("malformed modelDescription.xml");
            let (e, empty) = match &ev {
                Event::Start(e) => (e.clone(), false),
                Event::Empty(e) => (e.clone(), true),
                Event::End(e) => {
                    let n = AsRef::<str>::as_ref(&e.name()).to_owned();
                    if n == "ScalarVariable" {
                        md.vars
                            .push(current.take().expect("unbalanced ScalarVariable"));
                    }
                    if n == "Outputs" || n == "InitialUnknowns" {
                        section.clear();
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let name = AsRef::<str>::as_ref(&e.name()).to_owned();
            let attr = |k: &str| -> Option<String> {
                e.attributes()
                    .map(|a| a.expect("bad attribute"))
                    .find(|a| AsRef::<str>::as_ref(&a.key) == k)
                    .map(|a| {
                        a.normalized_value(quick_xml::XmlVersion::Implicit1_0)
                            .expect("bad attribute value")
                            .into_owned()
                    })
            };
            match name.as_str() {
                "fmiModelDescription" => {
                    md.guid = attr("guid").unwrap_or_default();
                    md.model_name = attr("modelName").unwrap_or_default();
                }
                "CoSimulation" => md.model_identifier = attr("modelIdentifier").unwrap_or_default(),
                "Category" => md.log_categories.push(attr("name").unwrap_or_default()),
                "ScalarVariable" => {
                    let v = XmlVar {
                        name: attr("name").expect("variable without name"),
                        vr: attr("valueReference")
                            .expect("no valueReference")
                            .parse()
                            .expect("bad valueReference"),
                        ty: String::new(),
                        causality: attr("causality").unwrap_or_else(|| "local".into()),
                        variability: attr("variability").unwrap_or_else(|| "continuous".into()),
                        initial: attr("initial"),
                        start: None,
                        min: None,
                        max: None,
                    };
                    if empty {
                        md.vars.push(v);
                    } else {
                        current = Some(v);
                    }
                }
                "Real" | "Integer" | "Boolean" | "String" | "Enumeration" => {
                    if let Some(v) = current.as_mut() {
                        v.ty = name.clone();
                        v.start = attr("start");
                        v.min = attr("min");
                        v.max = attr("max");
                    }
                }
                "Outputs" | "InitialUnknowns" if !empty => section = name.clone(),
                "Unknown" => {
                    let i: usize = attr("index")
                        .expect("Unknown without index")
                        .parse()
                        .expect("bad index");
                    match section.as_str() {
                        "Outputs" => md.outputs.push(i),
                        "InitialUnknowns" => md.initial_unknowns.push(i),
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        md
    }

    /// The variable called `name` (panics if missing).
    pub fn var(&self, name: &str) -> &XmlVar {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.model_identifier))
    }

    /// Value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.var(name).vr
    }
}

// ---------------------------------------------------------------------------------------------
// Logger.

/// One message an FMU logged.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogMessage {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// The component environment handed to an FMU: every message the FMU logs, formatted by the C
/// shim and recorded by [`gos_test_log_sink`].
pub struct Recorder {
    messages: Mutex<Vec<LogMessage>>,
}

unsafe extern "C" {
    /// `fmi2CallbackLogger`, the master's `logger.c` compiled with this host's names.
    fn gos_test_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        fmt: *const c_char,
        ...
    );
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        // SAFETY: the shim passes NUL-terminated strings (or NULL).
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Receives every formatted message from the C shim.
#[unsafe(no_mangle)]
extern "C" fn gos_test_log_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the `Recorder` we handed to fmi2Instantiate; it outlives the instance.
    let rec = unsafe { &*(env as *const Recorder) };
    let m = LogMessage {
        instance: lossy(instance),
        status,
        category: lossy(category),
        message: lossy(message),
    };
    if std::env::var_os("GOS_TEST_PRINT_LOG").is_some() {
        eprintln!(
            "[{}] {} {}: {}",
            m.instance, m.status, m.category, m.message
        );
    }
    rec.messages.lock().unwrap().push(m);
}

impl Recorder {
    /// A new empty recorder (boxed: its address is the component environment).
    pub fn new() -> Box<Recorder> {
        Box::new(Recorder {
            messages: Mutex::new(Vec::new()),
        })
    }

    /// The callback struct that logs into this recorder.
    pub fn callbacks(&self) -> Fmi2CallbackFunctions {
        // SAFETY of the transmute-free cast: the variadic C function has exactly the
        // `fmi2CallbackLogger` signature.
        Fmi2CallbackFunctions {
            logger: Some(gos_test_logger),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: self as *const Recorder as *mut c_void,
        }
    }

    /// All messages so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.messages.lock().unwrap().clone()
    }

    /// Forgets the messages so far.
    pub fn clear(&self) {
        self.messages.lock().unwrap().clear();
    }
}

// ---------------------------------------------------------------------------------------------
// Loaded FMU.

/// An unzipped FMU with its binary loaded.
pub struct Fmu {
    pub id: String,
    /// The modelDescription.xml of the zip.
    pub xml: String,
    pub md: ModelDescription,
    pub f: Fmi2Functions,
    /// `file:///...` of the unzipped `resources` folder.
    pub resource_uri: String,
    pub lib: libloading::Library,
    /// Dropped after `lib` (declaration order).
    pub dir: tempfile::TempDir,
}

impl Fmu {
    /// Unzips `<id>.fmu` (see [`fmu_path`]) into a temporary directory and loads its binary.
    pub fn load(id: &str) -> Fmu {
        Fmu::load_path(&fmu_path(id), id)
    }

    /// Unzips the FMU at `path` whose model identifier is `id` and loads its binary.
    pub fn load_path(path: &Path, id: &str) -> Fmu {
        let dir = tempfile::tempdir().expect("temp dir");
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut zip = zip::ZipArchive::new(file)
            .unwrap_or_else(|e| panic!("{}: not a zip: {e}", path.display()));
        zip.extract(dir.path()).expect("unzip");
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml"))
            .expect("no modelDescription.xml in the FMU");
        let md = ModelDescription::parse(&xml);
        assert_eq!(
            md.model_identifier,
            id,
            "modelIdentifier of {}",
            path.display()
        );
        let so = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        // SAFETY: the binary is an FMI 2.0 FMU built by this workspace.
        let lib = unsafe { libloading::Library::new(&so) }
            .unwrap_or_else(|e| panic!("loading {}: {e}", so.display()));
        let f = unsafe { Fmi2Functions::load(&lib) }
            .unwrap_or_else(|e| panic!("{}: {e}", so.display()));
        let res = dir.path().join("resources");
        let resource_uri = format!("file://{}", res.display());
        Fmu {
            id: id.to_string(),
            xml,
            md,
            f,
            resource_uri,
            lib,
            dir,
        }
    }

    /// The model descriptions the binary itself exports (`gosFmuModelDescription(0..)`).
    pub fn binary_model_descriptions(&self) -> Vec<String> {
        // SAFETY: exported by every binary of this workspace with this signature.
        unsafe {
            let d = self
                .lib
                .get::<GosFmuModelDescriptionFn>(b"gosFmuModelDescription\0")
                .expect("no gosFmuModelDescription");
            let mut out = Vec::new();
            for i in 0.. {
                let p = d(i);
                if p.is_null() {
                    break;
                }
                out.push(
                    CStr::from_ptr(p)
                        .to_str()
                        .expect("XML not UTF-8")
                        .to_owned(),
                );
            }
            out
        }
    }

    /// Instantiates a Co-Simulation instance with the XML's GUID and logging on.
    pub fn instantiate(&self, name: &str) -> Instance<'_> {
        self.try_instantiate(name, FMI2_CO_SIMULATION, &self.md.guid, true)
            .unwrap_or_else(|log| panic!("fmi2Instantiate({name}) returned NULL: {log:?}"))
    }

    /// `fmi2Instantiate` with the given type and GUID; the log on failure.
    pub fn try_instantiate(
        &self,
        name: &str,
        ty: Fmi2Type,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance<'_>, Vec<LogMessage>> {
        let rec = Recorder::new();
        let cb = Box::new(rec.callbacks());
        let cname = CString::new(name).unwrap();
        let cguid = CString::new(guid).unwrap();
        let curi = CString::new(self.resource_uri.as_str()).unwrap();
        // SAFETY: valid strings and callbacks; the recorder outlives the instance (owned by it).
        let c = unsafe {
            (self.f.instantiate)(
                cname.as_ptr(),
                ty,
                cguid.as_ptr(),
                curi.as_ptr(),
                &*cb,
                FMI2_FALSE,
                logging_on as Fmi2Boolean,
            )
        };
        if c.is_null() {
            return Err(rec.messages());
        }
        Ok(Instance {
            fmu: self,
            c,
            rec,
            _cb: cb,
        })
    }
}

/// Converts a raw status; panics on a value outside the enum (a bug in the FMU).
pub fn status(raw: RawStatus) -> Fmi2Status {
    Fmi2Status::from_raw(raw)
        .unwrap_or_else(|| panic!("FMU returned status {raw}, not an fmi2Status"))
}

/// One live instance; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: Fmi2Component,
    pub rec: Box<Recorder>,
    _cb: Box<Fmi2CallbackFunctions>,
}

// SAFETY: FMI allows using an instance from any one thread at a time; `&mut self` methods
// and the recorder's mutex make that so.
unsafe impl Send for Instance<'_> {}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: `c` came from this binary's fmi2Instantiate and is freed once.
        unsafe { (self.fmu.f.free_instance)(self.c) };
    }
}

// The FMU validates state pointers itself; handing it bad ones is what some tests do.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
impl Instance<'_> {
    pub fn md(&self) -> &ModelDescription {
        &self.fmu.md
    }
    pub fn vr(&self, name: &str) -> u32 {
        self.fmu.md.vr(name)
    }
    /// Messages logged so far.
    pub fn log(&self) -> Vec<LogMessage> {
        self.rec.messages()
    }
    /// Whether a message containing `needle` was logged with `status`.
    pub fn logged(&self, status: Fmi2Status, needle: &str) -> bool {
        self.rec
            .messages()
            .iter()
            .any(|m| m.status == status as i32 && m.message.contains(needle))
    }
    pub fn clear_log(&self) {
        self.rec.clear();
    }

    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> Fmi2Status {
        status(unsafe {
            (self.fmu.f.setup_experiment)(
                self.c,
                FMI2_FALSE,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        })
    }
    pub fn enter_init(&mut self) -> Fmi2Status {
        status(unsafe { (self.fmu.f.enter_initialization_mode)(self.c) })
    }
    pub fn exit_init(&mut self) -> Fmi2Status {
        status(unsafe { (self.fmu.f.exit_initialization_mode)(self.c) })
    }
    /// Setup at `start`, enter and exit initialization mode; panics unless all OK.
    pub fn init(&mut self, start: f64) {
        assert_eq!(self.setup(start, None), Fmi2Status::Ok, "{:?}", self.log());
        assert_eq!(self.enter_init(), Fmi2Status::Ok, "{:?}", self.log());
        assert_eq!(self.exit_init(), Fmi2Status::Ok, "{:?}", self.log());
    }
    pub fn do_step(&mut self, t: f64, h: f64) -> Fmi2Status {
        status(unsafe { (self.fmu.f.do_step)(self.c, t, h, FMI2_TRUE) })
    }
    pub fn terminate(&mut self) -> Fmi2Status {
        status(unsafe { (self.fmu.f.terminate)(self.c) })
    }
    pub fn reset(&mut self) -> Fmi2Status {
        status(unsafe { (self.fmu.f.reset)(self.c) })
    }

    pub fn get_real(&mut self, vrs: &[u32]) -> (Fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { (self.fmu.f.get_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (status(s), v)
    }
    pub fn get_integer(&mut self, vrs: &[u32]) -> (Fmi2Status, Vec<i32>) {
        let mut v = vec![i32::MIN; vrs.len()];
        let s =
            unsafe { (self.fmu.f.get_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (status(s), v)
    }
    pub fn get_boolean(&mut self, vrs: &[u32]) -> (Fmi2Status, Vec<bool>) {
        let mut v = vec![-1; vrs.len()];
        let s =
            unsafe { (self.fmu.f.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (status(s), v.into_iter().map(|b| b != 0).collect())
    }
    pub fn get_string(&mut self, vrs: &[u32]) -> (Fmi2Status, Vec<String>) {
        let mut v: Vec<Fmi2String> = vec![std::ptr::null(); vrs.len()];
        let s = status(unsafe {
            (self.fmu.f.get_string)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr())
        });
        let out = if s <= Fmi2Status::Warning {
            v.into_iter().map(lossy).collect()
        } else {
            Vec::new()
        };
        (s, out)
    }
    pub fn set_real(&mut self, vrs: &[u32], v: &[f64]) -> Fmi2Status {
        assert_eq!(vrs.len(), v.len());
        status(unsafe { (self.fmu.f.set_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) })
    }
    pub fn set_integer(&mut self, vrs: &[u32], v: &[i32]) -> Fmi2Status {
        assert_eq!(vrs.len(), v.len());
        status(unsafe { (self.fmu.f.set_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) })
    }
    pub fn set_boolean(&mut self, vrs: &[u32], v: &[bool]) -> Fmi2Status {
        assert_eq!(vrs.len(), v.len());
        let b: Vec<i32> = v.iter().map(|&x| x as i32).collect();
        status(unsafe { (self.fmu.f.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), b.as_ptr()) })
    }
    pub fn set_string(&mut self, vrs: &[u32], v: &[&str]) -> Fmi2Status {
        assert_eq!(vrs.len(), v.len());
        let cs: Vec<CString> = v.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ps: Vec<Fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        status(unsafe { (self.fmu.f.set_string)(self.c, vrs.as_ptr(), vrs.len(), ps.as_ptr()) })
    }
    /// Sets one variable by name from its XML type and a textual value.
    pub fn set_by_name(&mut self, name: &str, value: &str) -> Fmi2Status {
        let v = self.fmu.md.var(name).clone();
        match v.ty.as_str() {
            "Real" => self.set_real(&[v.vr], &[value.parse().unwrap()]),
            "Integer" => self.set_integer(&[v.vr], &[value.parse().unwrap()]),
            "Boolean" => self.set_boolean(&[v.vr], &[value == "true" || value == "1"]),
            _ => self.set_string(&[v.vr], &[value]),
        }
    }
    pub fn set_debug_logging(&mut self, on: bool, cats: &[&str]) -> Fmi2Status {
        let cs: Vec<CString> = cats.iter().map(|s| CString::new(*s).unwrap()).collect();
        let ps: Vec<Fmi2String> = cs.iter().map(|c| c.as_ptr()).collect();
        let p = if ps.is_empty() {
            std::ptr::null()
        } else {
            ps.as_ptr()
        };
        status(unsafe { (self.fmu.f.set_debug_logging)(self.c, on as i32, ps.len(), p) })
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&mut self) -> Fmi2FmuState {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let st = status(unsafe { (self.fmu.f.get_fmu_state.unwrap())(self.c, &mut s) });
        assert_eq!(st, Fmi2Status::Ok, "{:?}", self.log());
        s
    }
    pub fn set_state(&mut self, s: Fmi2FmuState) -> Fmi2Status {
        status(unsafe { (self.fmu.f.set_fmu_state.unwrap())(self.c, s) })
    }
    pub fn free_state(&mut self, s: &mut Fmi2FmuState) -> Fmi2Status {
        status(unsafe { (self.fmu.f.free_fmu_state.unwrap())(self.c, s) })
    }
    /// Serializes a state (size query + serialize).
    pub fn serialize_state(&mut self, s: Fmi2FmuState) -> Vec<u8> {
        let mut n = 0usize;
        let st =
            status(unsafe { (self.fmu.f.serialized_fmu_state_size.unwrap())(self.c, s, &mut n) });
        assert_eq!(st, Fmi2Status::Ok, "{:?}", self.log());
        let mut buf = vec![0u8; n];
        let st = status(unsafe {
            (self.fmu.f.serialize_fmu_state.unwrap())(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
        });
        assert_eq!(st, Fmi2Status::Ok, "{:?}", self.log());
        buf
    }
    /// Deserializes a state; the status and the new state (NULL on failure).
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> (Fmi2Status, Fmi2FmuState) {
        let mut s: Fmi2FmuState = std::ptr::null_mut();
        let p = if bytes.is_empty() {
            std::ptr::null()
        } else {
            bytes.as_ptr() as *const c_char
        };
        let st = status(unsafe {
            (self.fmu.f.de_serialize_fmu_state.unwrap())(self.c, p, bytes.len(), &mut s)
        });
        (st, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shim shared with the master: printf formatting, a long message through the heap, and
    /// a NULL format (a bug of the FMU) logged as a placeholder instead of crashing the host.
    #[test]
    fn the_logger_shim_formats_and_survives_a_null_format() {
        let rec = Recorder::new();
        let cb = rec.callbacks();
        let log = cb.logger.unwrap();
        let env = cb.component_environment;
        let long = "x".repeat(3000);
        let long_c = CString::new(long.as_str()).unwrap();
        // SAFETY: valid strings; the recorder outlives the calls.
        unsafe {
            log(
                env,
                c"i".as_ptr(),
                0,
                c"logAll".as_ptr(),
                c"%d%%".as_ptr(),
                42 as c_int,
            );
            log(
                env,
                c"i".as_ptr(),
                1,
                c"logAll".as_ptr(),
                c"%s".as_ptr(),
                long_c.as_ptr(),
            );
            log(env, c"i".as_ptr(), 3, c"logAll".as_ptr(), std::ptr::null());
        }
        let m = rec.messages();
        assert_eq!(m[0].message, "42%");
        assert_eq!(m[1].message, long);
        assert_eq!(m[2].status, 3);
        assert_eq!(m[2].message, "(the FMU logged a NULL message)");
    }
}

/// Here, not in `child.rs`: the master's tests include that file, and would run these too.
#[cfg(test)]
mod child_tests {
    use crate::child::*;
    use std::process::Command;
    use std::time::Duration;

    #[test]
    #[should_panic(expected = "still ran after 200ms: killed")]
    fn a_child_past_its_deadline_is_killed_and_fails_the_test() {
        output_within(Command::new("sleep").arg("30"), Duration::from_millis(200));
    }

    #[test]
    fn a_child_within_its_deadline_gives_its_status_and_output() {
        let o = output(Command::new("sh").args(["-c", "echo out; echo err >&2; exit 3"]));
        assert_eq!(o.status.code(), Some(3));
        assert_eq!(o.stdout, b"out\n");
        assert_eq!(o.stderr, b"err\n");
    }
}
