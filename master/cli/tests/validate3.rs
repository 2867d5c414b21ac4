//! `master validate` on FMI 3.0 FMUs: every C test FMU (tests/test_fmu3_c, built by `cargo xtask
//! fmus` into target/fmu3-test) passes, and broken variants of AllTypes3 each give one line
//! naming the file and the line of the element at fault (FMI 3.0 section 2.4 for the model
//! description, sections 2.2.1, 2.3 and 4.2 for the binary's functions).

mod common;
use common::*;
use std::path::{Path, PathBuf};

const IDS: [&str; 4] = ["AllTypes3", "Discard3", "Terminate3", "Clock3"];

/// A C test FMU of FMI 3.0.
fn fmu3(id: &str) -> PathBuf {
    let p = workspace()
        .join("target")
        .join("fmu3-test")
        .join(format!("{id}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `cargo xtask fmus` first",
        p.display()
    );
    p
}

fn xml_of(e: &[(String, Vec<u8>)]) -> String {
    let (_, b) = e.iter().find(|(n, _)| n == "modelDescription.xml").unwrap();
    String::from_utf8(b.clone()).unwrap()
}

/// The 1-based line of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in the text"));
    text[..at].matches('\n').count() + 1
}

/// AllTypes3.fmu with `from` (which must occur) replaced by `to` in its model description.
fn xml_variant(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    let mut e = zip_entries(&fmu3("AllTypes3"));
    let (_, xml) = e
        .iter_mut()
        .find(|(n, _)| n == "modelDescription.xml")
        .unwrap();
    let text = String::from_utf8(xml.clone()).unwrap();
    assert!(text.contains(from), "{from} not in the model description");
    *xml = text.replacen(from, to, 1).into_bytes();
    let out = dir.join(format!("{name}.fmu"));
    write_zip_entries(&out, &e);
    out
}

/// AllTypes3.fmu whose binary has every `from` in its bytes (the dynamic symbol table among
/// them) replaced by `to` of the same length: a real ELF file without that exported name.
fn binary_variant(dir: &Path, name: &str, from: &str, to: &str) -> PathBuf {
    assert_eq!(from.len(), to.len());
    let mut e = zip_entries(&fmu3("AllTypes3"));
    let (_, so) = e
        .iter_mut()
        .find(|(n, _)| n == "binaries/x86_64-linux/AllTypes3.so")
        .unwrap();
    let (from, to) = (from.as_bytes(), to.as_bytes());
    let mut hits = 0;
    for i in 0..so.len() - from.len() {
        if &so[i..i + from.len()] == from {
            so[i..i + from.len()].copy_from_slice(to);
            hits += 1;
        }
    }
    assert!(hits > 0);
    let out = dir.join(format!("{name}.fmu"));
    write_zip_entries(&out, &e);
    out
}

fn validate(path: &Path) -> (i32, Vec<String>) {
    let (code, out, err) = run_master(&["validate", path.to_str().unwrap()]);
    assert!(code == 0 || code == 1, "{out}{err}");
    (code, out.lines().map(str::to_string).collect())
}

/// Exactly the problem lines that contain `needle`: one, starting with the file name (and the
/// model description's line where given).
fn assert_one_line(path: &Path, needle: &str, line: Option<usize>) {
    let (code, lines) = validate(path);
    assert_eq!(code, 1, "{lines:#?}");
    let hits: Vec<&String> = lines.iter().filter(|l| l.contains(needle)).collect();
    assert_eq!(hits.len(), 1, "want one line with {needle:?}:\n{lines:#?}");
    let mut prefix = format!("{}: ", path.display());
    if let Some(n) = line {
        prefix = format!("{}: modelDescription.xml:{n}: ", path.display());
    }
    assert!(
        hits[0].starts_with(&prefix),
        "{:?} does not start with {prefix:?}",
        hits[0]
    );
}

#[test]
fn every_c_test_fmu_passes() {
    for id in IDS {
        let path = fmu3(id);
        let (code, out, err) = run_master(&["validate", path.to_str().unwrap()]);
        assert_eq!(code, 0, "{id}:\n{out}{err}");
        assert!(out.trim().is_empty(), "{out}");
        assert!(err.contains("no problems found"), "{err}");
    }
}

#[test]
fn an_unpacked_fmu_folder_passes_and_its_binary_is_looked_for_under_x86_64_linux() {
    let dir = tempfile::tempdir().unwrap();
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu3("AllTypes3")).unwrap()).unwrap();
    z.extract(dir.path()).unwrap();
    let (code, lines) = validate(dir.path());
    assert_eq!(code, 0, "{lines:#?}");
    std::fs::remove_file(dir.path().join("binaries/x86_64-linux/AllTypes3.so")).unwrap();
    assert_one_line(dir.path(), "no binary ", None);
    assert_one_line(dir.path(), "binaries/x86_64-linux/AllTypes3.so", None);
}

#[test]
fn model_description_problems_each_give_their_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let xml = xml_of(&zip_entries(&fmu3("AllTypes3")));
    let line = |needle: &str| Some(line_of(&xml, needle));
    let cases: Vec<(PathBuf, &str, Option<usize>)> = vec![
        // Section 2.4.7.5 (and the XSD): an Int32 has no unit.
        (
            xml_variant(d, "unit_on_int", r#"<Int32 name="p_Int32""#, r#"<Int32 unit="m" name="p_Int32""#),
            "variable \"p_Int32\": attribute unit is not allowed on <Int32>",
            line(r#"name="p_Int32""#),
        ),
        // The XSD: an Int8's start is an xs:byte.
        (
            xml_variant(d, "int8_range", r#"start="-100""#, r#"start="-200""#),
            "the start value \"-200\" of variable \"p_Int8\" is out of the range of Int8",
            line(r#"name="p_Int8""#),
        ),
        // Section 2.4.7.4: names are unique.
        (
            xml_variant(d, "duplicate_name", r#"name="u_Int8""#, r#"name="p_Int8""#),
            "the variable name \"p_Int8\" is not unique",
            line(r#"name="u_Int8""#),
        ),
        // Section 2.4.7.4: value references are unique.
        (
            xml_variant(d, "duplicate_vr", r#"valueReference="32""#, r#"valueReference="31""#),
            "variable \"u_Int8\" has the value reference 31 of the variable at line 40",
            line(r#"name="u_Int8""#),
        ),
        // Section 2.4.7.4: a parameter is fixed or tunable.
        (
            xml_variant(
                d,
                "continuous_parameter",
                r#"causality="parameter" variability="fixed" declaredType="Gain""#,
                r#"causality="parameter" variability="continuous" declaredType="Gain""#,
            ),
            "variable \"p_Float64\": causality=\"parameter\" with variability=\"continuous\" is not allowed",
            line(r#"name="p_Float64""#),
        ),
        // Section 2.4.7.5: an input's initial is exact.
        (
            xml_variant(
                d,
                "calculated_input",
                r#"name="u_Float32" valueReference="12" causality="input""#,
                r#"name="u_Float32" valueReference="12" causality="input" initial="calculated""#,
            ),
            "variable \"u_Float32\": initial=\"calculated\" is not allowed",
            line(r#"name="u_Float32""#),
        ),
        // Section 2.4.7.5: an input has a start value.
        (
            xml_variant(d, "input_without_start", r#"unit="m" start="2.5""#, r#"unit="m""#),
            "variable \"u_Float64\" has no start value",
            line(r#"name="u_Float64""#),
        ),
        // Section 2.4.7.5: a calculated output has none.
        (
            xml_variant(
                d,
                "calculated_with_start",
                r#"name="y_Float64" valueReference="23" causality="output" variability="continuous" unit="m""#,
                r#"name="y_Float64" valueReference="23" causality="output" variability="continuous" unit="m" start="1""#,
            ),
            "variable \"y_Float64\" has initial=\"calculated\" but a start value",
            line(r#"name="y_Float64""#),
        ),
        // Section 2.4.7.5: an Enumeration names its type.
        (
            xml_variant(
                d,
                "enum_without_type",
                r#"variability="fixed" declaredType="Color" start="2""#,
                r#"variability="fixed" start="2""#,
            ),
            "variable \"p_Enumeration\" is an Enumeration without declaredType",
            line(r#"name="p_Enumeration""#),
        ),
        // Section 2.4.7.2: a Dimension's valueReference names a variable ...
        (
            xml_variant(d, "dimension_no_var", r#"<Dimension valueReference="210"/>"#, r#"<Dimension valueReference="999"/>"#),
            "the <Dimension> of variable \"y_dyn\" references value reference 999, which is no variable",
            line(r#"<Dimension valueReference="210"/>"#),
        ),
        // ... that is a structural parameter or a constant.
        (
            xml_variant(d, "dimension_parameter", r#"<Dimension valueReference="210"/>"#, r#"<Dimension valueReference="21"/>"#),
            "references \"p_Float64\" (line 37), which is neither a structural parameter nor a constant",
            line(r#"<Dimension valueReference="210"/>"#),
        ),
        // Section 2.4.8: an <Output> names an output ...
        (
            xml_variant(d, "output_not_output", r#"<Output valueReference="13"/>"#, r#"<Output valueReference="12"/>"#),
            "<Output> names \"u_Float32\", which is not an output",
            line(r#"<Output valueReference="13"/>"#),
        ),
        // ... every output has one ...
        (
            xml_variant(d, "output_missing", "    <Output valueReference=\"13\"/>\n", ""),
            "output \"y_Float32\" has no <ModelStructure><Output>",
            line(r#"name="y_Float32""#),
        ),
        // ... an element names an existing variable ...
        (
            xml_variant(d, "output_no_var", r#"<Output valueReference="13"/>"#, r#"<Output valueReference="9999"/>"#),
            "<Output valueReference=\"9999\"> names no variable",
            line(r#"<Output valueReference="13"/>"#),
        ),
        // ... and the initial unknowns are all listed.
        (
            xml_variant(d, "initial_unknown_missing", "    <InitialUnknown valueReference=\"13\"/>\n", ""),
            "\"y_Float32\" (initial calculated) has no <ModelStructure><InitialUnknown>",
            line(r#"name="y_Float32""#),
        ),
        (
            xml_variant(
                d,
                "initial_unknown_input",
                r#"<InitialUnknown valueReference="13"/>"#,
                r#"<InitialUnknown valueReference="13"/><InitialUnknown valueReference="12"/>"#,
            ),
            "<InitialUnknown> names \"u_Float32\", which is not an initial unknown",
            line(r#"<InitialUnknown valueReference="13"/>"#),
        ),
        // Section 2.4.1: the instantiationToken is required.
        (
            xml_variant(d, "no_token", r#"instantiationToken="{8c4e810f-3df3-4a00-8276-176fa3c9f003}""#, ""),
            "no instantiationToken attribute",
            line("<fmiModelDescription"),
        ),
    ];
    assert!(cases.len() >= 10);
    for (fmu, needle, line) in cases {
        assert_one_line(&fmu, needle, line);
    }
}

#[test]
fn binary_problems_each_give_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The token the binary checks differs from the description's.
    let token = xml_variant(
        d,
        "wrong_token",
        "instantiationToken=\"{8",
        "instantiationToken=\"{9",
    );
    assert_one_line(
        &token,
        "fmi3InstantiateCoSimulation with the model description's instantiationToken failed: it returned NULL: [logStatusError] fmi3InstantiateCoSimulation: wrong instantiation token",
        None,
    );
    // FMI 3.0 section 4.2: a Co-Simulation FMU has fmi3DoStep.
    let no_do_step = binary_variant(d, "no_do_step", "fmi3DoStep", "fmi3DoStop");
    assert_one_line(
        &no_do_step,
        "the binary does not export fmi3DoStep (every Co-Simulation FMU needs them",
        None,
    );
    // canSerializeFMUState="true" promises the serialization functions.
    let no_serialize = binary_variant(
        d,
        "no_serialize",
        "fmi3SerializeFMUState",
        "fmi3SerializeFMUStatX",
    );
    assert_one_line(
        &no_serialize,
        "the binary does not export fmi3SerializeFMUState, which canSerializeFMUState=\"true\" promises",
        None,
    );
    // Section 2.2.1: even a function of a capability not declared is exported.
    let no_clock = binary_variant(d, "no_get_clock", "fmi3GetClock", "fmi3GetClocX");
    assert_one_line(
        &no_clock,
        "the binary does not export fmi3GetClock (FMI 3.0 section 2.2.1: every function is exported",
        None,
    );
    // Section 2.5.1: the binary of x86_64 Linux is in binaries/x86_64-linux.
    let mut e = zip_entries(&fmu3("AllTypes3"));
    for (n, _) in e.iter_mut() {
        if n.starts_with("binaries/x86_64-linux/") {
            *n = n.replace("x86_64-linux", "linux64");
        }
    }
    let old_platform = d.join("old_platform.fmu");
    write_zip_entries(&old_platform, &e);
    assert_one_line(
        &old_platform,
        "no binary binaries/x86_64-linux/AllTypes3.so for modelIdentifier \"AllTypes3\" (binaries found: binaries/linux64/AllTypes3.so)",
        None,
    );
}
