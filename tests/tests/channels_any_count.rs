//! Any channel count without code: the controller and framework crates built for K = 3 (the
//! `GOS_FMU_CHANNELS` of `cargo xtask fmus --channels 3`) drive the 3-channel test plant
//! `NoisyLoop3` through the master, in the paper's wiring Pre → controller → Post → plant.
//!
//! The K = 3 binaries are built here, into their own target folder (`target/channels-test`),
//! so that this test needs nothing but `cargo xtask fmus` and does not rebuild the shipped
//! ones; the first run compiles the two crates' dependencies once.

use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use system_tests::{fmu_path, workspace_root};

const K: usize = 3;

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// The master's release binary, built by `cargo xtask fmus`.
fn master() -> PathBuf {
    let m = std::env::var_os("GOS_MASTER")
        .map(PathBuf::from)
        .unwrap_or_else(|| target_dir().join("release").join("master"));
    assert!(
        m.is_file(),
        "{} not found: run `cargo xtask fmus` first",
        m.display()
    );
    m
}

/// Builds the controller and framework libraries with `GOS_FMU_CHANNELS=3`; their paths.
fn build_k3() -> Vec<PathBuf> {
    let dir = target_dir().join("channels-test");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = system_tests::child::status(
        Command::new(cargo)
            .args([
                "build",
                "--release",
                "-p",
                "fmu_controller",
                "-p",
                "fmu_framework",
            ])
            .arg("--target-dir")
            .arg(&dir)
            .env("GOS_FMU_CHANNELS", K.to_string())
            .current_dir(workspace_root()),
    );
    assert!(status.success(), "building the K = 3 FMUs failed");
    ["fmu_controller", "fmu_framework"]
        .iter()
        .map(|c| dir.join("release").join(format!("lib{c}.so")))
        .collect()
}

/// Packages the model `id` of the library `so` as `out/<id>.fmu`.
fn package(so: &Path, id: &str, out: &Path) {
    type Describe = unsafe extern "C" fn(usize) -> *const c_char;
    let key = format!("modelIdentifier=\"{id}\"");
    // SAFETY: a library of this workspace, built just now; the symbol has this signature.
    let xml = unsafe {
        let lib = libloading::Library::new(so).unwrap();
        let describe = lib.get::<Describe>(b"gosFmuModelDescription\0").unwrap();
        (0..)
            .map_while(|i| {
                let p = describe(i);
                (!p.is_null()).then(|| CStr::from_ptr(p).to_str().unwrap().to_owned())
            })
            .find(|x| x.contains(&key))
            .unwrap_or_else(|| panic!("{} exports no {id}", so.display()))
    };
    let file = std::fs::File::create(out.join(format!("{id}.fmu"))).unwrap();
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", opts).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    zip.start_file(
        format!("binaries/linux64/{id}.so"),
        opts.unix_permissions(0o755),
    )
    .unwrap();
    zip.write_all(&std::fs::read(so).unwrap()).unwrap();
    zip.finish().unwrap();
}

/// The SSD of the framework wiring for K channels.
fn system_ssd() -> String {
    let comp = |name: &str, source: &str, conns: &[(String, &str)]| {
        let c: String = conns
            .iter()
            .map(|(n, kind)| {
                format!("<ssd:Connector name=\"{n}\" kind=\"{kind}\"><ssc:Real/></ssd:Connector>")
            })
            .collect();
        format!(
            "<ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" \
             source=\"resources/{source}.fmu\"><ssd:Connectors>{c}</ssd:Connectors></ssd:Component>"
        )
    };
    let each = |f: &dyn Fn(usize) -> Vec<(String, &'static str)>| -> Vec<(String, &'static str)> {
        (1..=K).flat_map(f).collect()
    };
    let pre = each(&|i| {
        vec![
            (format!("xR[{i}]"), "input"),
            (format!("yR[{i}]"), "input"),
            (format!("p[{i}]"), "input"),
            (format!("q[{i}]"), "input"),
            (format!("xC[{i}]"), "output"),
        ]
    });
    let ctrl = each(&|i| vec![(format!("x[{i}]"), "input"), (format!("y[{i}]"), "output")]);
    let post = each(&|i| {
        vec![
            (format!("yC[{i}]"), "input"),
            (format!("yR[{i}]"), "output"),
            (format!("p[{i}]"), "output"),
            (format!("q[{i}]"), "output"),
        ]
    });
    let plant = each(&|i| vec![(format!("u[{i}]"), "input"), (format!("x[{i}]"), "output")]);
    let mut connections = String::new();
    for i in 1..=K {
        for (a, ac, b, bc) in [
            ("plant", "x", "pre", "xR"),
            ("post", "yR", "pre", "yR"),
            ("post", "p", "pre", "p"),
            ("post", "q", "pre", "q"),
            ("pre", "xC", "ctrl", "x"),
            ("ctrl", "y", "post", "yC"),
            ("post", "yR", "plant", "u"),
        ] {
            connections += &format!(
                "<ssd:Connection startElement=\"{a}\" startConnector=\"{ac}[{i}]\" \
                 endElement=\"{b}\" endConnector=\"{bc}[{i}]\"/>\n"
            );
        }
    }
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:gos="urn:gos:ssp-execution" version="1.0" name="loop{K}">
  <ssd:System name="loop{K}">
    <ssd:Elements>
{}
{}
{}
{}
    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
    <ssc:Annotations>
      <ssc:Annotation type="org.gos.execution">
        <gos:Execution algorithm="gauss-seidel" order="pre,ctrl,post,plant" stepSize="0.1"/>
      </ssc:Annotation>
    </ssc:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="300.0"/>
</ssd:SystemStructureDescription>
"#,
        comp("pre", &format!("Preprocessing{K}"), &pre),
        comp("ctrl", &format!("Homeokinesis{K}"), &ctrl),
        comp("post", &format!("Postprocessing{K}"), &post),
        comp("plant", "NoisyLoop3", &plant),
    )
}

/// Runs the system; the recorded columns by name, or the master's stderr if it failed.
fn simulate(dir: &Path, extra: &[&str]) -> Result<Vec<(String, Vec<f64>)>, String> {
    let csv = dir.join("out.csv");
    let out = system_tests::child::output(
        Command::new(master())
            .arg("simulate")
            .arg(dir.join("loop.ssd"))
            .arg("-o")
            .arg(&csv)
            .arg("--quiet")
            .args(extra),
    );
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let mut cols: Vec<(String, Vec<f64>)> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|n| (n.trim_matches('"').to_string(), Vec::new()))
        .collect();
    for line in lines {
        for (c, x) in cols.iter_mut().zip(line.split(',')) {
            c.1.push(x.parse().unwrap());
        }
    }
    Ok(cols)
}

fn column<'a>(cols: &'a [(String, Vec<f64>)], name: &str) -> &'a [f64] {
    &cols
        .iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no column {name}"))
        .1
}

/// Mean |x| over the last `n` rows.
fn tail_mean_abs(x: &[f64], n: usize) -> f64 {
    x[x.len() - n..].iter().map(|v| v.abs()).sum::<f64>() / n as f64
}

#[test]
fn a_three_channel_controller_and_framework_self_organize_on_a_three_channel_plant() {
    let libs = build_k3();
    let dir = tempfile::tempdir().unwrap();
    let res = dir.path().join("resources");
    std::fs::create_dir_all(&res).unwrap();
    package(&libs[0], &format!("Homeokinesis{K}"), &res);
    package(&libs[1], &format!("Preprocessing{K}"), &res);
    package(&libs[1], &format!("Postprocessing{K}"), &res);
    std::fs::copy(fmu_path("NoisyLoop3"), res.join("NoisyLoop3.fmu")).unwrap();
    std::fs::write(dir.path().join("loop.ssd"), system_ssd()).unwrap();

    let on = simulate(dir.path(), &[]).expect("the K = 3 system runs");
    let off = simulate(dir.path(), &["--start-value", "ctrl.learning=false"])
        .expect("the K = 3 system runs without learning");
    for i in 1..=K {
        let y = column(&on, &format!("ctrl.y[{i}]"));
        assert_eq!(y.len(), 3001, "rows");
        assert!(y.iter().all(|v| v.is_finite() && v.abs() <= 1.0));
        let active = tail_mean_abs(y, 500);
        let still = tail_mean_abs(column(&off, &format!("ctrl.y[{i}]")), 500);
        eprintln!("channel {i}: mean |y| learning {active:.3}, without {still:.3}");
        // Self-organized: the loop left the noise level and stays active.
        assert!(active > 0.3, "channel {i}: mean |y| {active}");
        assert!(
            still < 0.12,
            "channel {i}: without learning mean |y| {still}"
        );
        // Post in its default mode (identity) passes the command through.
        assert_eq!(y, column(&on, &format!("post.yR[{i}]")));
    }

    // A mode that needs the wheeled robot's four wheels is refused, naming the mode and K.
    let err = simulate(dir.path(), &["--start-value", "post.mode=qlearning"])
        .expect_err("qlearning accepted for K = 3");
    assert!(
        err.contains("qlearning") && err.contains("k = 4") && err.contains("has 3"),
        "{err}"
    );
}
