//! Loading real and broken FMUs, and the instance API on the Passthrough test FMU.

mod common;
use common::*;
use master::{Error, Fmu, LogLevel, Value};
use std::path::PathBuf;

fn load_err(path: &std::path::Path) -> String {
    Fmu::load(path).map(|_| ()).unwrap_err().to_string()
}

struct Broken {
    _dir: tempfile::TempDir,
    path: PathBuf,
}

/// An FMU archive with the given entries.
fn broken(files: &[(&str, &[u8])]) -> Broken {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("Broken.fmu");
    write_zip(&path, files);
    Broken { _dir: dir, path }
}

fn so_bytes() -> Vec<u8> {
    std::fs::read(&test_fmu_lib().0).unwrap()
}

#[test]
fn not_a_zip() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("x.fmu");
    std::fs::write(&p, b"this is not a zip file").unwrap();
    let e = load_err(&p);
    assert!(
        e.contains("x.fmu") && e.contains("not a zip archive"),
        "{e}"
    );
    let e = load_err(&dir.path().join("missing.fmu"));
    assert!(e.contains("no such file"), "{e}");
}

#[test]
fn no_model_description() {
    let b = broken(&[("binaries/linux64/Passthrough.so", &so_bytes())]);
    let e = load_err(&b.path);
    assert!(e.contains("no modelDescription.xml"), "{e}");
}

#[test]
fn zip_slip_is_refused() {
    let b = broken(&[
        ("modelDescription.xml", test_xml("Passthrough").as_bytes()),
        ("../evil.txt", b"x"),
    ]);
    let e = load_err(&b.path);
    assert!(e.contains("refusing zip entry \"../evil.txt\""), "{e}");
    assert!(!b
        .path
        .parent()
        .unwrap()
        .parent()
        .unwrap()
        .join("evil.txt")
        .exists());
}

#[test]
fn malformed_xml_and_versions_inside_an_fmu() {
    let so = so_bytes();
    let xml = test_xml("Passthrough");
    let cut = &xml[..xml.len() / 2];
    let b = broken(&[
        ("modelDescription.xml", cut.as_bytes()),
        ("binaries/linux64/Passthrough.so", &so),
    ]);
    let e = load_err(&b.path);
    assert!(
        e.contains("Broken.fmu/modelDescription.xml:") && e.contains("malformed XML"),
        "{e}"
    );
    // FMI 1.0 is refused; an FMI 2.0 description relabelled 3.0 lacks what FMI 3.0 requires
    // (FMI 3.0 section 2.4.1: instantiationToken).
    for (v, expected) in [
        ("1.0", "FMI 1.0 is not supported"),
        (
            "3.0",
            "<fmiModelDescription> has no attribute instantiationToken",
        ),
    ] {
        let x = xml.replace(r#"fmiVersion="2.0""#, &format!(r#"fmiVersion="{v}""#));
        let b = broken(&[
            ("modelDescription.xml", x.as_bytes()),
            ("binaries/linux64/Passthrough.so", &so),
        ]);
        let e = load_err(&b.path);
        assert!(e.contains(expected), "{e}");
    }
    let start = xml.find("<CoSimulation").unwrap();
    let end = start + xml[start..].find("/>").unwrap() + 2;
    let x = format!("{}{}", &xml[..start], &xml[end..]);
    let b = broken(&[
        ("modelDescription.xml", x.as_bytes()),
        ("binaries/linux64/Passthrough.so", &so),
    ]);
    let e = load_err(&b.path);
    assert!(
        e.contains("neither a Co-Simulation nor a Model Exchange FMU"),
        "{e}"
    );
}

#[test]
fn missing_binary_and_wrong_binary_name() {
    let xml = test_xml("Passthrough");
    let b = broken(&[("modelDescription.xml", xml.as_bytes())]);
    let e = load_err(&b.path);
    assert!(
        e.contains("no binary binaries/linux64/Passthrough.so") && e.contains("no binaries at all"),
        "{e}"
    );
    let so = so_bytes();
    let b = broken(&[
        ("modelDescription.xml", xml.as_bytes()),
        ("binaries/linux64/passthrough.so", &so),
        ("binaries/win64/Passthrough.dll", b"MZ"),
    ]);
    let e = load_err(&b.path);
    assert!(
        e.contains(
            "binaries found: binaries/linux64/passthrough.so, binaries/win64/Passthrough.dll"
        ),
        "{e}"
    );
}

#[test]
fn missing_symbol_is_named() {
    // A real shared library that is no FMU: dlopen works, the first FMI symbol is missing.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
    ]
    .iter()
    .find(|p| std::path::Path::new(p).exists())
    .expect("libm");
    let b = broken(&[
        ("modelDescription.xml", test_xml("Passthrough").as_bytes()),
        (
            "binaries/linux64/Passthrough.so",
            &std::fs::read(libm).unwrap(),
        ),
    ]);
    let e = load_err(&b.path);
    assert!(
        e.contains("does not export the function fmi2GetTypesPlatform"),
        "{e}"
    );
    // Not even a shared object.
    let b = broken(&[
        ("modelDescription.xml", test_xml("Passthrough").as_bytes()),
        ("binaries/linux64/Passthrough.so", b"garbage"),
    ]);
    let e = load_err(&b.path);
    assert!(
        e.contains("cannot load binaries/linux64/Passthrough.so"),
        "{e}"
    );
}

#[test]
fn guid_mismatch_fails_instantiate() {
    let fmu = Fmu::load(&passthrough()).unwrap();
    let e = fmu
        .instantiate_with_guid(
            "inst",
            "{00000000-0000-0000-0000-000000000000}",
            LogLevel::Quiet,
        )
        .unwrap_err();
    let s = e.to_string();
    assert!(
        matches!(
            e,
            Error::Fmi {
                function: "fmi2Instantiate",
                ..
            }
        ),
        "{s}"
    );
    assert!(s.starts_with("inst: fmi2Instantiate"), "{s}");
    assert!(
        s.to_lowercase().contains("guid"),
        "the FMU's reason is in the message: {s}"
    );
}

#[test]
fn resource_uri_is_an_absolute_file_uri() {
    let fmu = Fmu::load(&passthrough()).unwrap();
    let uri = fmu.resource_uri();
    assert!(
        uri.starts_with("file:///") && uri.ends_with("/resources"),
        "{uri}"
    );
    assert!(fmu.root().join("modelDescription.xml").is_file());
}

#[test]
fn instance_api_roundtrip() {
    let fmu = Fmu::load(&passthrough()).unwrap();
    let md = &fmu.md;
    let vr = |n: &str| md.variable(n).unwrap().value_reference;
    let mut inst = fmu.instantiate("p", LogLevel::Quiet).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr("gain"), vr("offset")], &[3.0, 0.5])
        .unwrap();
    inst.set_string(&[vr("label")], &["hello"]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut g2 = [0.0];
    inst.get_real(&[vr("gain2")], &mut g2).unwrap();
    assert_eq!(g2[0], 6.0);
    assert_eq!(
        inst.get_string(&[vr("label")]).unwrap(),
        vec!["hello".to_string()]
    );
    inst.set_real(&[vr("u")], &[2.0]).unwrap();
    inst.set_integer(&[vr("k")], &[4]).unwrap();
    inst.set_boolean(&[vr("flag")], &[0]).unwrap();
    inst.do_step(0.0, 0.1).unwrap();
    let mut y = [0.0];
    inst.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], 3.0 * 2.0 + 0.5);
    let mut ints = [0, 0];
    inst.get_integer(&[vr("steps"), vr("k_out")], &mut ints)
        .unwrap();
    assert_eq!(ints, [1, 4]);
    let mut b = [0];
    inst.get_boolean(&[vr("flag_out")], &mut b).unwrap();
    assert_eq!(b[0], 1);

    // FMU state: save, change, restore, continue identically.
    let bytes = inst.save_state_bytes().unwrap();
    let st = inst.get_fmu_state().unwrap();
    inst.set_real(&[vr("u")], &[-1.0]).unwrap();
    inst.do_step(0.1, 0.1).unwrap();
    inst.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], -3.0 + 0.5);
    inst.set_fmu_state(&st).unwrap();
    inst.free_fmu_state(st).unwrap();
    inst.do_step(0.1, 0.1).unwrap();
    inst.get_real(&[vr("y")], &mut y).unwrap();
    assert_eq!(y[0], 6.5, "restored state has u = 2 again");
    inst.restore_state_bytes(&bytes).unwrap();
    inst.get_integer(&[vr("steps")], &mut ints[..1]).unwrap();
    assert_eq!(ints[0], 1, "deserialized state is after one step");

    // Errors name instance, function and time.
    let e = inst.set_real(&[9999], &[1.0]).unwrap_err().to_string();
    assert!(
        e.starts_with("p: fmi2SetReal returned fmi2Error at t = "),
        "{e}"
    );
    let e = inst.set_real(&[0, 1], &[1.0]).unwrap_err().to_string();
    assert!(e.contains("2 value references but 1 values"), "{e}");
    // The FMU is now in its error state: only freeing is left (Drop does it).
    drop(inst);
    let _ = Value::Real(0.0);
}

#[test]
fn two_models_in_one_binary_and_guid_dispatch() {
    let counter = Fmu::load(&test_fmu("Counter")).unwrap();
    assert_eq!(counter.md.co_simulation.model_identifier, "Counter");
    let mut b = master::SystemBuilder::single_fmu(counter);
    b.set_text("n0=40")
        .unwrap()
        .stop_time(1.0)
        .step_size(0.25)
        .log_level(LogLevel::Quiet);
    let mut sys = b.build().unwrap();
    let mut res = master::Results::new();
    sys.simulate(&mut res, None).unwrap();
    assert_eq!(res.columns, vec!["n"]);
    assert_eq!(res.column("n").unwrap(), vec![40.0, 41.0, 42.0, 43.0, 44.0]);
    assert_eq!(res.times(), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
}

/// A String parameter with a fixed set of values (Post's `mode`) refuses any other value in
/// `fmi2SetString` itself, naming the allowed ones (FMI 2.0 section 2.1.7:
/// a set call may return fmi2Error for a value it cannot take).
#[test]
fn a_string_enum_refuses_other_values_at_set_time() {
    let dir = std::env::var_os("GOS_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join("target/fmu"));
    let fmu = Fmu::load(&dir.join("Postprocessing4.fmu")).unwrap();
    let vr = fmu.md.variable("mode").unwrap().value_reference;
    let mut inst = fmu.instantiate("post", LogLevel::Quiet).unwrap();
    inst.set_string(&[vr], &["qlearning"]).unwrap();
    let e = inst.set_string(&[vr], &["qlearn"]).unwrap_err().to_string();
    assert!(e.contains("fmi2SetString") && e.contains("qlearn"), "{e}");
    for allowed in ["identity", "fixed", "external", "schedule", "qlearning"] {
        assert!(e.contains(allowed), "{e}");
    }
}
