//! Shared helpers of the master's integration tests: locating (or building) the test FMU and
//! writing hand-made FMU/SSP archives.
#![allow(dead_code)]

#[path = "../../../tests/src/child.rs"]
pub mod child;

use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The workspace root: the nearest folder above the package with the workspace's `Cargo.lock`
/// (the tests of `master` and of `master/cli` share this file).
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .find(|d| d.join("Cargo.lock").is_file())
        .expect("a workspace with Cargo.lock above the package")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join("target"))
}

/// Writes a zip with the given (name, bytes) entries.
pub fn write_zip(path: &Path, files: &[(&str, &[u8])]) {
    let f = std::fs::File::create(path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files {
        z.start_file(*name, opts.unix_permissions(0o755)).unwrap();
        z.write_all(bytes).unwrap();
    }
    z.finish().unwrap();
}

/// The entries of a zip archive, in order.
pub fn zip_entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut b = Vec::new();
            f.read_to_end(&mut b).unwrap();
            (f.name().to_string(), b)
        })
        .collect()
}

/// Writes the entries of [`zip_entries`] back (a name ending in `/` is a folder).
pub fn write_zip_entries(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().unix_permissions(0o755);
    for (name, bytes) in entries {
        if name.ends_with('/') {
            z.add_directory(name.trim_end_matches('/'), opts).unwrap();
        } else {
            z.start_file(name, opts).unwrap();
            z.write_all(bytes).unwrap();
        }
    }
    z.finish().unwrap();
}

/// A temporary folder with Passthrough.fmu in it, for SSDs that name it.
pub struct PassthroughDir {
    pub dir: tempfile::TempDir,
}

impl PassthroughDir {
    pub fn new() -> PassthroughDir {
        let dir = tempfile::tempdir().unwrap();
        std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
        PassthroughDir { dir }
    }

    /// Writes `text` to the file `name` in the folder.
    pub fn file(&self, name: &str, text: &str) -> PathBuf {
        let p = self.dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

/// The compiled test_fmu library (built in release mode if needed) and the XML of each of
/// its models.
pub fn test_fmu_lib() -> &'static (PathBuf, Vec<String>) {
    static LIB: OnceLock<(PathBuf, Vec<String>)> = OnceLock::new();
    LIB.get_or_init(|| {
        let so = target_dir().join("release").join("libtest_fmu.so");
        let built = child::output(
            Command::new(env!("CARGO"))
                .args(["build", "--release", "--quiet", "-p", "test_fmu"])
                .current_dir(workspace())
                .env("CARGO_TARGET_DIR", target_dir()),
        );
        assert!(
            built.status.success(),
            "building test_fmu failed: {}",
            String::from_utf8_lossy(&built.stderr)
        );
        type Describe = unsafe extern "C" fn(usize) -> *const c_char;
        // SAFETY: our own cdylib; the symbol has this signature.
        let xmls = unsafe {
            let lib = libloading::Library::new(&so).unwrap();
            let d: libloading::Symbol<Describe> = lib.get(b"gosFmuModelDescription\0").unwrap();
            let mut out = Vec::new();
            for i in 0.. {
                let p = d(i);
                if p.is_null() {
                    break;
                }
                out.push(CStr::from_ptr(p).to_str().unwrap().to_owned());
            }
            out
        };
        (so, xmls)
    })
}

/// The XML of one test model.
pub fn test_xml(id: &str) -> String {
    test_fmu_lib()
        .1
        .iter()
        .find(|x| x.contains(&format!("modelIdentifier=\"{id}\"")))
        .unwrap_or_else(|| panic!("test_fmu has no model {id}"))
        .clone()
}

/// A test FMU `id` (Passthrough, Counter): `target/fmu-test/<id>.fmu` when `cargo xtask fmus`
/// built it, else packaged here from a fresh build.
pub fn test_fmu(id: &str) -> PathBuf {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let shipped = workspace()
        .join("target")
        .join("fmu-test")
        .join(format!("{id}.fmu"));
    if shipped.is_file() && std::env::var_os("MASTER_TESTS_REBUILD_FMU").is_none() {
        return shipped;
    }
    let dir = target_dir().join("master-test-fmus");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(format!("{id}.fmu"));
    let (so, _) = test_fmu_lib();
    let xml = test_xml(id);
    // Write to a unique temporary name and rename: test binaries run in parallel.
    let tmp = dir.join(format!("{id}.{}.tmp", std::process::id()));
    write_zip(
        &tmp,
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (
                &format!("binaries/linux64/{id}.so"),
                &std::fs::read(so).unwrap(),
            ),
        ],
    );
    std::fs::rename(&tmp, &out).unwrap();
    out
}

pub fn passthrough() -> PathBuf {
    test_fmu("Passthrough")
}

/// A ring (or chain) SSD of Passthrough components p1..pn: p(i-1).y -> p(i).u, and pn.y -> p1.u
/// if `ring`. `extra` is inserted into the <ssd:System> (connections etc. are generated).
pub fn ring_ssd(n: usize, ring: bool, offset1: f64, source: &str, annotation: &str) -> String {
    let mut comps = String::new();
    for i in 1..=n {
        let params = if i == 1 {
            format!(
                r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters><ssv:Parameter name="offset"><ssv:Real value="{offset1}"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#
            )
        } else {
            String::new()
        };
        comps.push_str(&format!(
            r#"<ssd:Component name="p{i}" type="application/x-fmu-sharedlibrary" source="{source}"><ssd:Connectors><ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector><ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>{params}</ssd:Component>
"#
        ));
    }
    let mut cons = String::new();
    for i in 2..=n {
        cons.push_str(&format!(
            r#"<ssd:Connection startElement="p{}" startConnector="y" endElement="p{i}" endConnector="u"/>
"#,
            i - 1
        ));
    }
    if ring {
        cons.push_str(&format!(
            r#"<ssd:Connection startElement="p{n}" startConnector="y" endElement="p1" endConnector="u"/>
"#
        ));
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" xmlns:gos="urn:gos:ssp-execution" version="1.0" name="ring">
<ssd:System name="ring">
<ssd:Elements>
{comps}</ssd:Elements>
<ssd:Connections>
{cons}</ssd:Connections>
{annotation}
</ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#
    )
}

/// The packaged paper systems (`cargo xtask fmus` → `target/ssp`, or next to `$GOS_FMU_DIR`).
pub fn ssp_dir() -> PathBuf {
    let target = std::env::var_os("GOS_FMU_DIR")
        .map(|d| PathBuf::from(d).parent().unwrap().to_path_buf())
        .unwrap_or_else(|| workspace().join("target"));
    let d = target.join("ssp");
    assert!(
        d.join("wheeled_framework.ssp").is_file(),
        "{} has no systems: run `cargo xtask fmus` first (cargo xtask test does it)",
        d.display()
    );
    d
}

/// `target/ssp/<name>.ssp`.
pub fn ssp_path(name: &str) -> PathBuf {
    ssp_dir().join(format!("{name}.ssp"))
}

/// The Model Exchange FMU `fmu` run alone with `solver`: after 37 steps its state is saved, 60
/// steps are recorded, the state is restored and the 60 steps again: both records are equal.
pub fn assert_steps_repeat_after_restore(fmu: &Path, solver: master::Solver, label: &str) {
    use master::Recorder;
    let mut b = master::SystemBuilder::single_fmu(master::Fmu::load(fmu).unwrap());
    b.model_exchange(master::MeOptions {
        solver,
        ..Default::default()
    })
    .define_stop_time(true);
    let mut sys = b.build().unwrap();
    sys.run_steps(37).unwrap();
    let snap = sys.save_state().unwrap();
    let record = |sys: &mut master::System| {
        let mut r = master::Results::new();
        r.start(sys.columns()).unwrap();
        for _ in 0..60 {
            sys.step().unwrap();
            sys.record(&mut r).unwrap();
        }
        r
    };
    let first = record(&mut sys);
    sys.restore_state(&snap).unwrap();
    let again = record(&mut sys);
    let (a, b): (Vec<_>, Vec<_>) = (first.rows().collect(), again.rows().collect());
    assert_eq!(a, b, "{label}");
}

/// The C test FMU AllTypes3 (every FMI 3.0 type, arrays, a structural parameter), loaded.
pub fn all_types3() -> std::sync::Arc<master::Fmu> {
    let p = workspace().join("target/fmu3-test/AllTypes3.fmu");
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus3-c`",
        p.display()
    );
    master::Fmu::load(&p).unwrap()
}

/// Every instance isolated in a child process of the master's executable.
pub fn isolate_all() -> master::IsolateOptions {
    let exe = workspace().join("target/release/master");
    assert!(
        exe.is_file(),
        "{} is missing: cargo build --release -p master_cli",
        exe.display()
    );
    master::IsolateOptions {
        isolation: master::Isolation::All,
        executable: Some(exe),
        ..Default::default()
    }
}

/// `n` steps of `sys`, each recorded.
pub fn run_recorded(sys: &mut master::System, n: usize) -> master::Results {
    let mut r = master::Results::new();
    sys.start_recording(&mut r).unwrap();
    for _ in 0..n {
        sys.step().unwrap();
        sys.record(&mut r).unwrap();
    }
    r
}
