//! Bad values at run time through the `master` binary: an Inf produced mid-run by one FMU and
//! fed into Homeokinesis1 stops the simulation with a non-zero exit status and a message that
//! names the component, the variable and the time; the rows computed before are in the CSV.
//! Needs the FMUs of `cargo xtask fmus` (target/fmu, target/fmu-test).

mod common;
use std::path::{Path, PathBuf};
use std::process::Command;

fn fmu(dir: &str, id: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let env = if dir == "fmu" {
        "GOS_FMU_DIR"
    } else {
        "GOS_FMU_TEST_DIR"
    };
    let d = std::env::var_os(env)
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target").join(dir));
    let p = d.join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} missing: run `cargo xtask fmus`",
        p.display()
    );
    p
}

/// src (Passthrough, y = 1.7e308) drives ctrl1 (saturates: y -> 1 after one step) and both
/// p_in[1] and q_in[1] of post (Postprocessing4, mode external: yR = p*yC + q). At t = 0.1
/// yR = 1.7e308 (finite); at t = 0.2 yC = 1 and yR = 1.7e308 + 1.7e308 = +Inf, which the
/// master must hand to ctrl2.x[1] (Homeokinesis1): rejected, run stopped.
const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="inf">
  <ssd:System name="inf">
    <ssd:Elements>
      <ssd:Component name="src" source="resources/Passthrough.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
          <ssv:Parameter name="offset"><ssv:Real value="1.7e308"/></ssv:Parameter>
        </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="ctrl1" source="resources/Homeokinesis1.fmu"/>
      <ssd:Component name="post" source="resources/Postprocessing4.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
          <ssv:Parameter name="mode"><ssv:String value="external"/></ssv:Parameter>
        </ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="ctrl2" source="resources/Homeokinesis1.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="src" startConnector="y" endElement="ctrl1" endConnector="x[1]"/>
      <ssd:Connection startElement="src" startConnector="y" endElement="post" endConnector="p_in[1]"/>
      <ssd:Connection startElement="src" startConnector="y" endElement="post" endConnector="q_in[1]"/>
      <ssd:Connection startElement="ctrl1" startConnector="y[1]" endElement="post" endConnector="yC[1]"/>
      <ssd:Connection startElement="post" startConnector="yR[1]" endElement="ctrl2" endConnector="x[1]"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="10.0"/>
</ssd:SystemStructureDescription>
"#;

#[test]
fn inf_fed_into_homeokinesis1_stops_the_run_naming_component_variable_and_time() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("resources")).unwrap();
    for (d, id) in [
        ("fmu-test", "Passthrough"),
        ("fmu", "Homeokinesis1"),
        ("fmu", "Postprocessing4"),
    ] {
        std::fs::copy(fmu(d, id), dir.path().join(format!("resources/{id}.fmu"))).unwrap();
    }
    let ssd = dir.path().join("inf.ssd");
    std::fs::write(&ssd, SSD).unwrap();
    let csv = dir.path().join("out.csv");
    let out = common::child::output(
        Command::new(env!("CARGO_BIN_EXE_master"))
            .arg("simulate")
            .arg(&ssd)
            .args([
                "--step-size",
                "0.1",
                "--record",
                "post.yR[1],ctrl1.y[1],ctrl2.y[1]",
                "-o",
            ])
            .arg(&csv),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "exit status {:?}; stderr: {err}",
        out.status
    );
    // Component, call, time, variable and the value, e.g.
    // "ctrl2: fmi2SetReal returned fmi2Error at t = 0.2: fmi2SetReal: value inf of 'x[1]' ..."
    assert!(err.contains("ctrl2"), "component not named: {err}");
    assert!(err.contains("x[1]"), "variable not named: {err}");
    assert!(err.contains("t = 0.2"), "time not named: {err}");
    assert!(err.contains("inf"), "value not shown: {err}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    let times: Vec<f64> = rows.iter().map(|r| r[0].parse().unwrap()).collect();
    // Every row up to the failing communication point, none after it.
    assert!(
        times.len() >= 2 && times[0] == 0.0 && (times[1] - 0.1).abs() < 1e-12,
        "{text}"
    );
    assert!(times.iter().all(|&t| t <= 0.2 + 1e-12), "{text}");
    assert_eq!(
        rows[1][1].parse::<f64>().ok(),
        Some(1.7e308),
        "post.yR[1] at 0.1: {text}"
    );
}
