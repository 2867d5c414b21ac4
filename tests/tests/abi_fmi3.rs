//! The FMI 3.0 Co-Simulation face of the export layer through the real C ABI, on the FMI 3.0
//! build of the test FMU `Passthrough` (`target/fmu3-test/Passthrough.fmu`, written by
//! `cargo xtask fmus`): the state machine (FMI 3.0, section 4.2 "Co-Simulation state
//! machine"), value references and `nValues` (2.2.6.2), `fmi3Boolean` as one byte, refused
//! features (Event Mode, clocks, Model Exchange), `fmi3DoStep`'s outputs (4.2.1), FMU states
//! and their serialization (2.2.6.3). Every bad call is `fmi3Error` with a log line; nothing
//! aborts the process.

use fmi2::abi::fmi3::functions as f3;
use fmi2::abi::fmi3::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use system_tests::fmu_dir;

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// The messages an instance logged: (status, category, message).
#[derive(Default)]
struct Log(Mutex<Vec<(i32, String, String)>>);

unsafe extern "C" fn logger(
    env: *mut c_void,
    status: i32,
    category: Fmi3String,
    message: Fmi3String,
) {
    let log = &*(env as *const Log);
    let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    log.0
        .lock()
        .unwrap()
        .push((status, s(category), s(message)));
}

/// The FMI 3.0 Passthrough: unzipped, loaded, its XML.
struct Fmu3 {
    xml: String,
    lib: libloading::Library,
    _dir: tempfile::TempDir,
}

fn fmu3_path(id: &str) -> PathBuf {
    let base = fmu_dir();
    let dir = base.parent().unwrap().join("fmu3-test");
    let p = dir.join(format!("{id}.fmu"));
    assert!(p.is_file(), "{}: run `cargo xtask fmus` first", p.display());
    p
}

impl Fmu3 {
    fn load(id: &str) -> Fmu3 {
        let dir = tempfile::tempdir().unwrap();
        let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu3_path(id)).unwrap()).unwrap();
        zip.extract(dir.path()).unwrap();
        let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).unwrap();
        // FMI 3.0, 2.5.1: binaries/<arch>-<sys>/<modelIdentifier>.so
        let so = dir.path().join(format!("binaries/x86_64-linux/{id}.so"));
        // SAFETY: an FMU binary of this workspace.
        let lib = unsafe { libloading::Library::new(&so) }.unwrap();
        Fmu3 {
            xml,
            lib,
            _dir: dir,
        }
    }

    fn sym<T: Copy>(&self, name: &str) -> T {
        let n = format!("{name}\0");
        // SAFETY: the caller names the type of the function of that name.
        unsafe {
            *self
                .lib
                .get::<T>(n.as_bytes())
                .unwrap_or_else(|e| panic!("{name}: {e}"))
        }
    }

    /// The value reference of variable `name` in the FMI 3.0 XML.
    fn vr(&self, name: &str) -> u32 {
        let key = format!(" name=\"{name}\" valueReference=\"");
        let at = self.xml.find(&key).unwrap_or_else(|| panic!("no {name}")) + key.len();
        let end = self.xml[at..].find('"').unwrap();
        self.xml[at..at + end].parse().unwrap()
    }

    fn token(&self) -> CString {
        let key = "instantiationToken=\"";
        let at = self.xml.find(key).unwrap() + key.len();
        let end = self.xml[at..].find('"').unwrap();
        CString::new(&self.xml[at..at + end]).unwrap()
    }

    fn instantiate(&self, token: &CStr, event_mode: bool, log: &Log) -> Fmi3Instance {
        let inst: f3::InstantiateCoSimulationFn = self.sym("fmi3InstantiateCoSimulation");
        // SAFETY: valid strings; `log` outlives the instance (the tests free it first).
        unsafe {
            inst(
                c"i".as_ptr(),
                token.as_ptr(),
                null(),
                FMI3_FALSE,
                FMI3_TRUE,
                event_mode as u8,
                FMI3_FALSE,
                null(),
                0,
                log as *const Log as *mut c_void,
                Some(logger),
                None,
            )
        }
    }
}

/// One live instance with its log.
struct I<'a> {
    f: &'a Fmu3,
    c: Fmi3Instance,
    log: Box<Log>,
}

impl Drop for I<'_> {
    fn drop(&mut self) {
        let free: f3::FreeInstanceFn = self.f.sym("fmi3FreeInstance");
        unsafe { free(self.c) };
    }
}

impl<'a> I<'a> {
    fn new(f: &'a Fmu3) -> I<'a> {
        let log = Box::new(Log::default());
        let c = f.instantiate(&f.token(), false, &log);
        assert!(!c.is_null(), "{:?}", log.0.lock().unwrap());
        I { f, c, log }
    }
    fn logged(&self, status: i32, needle: &str) -> bool {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .any(|(s, _, m)| *s == status && m.contains(needle))
    }
    fn enter_init(&self, start: f64) -> i32 {
        let e: f3::EnterInitializationModeFn = self.f.sym("fmi3EnterInitializationMode");
        unsafe { e(self.c, FMI3_FALSE, 0.0, start, FMI3_FALSE, 0.0) }
    }
    fn exit_init(&self) -> i32 {
        let e: f3::ExitInitializationModeFn = self.f.sym("fmi3ExitInitializationMode");
        unsafe { e(self.c) }
    }
    fn init(&self, start: f64) {
        assert_eq!(self.enter_init(start), OK);
        assert_eq!(self.exit_init(), OK);
    }
    fn reset(&self) -> i32 {
        let r: f3::ResetFn = self.f.sym("fmi3Reset");
        unsafe { r(self.c) }
    }
    /// `fmi3DoStep`: status, terminateSimulation, lastSuccessfulTime.
    fn step(&self, t: f64, h: f64) -> (i32, bool, f64) {
        let d: f3::DoStepFn = self.f.sym("fmi3DoStep");
        let (mut ev, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let s = unsafe {
            d(
                self.c, t, h, FMI3_TRUE, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        assert_eq!((ev, early), (0, 0), "no events, no early return");
        (s, term == 1, last)
    }
    fn get_f64(&self, vrs: &[u32], n: usize) -> (i32, Vec<f64>) {
        let g: f3::GetFloat64Fn = self.f.sym("fmi3GetFloat64");
        let mut v = vec![f64::NAN; n];
        let s = unsafe { g(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n) };
        (s, v)
    }
    fn set_f64(&self, vrs: &[u32], v: &[f64]) -> i32 {
        let s: f3::SetFloat64Fn = self.f.sym("fmi3SetFloat64");
        unsafe { s(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len()) }
    }
    fn set_str(&self, vrs: &[u32], v: &[&str]) -> i32 {
        let s: f3::SetStringFn = self.f.sym("fmi3SetString");
        let cs: Vec<CString> = v.iter().map(|x| CString::new(*x).unwrap()).collect();
        let ps: Vec<*const c_char> = cs.iter().map(|c| c.as_ptr()).collect();
        unsafe { s(self.c, vrs.as_ptr(), vrs.len(), ps.as_ptr(), ps.len()) }
    }
}

#[test]
fn version_and_every_function_of_the_headers_is_exported() {
    let f = Fmu3::load("Passthrough");
    let v: f3::GetVersionFn = f.sym("fmi3GetVersion");
    assert_eq!(unsafe { CStr::from_ptr(v()) }.to_str().unwrap(), "3.0");
    // FMI 3.0, 2.3: the functions of fmi3Functions.h.
    for name in [
        "fmi3GetVersion",
        "fmi3SetDebugLogging",
        "fmi3InstantiateModelExchange",
        "fmi3InstantiateCoSimulation",
        "fmi3InstantiateScheduledExecution",
        "fmi3FreeInstance",
        "fmi3EnterInitializationMode",
        "fmi3ExitInitializationMode",
        "fmi3EnterEventMode",
        "fmi3Terminate",
        "fmi3Reset",
        "fmi3GetFloat32",
        "fmi3GetFloat64",
        "fmi3GetInt8",
        "fmi3GetUInt8",
        "fmi3GetInt16",
        "fmi3GetUInt16",
        "fmi3GetInt32",
        "fmi3GetUInt32",
        "fmi3GetInt64",
        "fmi3GetUInt64",
        "fmi3GetBoolean",
        "fmi3GetString",
        "fmi3GetBinary",
        "fmi3GetClock",
        "fmi3SetFloat32",
        "fmi3SetFloat64",
        "fmi3SetInt8",
        "fmi3SetUInt8",
        "fmi3SetInt16",
        "fmi3SetUInt16",
        "fmi3SetInt32",
        "fmi3SetUInt32",
        "fmi3SetInt64",
        "fmi3SetUInt64",
        "fmi3SetBoolean",
        "fmi3SetString",
        "fmi3SetBinary",
        "fmi3SetClock",
        "fmi3GetNumberOfVariableDependencies",
        "fmi3GetVariableDependencies",
        "fmi3GetFMUState",
        "fmi3SetFMUState",
        "fmi3FreeFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SerializeFMUState",
        "fmi3DeserializeFMUState",
        "fmi3GetDirectionalDerivative",
        "fmi3GetAdjointDerivative",
        "fmi3EnterConfigurationMode",
        "fmi3ExitConfigurationMode",
        "fmi3GetIntervalDecimal",
        "fmi3GetIntervalFraction",
        "fmi3GetShiftDecimal",
        "fmi3GetShiftFraction",
        "fmi3SetIntervalDecimal",
        "fmi3SetIntervalFraction",
        "fmi3SetShiftDecimal",
        "fmi3SetShiftFraction",
        "fmi3EvaluateDiscreteStates",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3GetNumberOfEventIndicators",
        "fmi3GetNumberOfContinuousStates",
        "fmi3EnterStepMode",
        "fmi3GetOutputDerivatives",
        "fmi3DoStep",
        "fmi3ActivateModelPartition",
    ] {
        let n = format!("{name}\0");
        assert!(
            unsafe { f.lib.get::<*const ()>(n.as_bytes()) }.is_ok(),
            "{name} missing"
        );
    }
    assert!(f.xml.contains(r#"fmiVersion="3.0""#));
    assert!(f.xml.contains(r#"hasEventMode="false""#));
}

#[test]
fn instantiation_refuses_a_wrong_token_event_mode_and_other_interface_types() {
    let f = Fmu3::load("Passthrough");
    let log = Log::default();
    assert!(f.instantiate(c"{not-the-token}", false, &log).is_null());
    // FMI 3.0, 4.3.1: eventModeUsed = true needs hasEventMode = true.
    assert!(f.instantiate(&f.token(), true, &log).is_null());
    let me: f3::InstantiateModelExchangeFn = f.sym("fmi3InstantiateModelExchange");
    let env = &log as *const Log as *mut c_void;
    let c = unsafe {
        me(
            c"m".as_ptr(),
            f.token().as_ptr(),
            null(),
            0,
            0,
            env,
            Some(logger),
        )
    };
    assert!(c.is_null());
    let msgs = log.0.lock().unwrap();
    assert_eq!(msgs.len(), 3, "{msgs:?}");
    assert!(msgs[0].2.contains("unknown instantiationToken"), "{msgs:?}");
    assert!(msgs[1].2.contains("no Event Mode"), "{msgs:?}");
    assert!(msgs[2].2.contains("only Co-Simulation"), "{msgs:?}");
    assert!(msgs.iter().all(|m| m.0 == ERROR));
}

#[test]
fn state_machine_refuses_calls_in_the_wrong_state_and_refused_features() {
    let f = Fmu3::load("Passthrough");
    let i = I::new(&f);
    // FMI 3.0, 4.2: fmi3DoStep only in Step Mode, fmi3ExitInitializationMode only in
    // Initialization Mode. A call in the wrong state is not executed: the state stays.
    assert_eq!(i.step(0.0, 0.1).0, ERROR);
    assert!(i.logged(ERROR, "fmi3DoStep is not allowed in state Instantiated"));
    assert_eq!(i.exit_init(), ERROR);
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.enter_init(0.0), ERROR);
    assert_eq!(i.step(0.0, 0.1).0, ERROR);
    assert_eq!(i.exit_init(), OK);
    // No Event Mode, no clocks, no Configuration Mode: fmi3Error and a log line, state kept.
    let ev: f3::EnterEventModeFn = f.sym("fmi3EnterEventMode");
    assert_eq!(unsafe { ev(i.c) }, ERROR);
    assert!(i.logged(ERROR, "hasEventMode"));
    let sm: f3::EnterStepModeFn = f.sym("fmi3EnterStepMode");
    assert_eq!(unsafe { sm(i.c) }, ERROR);
    let cfg: f3::EnterConfigurationModeFn = f.sym("fmi3EnterConfigurationMode");
    assert_eq!(unsafe { cfg(i.c) }, ERROR);
    let clk: f3::GetClockFn = f.sym("fmi3GetClock");
    let mut v = 0u8;
    assert_eq!(unsafe { clk(i.c, [1u32].as_ptr(), 1, &mut v) }, ERROR);
    assert!(i.logged(ERROR, "no clocks"));
    let dd: f3::GetDirectionalDerivativeFn = f.sym("fmi3GetDirectionalDerivative");
    assert_eq!(
        unsafe { dd(i.c, null(), 0, null(), 0, null(), 0, null_mut(), 0) },
        ERROR
    );
    // Still in Step Mode: the step runs.
    assert_eq!(i.step(0.0, 0.1), (OK, false, 0.1));
    let term: f3::TerminateFn = f.sym("fmi3Terminate");
    assert_eq!(unsafe { term(i.c) }, OK);
    assert_eq!(i.step(0.1, 0.1).0, ERROR);
    assert!(i.logged(ERROR, "not allowed in state Terminated"));
    // NULL instance: fmi3Error, no crash.
    assert_eq!(unsafe { ev(null_mut()) }, ERROR);
}

#[test]
fn values_by_fmi3_reference_with_n_values_checked() {
    let f = Fmu3::load("Passthrough");
    let i = I::new(&f);
    let (u, y, gain, t) = (f.vr("u"), f.vr("y"), f.vr("gain"), f.vr("time"));
    // FMI 3.0, 2.4.7.4: the independent variable; here value reference 0.
    assert_eq!(
        f.vr("independent_time"),
        0,
        "Passthrough has a local `time` already"
    );
    assert_eq!(i.set_f64(&[gain], &[3.0]), OK);
    i.init(1.5);
    assert_eq!(i.set_f64(&[u], &[2.0]), OK);
    assert_eq!(i.step(1.5, 0.5), (OK, false, 2.0));
    assert_eq!(i.get_f64(&[y, 0, t], 3), (OK, vec![6.0, 2.0, 2.0]));
    // FMI 3.0, 2.2.6.2: nValues is the sum of the variables' sizes; any other is an error.
    assert_eq!(i.get_f64(&[y], 2).0, ERROR);
    assert!(i.logged(ERROR, "nValues = 2"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // An unknown reference, and one of another type, are errors.
    assert_eq!(i.get_f64(&[9999], 1).0, ERROR);
    assert!(i.logged(ERROR, "unknown value reference 9999"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    let g32: f3::GetInt32Fn = f.sym("fmi3GetInt32");
    let mut k = 0i32;
    assert_eq!(unsafe { g32(i.c, [u].as_ptr(), 1, &mut k, 1) }, ERROR);
    assert!(i.logged(ERROR, "of type Float64"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // A type the model lacks: any reference is an error, an empty call is not.
    let gf32: f3::GetFloat32Fn = f.sym("fmi3GetFloat32");
    let mut x = 0f32;
    assert_eq!(unsafe { gf32(i.c, null(), 0, null_mut(), 0) }, OK);
    assert_eq!(unsafe { gf32(i.c, [u].as_ptr(), 1, &mut x, 1) }, ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // Out of range, NaN, an output: refused, nothing written.
    assert_eq!(i.set_f64(&[u], &[1e7]), ERROR);
    assert!(i.logged(ERROR, "outside its range"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    assert_eq!(i.set_f64(&[u], &[f64::NAN]), ERROR);
    assert!(i.logged(ERROR, "is not finite"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    assert_eq!(i.set_f64(&[y], &[1.0]), ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // The references are checked before the values: an out-of-range value followed by an
    // unknown reference is reported as the reference; too few values as nValues.
    let ranges = || {
        let log = i.log.0.lock().unwrap();
        log.iter()
            .filter(|e| e.2.contains("outside its range"))
            .count()
    };
    let before = ranges();
    assert_eq!(i.set_f64(&[u, 9999], &[1e7, 1.0]), ERROR);
    assert!(i.logged(ERROR, "unknown value reference 9999"));
    assert_eq!(ranges(), before);
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    let s64: f3::SetFloat64Fn = f.sym("fmi3SetFloat64");
    assert_eq!(
        unsafe { s64(i.c, [u, gain].as_ptr(), 2, [1.0].as_ptr(), 1) },
        ERROR
    );
    assert!(i.logged(
        ERROR,
        "nValues = 1, but the 2 value references have 2 values"
    ));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    assert_eq!(i.get_f64(&[u], 1), (OK, vec![0.0]));
    // fmi3Boolean is C's bool: one byte, 0 or 1.
    let sb: f3::SetBooleanFn = f.sym("fmi3SetBoolean");
    let gb: f3::GetBooleanFn = f.sym("fmi3GetBoolean");
    let flag = f.vr("flag");
    assert_eq!(
        unsafe { sb(i.c, [flag].as_ptr(), 1, [0u8].as_ptr(), 1) },
        OK
    );
    let mut out = [7u8; 2];
    assert_eq!(
        unsafe { gb(i.c, [flag].as_ptr(), 1, out.as_mut_ptr(), 1) },
        OK
    );
    assert_eq!(out, [0, 7], "exactly one byte written");
    assert_eq!(
        unsafe { sb(i.c, [flag].as_ptr(), 1, [2u8].as_ptr(), 1) },
        ERROR
    );
}

#[test]
fn discarded_step_and_terminate_simulation() {
    let f = Fmu3::load("Passthrough");
    let i = I::new(&f);
    let (call, status) = (f.vr("fault_call"), f.vr("fault_status"));
    assert_eq!(i.set_f64(&[f.vr("fault_time")], &[0.2]), OK);
    assert_eq!(i.set_str(&[call, status], &["doStep", "discard"]), OK);
    i.init(0.0);
    assert_eq!(i.step(0.0, 0.1), (OK, false, 0.1));
    assert_eq!(i.step(0.1, 0.1), (OK, false, 0.2));
    // FMI 3.0, 4.2.1: fmi3Discard; lastSuccessfulTime is where the step started.
    assert_eq!(i.step(0.2, 0.1), (DISCARD, false, 0.2));
    assert!(i.logged(DISCARD, "injected fault in fmi3DoStep"));
    assert_eq!(i.reset(), OK);
    assert_eq!(i.set_str(&[call, status], &["doStep", "terminate"]), OK);
    assert_eq!(i.set_f64(&[f.vr("fault_time")], &[0.0]), OK);
    i.init(0.0);
    let (s, term, last) = i.step(0.0, 0.1);
    assert_eq!((s, term, last), (DISCARD, true, 0.0));
    let t: f3::TerminateFn = f.sym("fmi3Terminate");
    assert_eq!(unsafe { t(i.c) }, OK);
}

#[test]
fn fmu_state_round_trip_and_serialization() {
    let f = Fmu3::load("Passthrough");
    let i = I::new(&f);
    let (u, y, steps) = (f.vr("u"), f.vr("y"), f.vr("steps"));
    i.init(0.0);
    assert_eq!(i.set_f64(&[u], &[1.0]), OK);
    assert_eq!(i.step(0.0, 0.5).0, OK);
    let get: f3::GetFmuStateFn = f.sym("fmi3GetFMUState");
    let set: f3::SetFmuStateFn = f.sym("fmi3SetFMUState");
    let free: f3::FreeFmuStateFn = f.sym("fmi3FreeFMUState");
    let size: f3::SerializedFmuStateSizeFn = f.sym("fmi3SerializedFMUStateSize");
    let ser: f3::SerializeFmuStateFn = f.sym("fmi3SerializeFMUState");
    let de: f3::DeserializeFmuStateFn = f.sym("fmi3DeserializeFMUState");
    let gi: f3::GetInt32Fn = f.sym("fmi3GetInt32");
    let n_steps = |i: &I| {
        let mut n = -1;
        assert_eq!(unsafe { gi(i.c, [steps].as_ptr(), 1, &mut n, 1) }, OK);
        n
    };
    let mut s: Fmi3FmuState = null_mut();
    assert_eq!(unsafe { get(i.c, &mut s) }, OK);
    let mut n = 0usize;
    assert_eq!(unsafe { size(i.c, s, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(unsafe { ser(i.c, s, bytes.as_mut_ptr(), n) }, OK);
    // A wrong size is an error (FMI 3.0, 2.2.6.3), the state survives.
    assert_eq!(unsafe { ser(i.c, s, bytes.as_mut_ptr(), n - 1) }, ERROR);
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    assert_eq!(i.set_f64(&[u], &[5.0]), OK);
    assert_eq!(i.step(0.0, 0.5).0, OK);
    assert_eq!(i.step(0.5, 0.5).0, OK);
    assert_eq!(n_steps(&i), 2);
    assert_eq!(unsafe { set(i.c, s) }, OK);
    assert_eq!(n_steps(&i), 1);
    assert_eq!(i.get_f64(&[y, u, 0], 3), (OK, vec![1.0, 1.0, 0.5]));
    // Deserialized into a second state: the same.
    let mut s2: Fmi3FmuState = null_mut();
    assert_eq!(unsafe { de(i.c, bytes.as_ptr(), n, &mut s2) }, OK);
    assert_eq!(i.step(0.5, 0.5).0, OK);
    assert_eq!(unsafe { set(i.c, s2) }, OK);
    assert_eq!(i.get_f64(&[0], 1), (OK, vec![0.5]));
    // Garbage bytes: fmi3Error, no crash.
    let junk = [0xABu8; 16];
    let mut s3: Fmi3FmuState = null_mut();
    assert_eq!(
        unsafe { de(i.c, junk.as_ptr(), junk.len(), &mut s3) },
        ERROR
    );
    assert_eq!(i.reset(), OK);
    assert_eq!(unsafe { free(i.c, &mut s) }, OK);
    assert_eq!(unsafe { free(i.c, &mut s2) }, OK);
    assert!(s.is_null() && s2.is_null());
}

#[test]
fn logging_categories_dependencies_and_null_arguments() {
    let f = Fmu3::load("Passthrough");
    let i = I::new(&f);
    // FMI 3.0, 2.3.1 fmi3SetDebugLogging: the categories of <LogCategories>; another is an error.
    let dl: f3::SetDebugLoggingFn = f.sym("fmi3SetDebugLogging");
    let cats = [c"logEvents".as_ptr(), c"logPassthrough".as_ptr()];
    assert_eq!(unsafe { dl(i.c, FMI3_TRUE, 2, cats.as_ptr()) }, OK);
    assert!(f.xml.contains(r#"<Category name="logPassthrough""#));
    assert_eq!(
        unsafe { dl(i.c, FMI3_TRUE, 1, [c"logNoSuch".as_ptr()].as_ptr()) },
        ERROR
    );
    assert!(i.logged(ERROR, "unknown log category 'logNoSuch'"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // FMI 3.0, 2.2.10: an output's dependencies as <Output dependencies=""> says: none.
    let nd: f3::GetNumberOfVariableDependenciesFn = f.sym("fmi3GetNumberOfVariableDependencies");
    let y = f.vr("y");
    assert!(f.xml.contains(&format!(
        r#"<Output valueReference="{y}" dependencies=""/>"#
    )));
    let mut n = 99usize;
    assert_eq!(unsafe { nd(i.c, y, &mut n) }, OK);
    assert_eq!(n, 0);
    assert_eq!(unsafe { nd(i.c, f.vr("u"), &mut n) }, ERROR);
    assert!(i.logged(ERROR, "is not an output"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    // NULL outputs of fmi3DoStep and a NULL value array: fmi3Error, no crash.
    let d: f3::DoStepFn = f.sym("fmi3DoStep");
    let s = unsafe {
        d(
            i.c,
            0.0,
            0.1,
            1,
            null_mut(),
            null_mut(),
            null_mut(),
            null_mut(),
        )
    };
    assert_eq!(s, ERROR);
    assert!(i.logged(ERROR, "must not be NULL"));
    assert_eq!(i.reset(), OK);
    i.init(0.0);
    let g: f3::GetFloat64Fn = f.sym("fmi3GetFloat64");
    assert_eq!(unsafe { g(i.c, [y].as_ptr(), 1, null_mut(), 1) }, ERROR);
    assert!(i.logged(ERROR, "values is NULL"));
}
