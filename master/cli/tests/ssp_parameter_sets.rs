//! A parameter set that names more than the system uses, as OMSimulator's `embrace` system
//! binds 165 values of which only the mapped ones exist in its FMUs. SSP 1.0 section 5.3.5 (the
//! text of `ssd:ParameterBinding`): names of the parameter source that match no variable "are
//! ignored if no matching variable is found". The master applies what resolves, warns once per
//! parameter set with the count and the first names, and `validate` lists every name.

mod common;
use common::*;
use std::path::Path;

/// 2 of the set's 14 parameters are mapped onto p2's gain and offset; the other 12 name
/// nothing of the system.
fn write_system(dir: &Path) -> std::path::PathBuf {
    std::fs::copy(passthrough(), dir.join("Passthrough.fmu")).unwrap();
    let mut params = String::from(
        r#"<ssv:Parameter name="Gain"><ssv:Real value="3"/></ssv:Parameter>
<ssv:Parameter name="Offset"><ssv:Real value="0.5"/></ssv:Parameter>
"#,
    );
    for i in 0..12 {
        params.push_str(&format!(
            r#"<ssv:Parameter name="Extra{i}"><ssv:Real value="{i}"/></ssv:Parameter>
"#
        ));
    }
    std::fs::write(
        dir.join("plant.ssv"),
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="plant">
<ssv:Parameters>
{params}</ssv:Parameters>
</ssv:ParameterSet>
"#
        ),
    )
    .unwrap();
    std::fs::write(
        dir.join("plant.ssm"),
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0">
<ssm:MappingEntry source="Gain" target="p2.gain"/>
<ssm:MappingEntry source="Offset" target="p2.offset"/>
</ssm:ParameterMapping>
"#,
    )
    .unwrap();
    // p1.y = 1 (its own binding offset = 1, u = 0), p2.y = 3 * p1.y + 0.5.
    let ssd = ring_ssd(2, false, 1.0, "Passthrough.fmu", "").replacen(
        "<ssd:System name=\"ring\">\n",
        "<ssd:System name=\"ring\">\n<ssd:ParameterBindings><ssd:ParameterBinding source=\"plant.ssv\"><ssd:ParameterMapping source=\"plant.ssm\"/></ssd:ParameterBinding></ssd:ParameterBindings>\n",
        1,
    );
    let path = dir.join("embrace_like.ssd");
    std::fs::write(&path, ssd).unwrap();
    path
}

#[test]
fn the_mapped_values_apply_and_the_rest_is_one_warning() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = write_system(dir.path());
    let out = dir.path().join("out.csv");
    let (code, _, err) = run_master(&[
        "simulate",
        ssd.to_str().unwrap(),
        "--record",
        "p1.y,p2.y,p2.gain,p2.offset",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.contains("warning")).collect();
    assert_eq!(warnings.len(), 1, "one warning for the one set:\n{err}");
    let w = warnings[0];
    for needle in [
        "plant.ssv",
        "embrace_like.ssd:4",
        "12 parameters name no variable of the system",
        "SSP 1.0 section 5.3.5",
        "Extra0, Extra1, Extra2, Extra3, Extra4, ...",
    ] {
        assert!(w.contains(needle), "{needle:?} not in {w:?}");
    }
    assert!(!w.contains("Extra5"), "only the first names: {w}");

    let csv = std::fs::read_to_string(&out).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|h| h.trim_matches('"'))
        .collect();
    let last: Vec<f64> = lines
        .last()
        .unwrap()
        .split(',')
        .map(|v| v.parse().unwrap())
        .collect();
    let col = |name: &str| {
        let i = header.iter().position(|h| *h == name);
        last[i.unwrap_or_else(|| panic!("no column {name} in {header:?}"))]
    };
    assert_eq!(col("p2.gain"), 3.0);
    assert_eq!(col("p2.offset"), 0.5);
    assert_eq!(col("p1.y"), 1.0);
    assert_eq!(col("p2.y"), 3.5);
}

#[test]
fn validate_lists_every_ignored_name_and_passes() {
    let dir = tempfile::tempdir().unwrap();
    let ssd = write_system(dir.path());
    let (code, out, err) = run_master(&["validate", ssd.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    let listed: Vec<&str> = out
        .lines()
        .filter(|l| l.contains("warning:") && l.contains("names no variable of the system"))
        .collect();
    assert_eq!(listed.len(), 12, "{out}");
    for i in 0..12 {
        assert!(
            listed
                .iter()
                .any(|l| l.contains(&format!("parameter Extra{i} "))),
            "Extra{i} not listed:\n{out}"
        );
    }
    assert!(!out.contains("Gain") && !out.contains("Offset"), "{out}");
}
