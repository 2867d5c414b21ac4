//! `master validate`: broken variants of a real FMU each give their line (FMI 2.0 section 2.2 for
//! the model description, sections 2.1 and 4 for the binary), and every shipped FMU and system
//! passes.

mod common;
use common::*;
use std::path::{Path, PathBuf};

/// Passthrough.fmu with its model description and files changed by `edit`.
fn variant(dir: &Path, name: &str, edit: impl Fn(&mut Vec<(String, Vec<u8>)>)) -> PathBuf {
    let mut e = zip_entries(&passthrough());
    edit(&mut e);
    let out = dir.join(format!("{name}.fmu"));
    write_zip_entries(&out, &e);
    out
}

/// Replaces `from` (which must occur) in the model description.
fn edit_xml(e: &mut [(String, Vec<u8>)], from: &str, to: &str) {
    let (_, xml) = e
        .iter_mut()
        .find(|(n, _)| n == "modelDescription.xml")
        .unwrap();
    let text = String::from_utf8(xml.clone()).unwrap();
    assert!(text.contains(from), "{from} not in the model description");
    *xml = text.replacen(from, to, 1).into_bytes();
}

fn validate(path: &Path) -> (i32, String) {
    let (code, out, err) = run_master(&["validate", path.to_str().unwrap()]);
    (code, format!("{out}{err}"))
}

fn assert_problem(path: &Path, needle: &str) {
    let (code, text) = validate(path);
    assert_eq!(code, 1, "{text}");
    assert!(
        text.lines().any(|l| l.contains(needle)),
        "no line with {needle:?}:\n{text}"
    );
}

#[test]
fn the_unchanged_fmu_passes() {
    let dir = tempfile::tempdir().unwrap();
    let same = variant(dir.path(), "same", |_| {});
    let (code, text) = validate(&same);
    assert_eq!(code, 0, "{text}");
    assert!(text.contains("no problems found"), "{text}");
}

#[test]
fn model_description_problems_each_give_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: Vec<(PathBuf, &str)> = vec![
        (
            variant(d, "no_output_entry", |e| {
                edit_xml(e, r#"      <Unknown index="2" dependencies=""/>"#, "")
            }),
            "output \"y\" is missing from <ModelStructure><Outputs>",
        ),
        (
            variant(d, "not_an_output", |e| {
                edit_xml(e, r#"<Unknown index="2" dependencies=""/>"#, r#"<Unknown index="1"/><Unknown index="2" dependencies=""/>"#)
            }),
            "<Outputs> lists \"u\", which is not an output",
        ),
        (
            variant(d, "calculated_with_start", |e| {
                edit_xml(
                    e,
                    r#"causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>"#,
                    r#"causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real start="2.0"/>"#,
                )
            }),
            "variable \"gain2\" has initial=\"calculated\" but a start value",
        ),
        (
            variant(d, "continuous_parameter", |e| {
                edit_xml(
                    e,
                    r#"name="gain" valueReference="2" description="tunable gain" causality="parameter" variability="tunable""#,
                    r#"name="gain" valueReference="2" description="tunable gain" causality="parameter" variability="continuous""#,
                )
            }),
            "variable \"gain\": causality=\"parameter\" with variability=\"continuous\" is not allowed",
        ),
        (
            variant(d, "no_initial_unknowns", |e| {
                edit_xml(
                    e,
                    "    <InitialUnknowns>\n      <Unknown index=\"2\" dependencies=\"1 3 4\"/>\n      <Unknown index=\"5\" dependencies=\"3\"/>\n    </InitialUnknowns>\n",
                    "",
                )
            }),
            "no <InitialUnknowns>, but these must be listed there: y, gain2",
        ),
        (
            variant(d, "duplicate_name", |e| {
                edit_xml(e, r#"name="offset""#, r#"name="gain""#)
            }),
            "the variable name \"gain\" is not unique",
        ),
        (
            variant(d, "undefined_unit", |e| {
                edit_xml(e, r#"<Real min="-100.0""#, r#"<Real unit="furlong" min="-100.0""#)
            }),
            "the unit \"furlong\" of variable \"gain\" is not defined",
        ),
        (
            variant(d, "undefined_type", |e| {
                edit_xml(e, r#"<Real min="-100.0""#, r#"<Real declaredType="Speed" min="-100.0""#)
            }),
            "the declared type \"Speed\" of variable \"gain\" is not defined",
        ),
        (
            variant(d, "input_without_start", |e| {
                edit_xml(e, r#"<Real min="-1000000.0" max="1000000.0" start="0.0"/>"#, r#"<Real min="-1000000.0" max="1000000.0"/>"#)
            }),
            "variable \"u\" has no start value",
        ),
        (
            variant(d, "initial_on_input", |e| {
                edit_xml(
                    e,
                    r#"description="input" causality="input" variability="continuous""#,
                    r#"description="input" causality="input" variability="continuous" initial="exact""#,
                )
            }),
            "variable \"u\" must not have an initial attribute",
        ),
        (
            variant(d, "missing_initial_unknown", |e| {
                edit_xml(e, "      <Unknown index=\"2\" dependencies=\"1 3 4\"/>\n", "")
            }),
            "\"y\" (initial calculated) is missing from <InitialUnknowns>",
        ),
        (
            variant(d, "bad_dependency", |e| {
                edit_xml(e, r#"<Unknown index="5" dependencies="3"/>"#, r#"<Unknown index="5" dependencies="42"/>"#)
            }),
            "<InitialUnknowns> dependencies of \"gain2\" name a variable that does not exist",
        ),
        (
            variant(d, "bad_index", |e| {
                edit_xml(e, r#"<Unknown index="5" dependencies="3"/>"#, r#"<Unknown index="99" dependencies="3"/>"#)
            }),
            "<InitialUnknowns><Unknown index=\"99\"> is not the index of a variable",
        ),
    ];
    for (fmu, needle) in cases {
        assert_problem(&fmu, needle);
    }
}

#[test]
fn binary_problems_each_give_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The model description claims another GUID than the binary was built for.
    let wrong_guid = variant(d, "wrong_guid", |e| edit_xml(e, "guid=\"{", "guid=\"{0"));
    assert_problem(
        &wrong_guid,
        "fmi2Instantiate with the model description's GUID failed",
    );
    let no_binary = variant(d, "no_binary", |e| {
        e.retain(|(n, _)| !n.starts_with("binaries/"))
    });
    assert_problem(
        &no_binary,
        "no binary binaries/linux64/Passthrough.so for modelIdentifier \"Passthrough\" (the archive has no binaries)",
    );
    let wrong_id = variant(d, "wrong_id", |e| {
        edit_xml(
            e,
            "modelIdentifier=\"Passthrough\"",
            "modelIdentifier=\"Passthru\"",
        )
    });
    assert_problem(
        &wrong_id,
        "no binary binaries/linux64/Passthru.so for modelIdentifier \"Passthru\" (binaries found: binaries/linux64/Passthrough.so)",
    );
    // A binary without fmi2GetStringStatus: its name in the dynamic symbol table is changed,
    // so the loader cannot find it (a real ELF file, as a broken exporter would ship).
    let missing_fn = variant(d, "missing_function", |e| {
        let (_, so) = e
            .iter_mut()
            .find(|(n, _)| n.ends_with("Passthrough.so"))
            .unwrap();
        let (from, to) = (b"fmi2GetStringStatus", b"fmi2GetStringStatuX");
        let mut hits = 0;
        for i in 0..so.len() - from.len() {
            if &so[i..i + from.len()] == from {
                so[i..i + from.len()].copy_from_slice(to);
                hits += 1;
            }
        }
        assert!(hits > 0);
    });
    assert_problem(
        &missing_fn,
        "the binary does not export fmi2GetStringStatus",
    );
}

#[test]
fn every_shipped_fmu_and_system_passes() {
    let mut files: Vec<PathBuf> = Vec::new();
    let ssp = ssp_dir();
    for dir in [ssp.parent().unwrap().join("fmu"), ssp] {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "fmu" || x == "ssp") {
                files.push(p);
            }
        }
    }
    assert!(files.len() >= 14, "{files:?}");
    for f in files {
        let (code, text) = validate(&f);
        assert_eq!(code, 0, "{}:\n{text}", f.display());
    }
}

#[test]
fn system_problems_each_give_their_line() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = ring_ssd(2, true, 1.0, "Passthrough.fmu", "");
    let write = |name: &str, text: String| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let ok = write("ok.ssd", ssd.clone());
    let (code, text) = validate(&ok);
    assert_eq!(code, 0, "{text}");
    let bad_conn = write(
        "bad_conn.ssd",
        ssd.replacen(
            r#"endElement="p2" endConnector="u""#,
            r#"endElement="p3" endConnector="u""#,
            1,
        ),
    );
    assert_problem(&bad_conn, "connection end p3.u: no element p3");
    let not_a_var = write(
        "not_a_var.ssd",
        ssd.replacen(
            r#"<ssd:Connector name="u" kind="input">"#,
            r#"<ssd:Connector name="uu" kind="input">"#,
            1,
        ),
    );
    assert_problem(
        &not_a_var,
        "component p1: connector uu is not a variable of its FMU",
    );
    // A connector's kind is its variable's causality (SSP 1.0 section 5.3.4), by the rule
    // `simulate` loads with: validate passes nothing that simulate refuses.
    let kind = write(
        "kind.ssd",
        ssd.replacen(
            r#"<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>"#,
            r#"<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector><ssd:Connector name="gain2" kind="parameter"><ssc:Real/></ssd:Connector>"#,
            1,
        ),
    );
    assert_problem(
        &kind,
        "component p1: connector gain2 has kind parameter but the FMU's variable has causality calculatedParameter",
    );
    let (code, _, err) = run_master(&["simulate", kind.to_str().unwrap(), "-o", "/dev/null"]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("connector gain2 has kind parameter but the FMU variable has causality calculatedParameter"),
        "{err}"
    );
    // A connection ends at an input, by the one rule validate and simulate share: a
    // parameter connector takes no value from a connection in this master.
    let into_parameter = write(
        "into_parameter.ssd",
        ssd.replacen(
            r#"<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>"#,
            r#"<ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector><ssd:Connector name="offset" kind="parameter"><ssc:Real/></ssd:Connector>"#,
            1,
        )
        .replacen(
            "</ssd:Connections>",
            r#"<ssd:Connection startElement="p2" startConnector="y" endElement="p1" endConnector="offset"/></ssd:Connections>"#,
            1,
        ),
    );
    assert_problem(
        &into_parameter,
        "connection p2.y → p1.offset ends at a connector of kind parameter, which takes no value here",
    );
    let (code, _, err) = run_master(&[
        "simulate",
        into_parameter.to_str().unwrap(),
        "-o",
        "/dev/null",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("p1.offset has causality parameter, a connection must end at an input"),
        "{err}"
    );
    let bad_binding = write(
        "bad_binding.ssd",
        ssd.replacen(
            r#"<ssv:Parameter name="offset">"#,
            r#"<ssv:Parameter name="ofset">"#,
            1,
        ),
    );
    // SSP 1.0 section 5.3.5: a name of a parameter source that matches no variable is
    // ignored, so a binding with a typo is valid; validate lists it as a warning.
    let (code, text) = validate(&bad_binding);
    assert_eq!(code, 0, "{text}");
    assert!(
        text.lines().any(|l| l.contains("warning:")
            && l.contains("parameter p1.ofset names no variable of the system: ignored")),
        "{text}"
    );
}

/// A system is opened as `simulate` opens it (one opener): an archive without
/// `SystemStructure.ssd` and an unreadable `.ssd` are one line naming the file.
#[test]
fn a_system_without_its_ssd_is_one_line_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let ssp = dir.path().join("empty.ssp");
    write_zip_entries(&ssp, &[("resources/x.txt".into(), b"x".to_vec())]);
    for command in ["validate", "simulate"] {
        let (code, out, err) = run_master(&[command, ssp.to_str().unwrap()]);
        assert_eq!(code, 1, "{command}: {out}{err}");
        assert!(
            format!("{out}{err}").contains(&format!(
                "{}: no SystemStructure.ssd in the SSP archive",
                ssp.display()
            )),
            "{command}: {out}{err}"
        );
    }
    let ssd = dir.path().join("missing.ssd");
    let (code, out, err) = run_master(&["validate", ssd.to_str().unwrap()]);
    assert_eq!(code, 1);
    assert!(
        format!("{out}{err}").contains(&ssd.display().to_string()),
        "{out}{err}"
    );
}
