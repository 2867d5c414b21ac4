//! SSP 1.0 transformations, parameter mappings, system connectors and nested systems, run
//! through the master on real Passthrough FMUs (`y = gain*u + offset`, `k_out` = k of the
//! last step, `flag_out` = not flag of the last step). Every expected value is worked out by
//! hand in the test.

mod common;
use common::*;
use master::{ssp, LogLevel, Results};
use std::path::{Path, PathBuf};

/// An SSD with `body` inside `<ssd:System name="top">`, in the folder.
trait SsdBody {
    fn ssd(&self, body: &str) -> PathBuf;
}

impl SsdBody for PassthroughDir {
    fn ssd(&self, body: &str) -> PathBuf {
        self.file(
            "sys.ssd",
            &format!(
                r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping"
    xmlns:gos="urn:gos:ssp-execution" version="1.0" name="conf">
<ssd:System name="top">
{body}
</ssd:System>
<ssd:DefaultExperiment startTime="0" stopTime="0.3"/>
</ssd:SystemStructureDescription>
"#
            ),
        )
    }
}

/// A Passthrough component with inline parameters (`name`, ssv element).
fn comp(name: &str, params: &[(&str, &str)]) -> String {
    comp_src(name, "Passthrough.fmu", params)
}

fn comp_src(name: &str, src: &str, params: &[(&str, &str)]) -> String {
    let ps: String = params
        .iter()
        .map(|(n, v)| format!(r#"<ssv:Parameter name="{n}">{v}</ssv:Parameter>"#))
        .collect();
    let pb = if params.is_empty() {
        String::new()
    } else {
        format!(
            r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="s"><ssv:Parameters>{ps}</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#
        )
    };
    format!(
        r#"<ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="{src}">{pb}</ssd:Component>"#
    )
}

fn real(x: f64) -> String {
    format!(r#"<ssv:Real value="{x}"/>"#)
}

const GS_AB: &str = r#"<ssc:Annotations><ssc:Annotation type="org.gos.execution"><gos:Execution algorithm="gauss-seidel" order="a,b" stepSize="0.1"/></ssc:Annotation></ssc:Annotations>"#;

fn run(path: &Path, record: &str) -> Results {
    // What simulate runs, `master validate` accepts.
    let problems = master::validate::validate(path).problems;
    assert!(problems.is_empty(), "validate: {problems:#?}");
    let mut b = ssp::load(path).unwrap_or_else(|e| panic!("{e}")).builder;
    b.log_level(LogLevel::Quiet)
        .record(master::RecordSelection::parse(record));
    let mut sys = b.build().unwrap_or_else(|e| panic!("{e}"));
    let mut r = Results::new();
    sys.simulate(&mut r, None).unwrap_or_else(|e| panic!("{e}"));
    r
}

fn err_of(path: &Path) -> String {
    let l = match ssp::load(path) {
        Err(e) => return e.to_string(),
        Ok(l) => l,
    };
    let mut b = l.builder;
    b.log_level(LogLevel::Quiet);
    let mut sys = match b.build() {
        Err(e) => return e.to_string(),
        Ok(s) => s,
    };
    let mut r = Results::new();
    sys.simulate(&mut r, None).unwrap_err().to_string()
}

fn last(r: &Results, col: &str) -> f64 {
    *r.column(col)
        .unwrap_or_else(|| panic!("no column {col}"))
        .last()
        .unwrap()
}

/// SSP 1.0 section 5.6.2 (ssc:LinearTransformation on a Connection): the end connector gets
/// `factor * start + offset`. a.y = 1.5 (offset, u = 0), so b.u = 2 * 1.5 + 0.25 = 3.25 and
/// b.y = 3.25; without the transformation b.u would be 1.5.
#[test]
fn linear_transformation_scales_and_offsets_the_value() {
    let d = PassthroughDir::new();
    let body = format!(
        r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"><ssc:LinearTransformation factor="2" offset="0.25"/></ssd:Connection></ssd:Connections>{GS_AB}"#,
        comp("a", &[("offset", &real(1.5))]),
        comp("b", &[])
    );
    let r = run(&d.ssd(&body), "a.y,b.u,b.y");
    // Row 0 shows the inputs as the FMU had them before the first propagation.
    assert_eq!(r.column("b.u").unwrap()[1..], [3.25; 3]);
    assert_eq!(last(&r, "b.y"), 3.25);
    assert_eq!(last(&r, "a.y"), 1.5, "the source keeps its own value");

    // Defaults (XSD): factor 1, offset 0.
    let body = body.replace(r#"factor="2" offset="0.25""#, r#"offset="-1""#);
    assert_eq!(last(&run(&d.ssd(&body), "b.u"), "b.u"), 0.5);
    let body = body.replace(r#"offset="-1""#, r#"factor="-4""#);
    assert_eq!(last(&run(&d.ssd(&body), "b.u"), "b.u"), -6.0);

    // Jacobi: same value, one step later.
    let body = body.replace("gauss-seidel", "jacobi");
    let r = run(&d.ssd(&body), "b.u");
    assert_eq!(r.column("b.u").unwrap()[1..], [-6.0; 3]);
}

/// A LinearTransformation on a non-Real connection is refused with the element's line.
#[test]
fn linear_transformation_on_integers_is_an_error_naming_the_line() {
    let d = PassthroughDir::new();
    let body = format!(
        r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections>
<ssd:Connection startElement="a" startConnector="k_out" endElement="b" endConnector="k">
<ssc:LinearTransformation factor="2"/></ssd:Connection></ssd:Connections>"#,
        comp("a", &[]),
        comp("b", &[])
    );
    let e = err_of(&d.ssd(&body));
    assert!(
        e.contains("sys.ssd:11:")
            && e.contains("LinearTransformation")
            && e.contains("applies to Real connectors"),
        "{e}"
    );
}

/// SSP 1.0 section 5.6.2 (ssc:IntegerMappingTransformation): a.k_out = 1 (a.k's start) is
/// mapped to -3, so b.k = -3 and b.k_out = -3 after b's next step. A value without a MapEntry
/// is an error at the step where it appears, naming the connection: with a.k = 5 a.k_out
/// becomes 5 in step 1, and b's input for step 1 cannot be set.
#[test]
fn integer_mapping_maps_values_and_refuses_unmapped_ones() {
    let d = PassthroughDir::new();
    let body = |ak: &str| {
        format!(
            r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="k_out" endElement="b" endConnector="k"><ssc:IntegerMappingTransformation><ssc:MapEntry source="1" target="-3"/><ssc:MapEntry source="2" target="4"/></ssc:IntegerMappingTransformation></ssd:Connection></ssd:Connections>{GS_AB}"#,
            comp("a", &[("k", ak)]),
            comp("b", &[])
        )
    };
    let r = run(&d.ssd(&body(r#"<ssv:Integer value="1"/>"#)), "b.k,b.k_out");
    assert_eq!(r.column("b.k").unwrap()[1..], [-3.0; 3]);
    assert_eq!(last(&r, "b.k_out"), -3.0);
    let r = run(&d.ssd(&body(r#"<ssv:Integer value="2"/>"#)), "b.k");
    // Initialization propagates a.k_out's start (1 → -3); a.k = 2 shows after a's step.
    assert_eq!(r.column("b.k").unwrap()[1..], [4.0; 3]);

    let e = err_of(&d.ssd(&body(r#"<ssv:Integer value="5"/>"#)));
    assert!(
        e.contains("connection a.k_out -> b.k") && e.contains("value 5 has no entry"),
        "{e}"
    );
}

/// SSP 1.0 section 5.6.2 (ssc:BooleanMappingTransformation): a.flag_out = not a.flag =
/// false; the mapping negates it, so b.flag = true and b.flag_out = false (without the
/// mapping b.flag = false and b.flag_out = true).
#[test]
fn boolean_mapping_maps_values() {
    let d = PassthroughDir::new();
    let body = format!(
        r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="flag_out" endElement="b" endConnector="flag"><ssc:BooleanMappingTransformation><ssc:MapEntry source="false" target="true"/><ssc:MapEntry source="true" target="false"/></ssc:BooleanMappingTransformation></ssd:Connection></ssd:Connections>{GS_AB}"#,
        comp("a", &[]),
        comp("b", &[])
    );
    let r = run(&d.ssd(&body), "a.flag_out,b.flag,b.flag_out");
    assert_eq!(last(&r, "a.flag_out"), 0.0);
    assert_eq!(last(&r, "b.flag"), 1.0);
    assert_eq!(last(&r, "b.flag_out"), 0.0);
}

/// Passthrough with `k` and `k_out` declared as Enumeration `Level` (Low = 1, Mid = 2,
/// High = 3): the same binary, which sees fmi2SetInteger/GetInteger as FMI 2.0 section
/// 2.2.3 prescribes for Enumerations.
fn enum_fmu(dir: &Path) {
    let xml = test_xml("Passthrough");
    let k = r#"<Integer min="-5" max="5" start="1"/>"#;
    let k_out = "k from the last step\" causality=\"output\" variability=\"discrete\" initial=\"exact\">\n      <Integer start=\"1\"/>";
    assert!(xml.contains(k) && xml.contains(k_out));
    let xml = xml
        .replace(
            k,
            r#"<Enumeration declaredType="Level" min="1" max="3" start="1"/>"#,
        )
        .replace(
            k_out,
            &k_out.replace("<Integer", "<Enumeration declaredType=\"Level\""),
        )
        .replace(
            "<LogCategories>",
            r#"<TypeDefinitions><SimpleType name="Level"><Enumeration><Item name="Low" value="1"/><Item name="Mid" value="2"/><Item name="High" value="3"/></Enumeration></SimpleType></TypeDefinitions>
  <LogCategories>"#,
        );
    let (so, _) = test_fmu_lib();
    write_zip(
        &dir.join("Enum.fmu"),
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (
                "binaries/linux64/Passthrough.so",
                &std::fs::read(so).unwrap(),
            ),
        ],
    );
}

/// SSP 1.0 section 5.6.2 (ssc:EnumerationMappingTransformation maps item names) and
/// section 6.2 (ssv:Enumeration's value is an item name). a.k = Low (1) by default, so
/// a.k_out = Low → High: b.k = 3. With a.k bound to "Mid": a.k_out = Mid → Low: b.k = 1.
#[test]
fn enumeration_mapping_and_values_go_by_item_name() {
    let d = PassthroughDir::new();
    enum_fmu(d.dir.path());
    let body = |a_params: &[(&str, &str)]| {
        format!(
            r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="k_out" endElement="b" endConnector="k"><ssc:EnumerationMappingTransformation><ssc:MapEntry source="Low" target="High"/><ssc:MapEntry source="Mid" target="Low"/><ssc:MapEntry source="High" target="Mid"/></ssc:EnumerationMappingTransformation></ssd:Connection></ssd:Connections>{GS_AB}"#,
            comp_src("a", "Enum.fmu", a_params),
            comp_src("b", "Enum.fmu", &[])
        )
    };
    let r = run(&d.ssd(&body(&[])), "a.k_out,b.k,b.k_out");
    assert_eq!(last(&r, "a.k_out"), 1.0);
    assert_eq!(last(&r, "b.k"), 3.0);
    assert_eq!(last(&r, "b.k_out"), 3.0);
    let r = run(
        &d.ssd(&body(&[("k", r#"<ssv:Enumeration value="Mid"/>"#)])),
        "a.k_out,b.k",
    );
    assert_eq!(last(&r, "a.k_out"), 2.0);
    assert_eq!(last(&r, "b.k"), 1.0);

    let e = err_of(&d.ssd(&body(&[("k", r#"<ssv:Enumeration value="Huge"/>"#)])));
    assert!(
        e.contains("sys.ssd:")
            && e.contains("parameter k")
            && e.contains("\"Huge\" is not an item of enumeration Level"),
        "{e}"
    );
    let bad = body(&[]).replace(r#"target="Mid""#, r#"target="Medium""#);
    let e = err_of(&d.ssd(&bad));
    assert!(
        e.contains("sys.ssd:9:") && e.contains("\"Medium\" is not an item"),
        "{e}"
    );
}

/// SSP 1.0 sections 5.3.6 and 7: a ParameterMapping (here an .ssm file) maps the source's
/// parameter `g` to the connector `gain`, through a LinearTransformation (factor 10), and
/// `o` to `offset` unchanged; `k` is named by no entry and applies as `k`. So b.gain = 5,
/// b.offset = 1, b.k = -2, and with b.u = a.y = 1.5: b.y = 5 * 1.5 + 1 = 8.5.
/// An inline mapping with an IntegerMappingTransformation works the same way.
#[test]
fn parameter_mapping_renames_and_transforms() {
    let d = PassthroughDir::new();
    d.file(
        "b.ssv",
        r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="b">
<ssv:Parameters>
<ssv:Parameter name="g"><ssv:Real value="0.5"/></ssv:Parameter>
<ssv:Parameter name="o"><ssv:Real value="1"/></ssv:Parameter>
<ssv:Parameter name="k"><ssv:Integer value="-2"/></ssv:Parameter>
</ssv:Parameters>
</ssv:ParameterSet>"#,
    );
    d.file(
        "b.ssm",
        r#"<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0">
<ssm:MappingEntry source="g" target="gain"><ssc:LinearTransformation factor="10"/></ssm:MappingEntry>
<ssm:MappingEntry source="o" target="offset"/>
</ssm:ParameterMapping>"#,
    );
    let b = r#"<ssd:Component name="b" source="Passthrough.fmu"><ssd:ParameterBindings><ssd:ParameterBinding source="b.ssv"><ssd:ParameterMapping source="b.ssm"/></ssd:ParameterBinding></ssd:ParameterBindings></ssd:Component>"#;
    let body = format!(
        r#"<ssd:Elements>{}{b}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/></ssd:Connections>{GS_AB}"#,
        comp("a", &[("offset", &real(1.5))]),
    );
    let r = run(&d.ssd(&body), "b.y,b.k");
    assert_eq!(last(&r, "b.y"), 8.5);
    assert_eq!(last(&r, "b.k"), -2.0);

    // A parameter the mapping does not name applies under its own name; one the FMU does
    // not have is ignored (SSP 1.0 section 5.3.5), and the loader reports it with its set.
    d.file(
        "b.ssm",
        r#"<ssm:ParameterMapping xmlns:ssm="http://ssp-standard.org/SSP1/SystemStructureParameterMapping" version="1.0">
<ssm:MappingEntry source="o" target="offset"/>
</ssm:ParameterMapping>"#,
    );
    let loaded = ssp::load(&d.ssd(&body)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.ignored.len(), 1, "{:?}", loaded.ignored);
    assert_eq!(loaded.ignored[0].names, ["b.g"]);
    assert!(
        loaded.ignored[0]
            .set
            .source
            .as_ref()
            .is_some_and(|s| s.ends_with("b.ssv")),
        "{:?}",
        loaded.ignored[0].set
    );
    let r = run(&d.ssd(&body), "b.y,b.k");
    assert_eq!(last(&r, "b.y"), 2.5, "gain keeps its start 1: 1 * 1.5 + 1");
    assert_eq!(last(&r, "b.k"), -2.0);

    let inline = format!(
        r#"<ssd:Elements>{}<ssd:Component name="b" source="Passthrough.fmu"><ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="b"><ssv:Parameters><ssv:Parameter name="gain">{}</ssv:Parameter><ssv:Parameter name="k"><ssv:Integer value="-2"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues><ssd:ParameterMapping><ssm:ParameterMapping version="1.0"><ssm:MappingEntry source="k" target="k"><ssc:IntegerMappingTransformation><ssc:MapEntry source="-2" target="4"/></ssc:IntegerMappingTransformation></ssm:MappingEntry></ssm:ParameterMapping></ssd:ParameterMapping></ssd:ParameterBinding></ssd:ParameterBindings></ssd:Component></ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/></ssd:Connections>{GS_AB}"#,
        comp("a", &[("offset", &real(1.5))]),
        real(2.0)
    );
    let r = run(&d.ssd(&inline), "b.y,b.k");
    assert_eq!(last(&r, "b.y"), 3.0);
    assert_eq!(last(&r, "b.k"), 4.0);
}

/// SSP 1.0 sections 5.3.4/5.3.5: a parameter connector of the system itself, bound in the
/// system's ParameterBindings (G = 0.5), hands its value on through its connections: to
/// a.offset unchanged (a.y = 0.5) and to b.gain through a LinearTransformation (factor 4:
/// b.gain = 2), so b.y = 2 * 0.5 = 1. `component.variable` bindings of the system still
/// work (c.offset = 7).
#[test]
fn top_level_parameters_are_handed_on_through_connections() {
    let d = PassthroughDir::new();
    let body = format!(
        r#"<ssd:Connectors><ssd:Connector name="G" kind="parameter"><ssc:Real/></ssd:Connector><ssd:Connector name="out" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors>
<ssd:Elements>{}{}{}</ssd:Elements>
<ssd:Connections>
<ssd:Connection startElement="" startConnector="G" endElement="a" endConnector="offset"/>
<ssd:Connection startConnector="G" endElement="b" endConnector="gain"><ssc:LinearTransformation factor="4"/></ssd:Connection>
<ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
<ssd:Connection startElement="b" startConnector="y" endConnector="out"/>
</ssd:Connections>
<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="top"><ssv:Parameters>
<ssv:Parameter name="G">{}</ssv:Parameter>
<ssv:Parameter name="c.offset">{}</ssv:Parameter>
</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
<ssc:Annotations><ssc:Annotation type="org.gos.execution"><gos:Execution algorithm="gauss-seidel" order="a,b,c" stepSize="0.1"/></ssc:Annotation></ssc:Annotations>"#,
        comp("a", &[]),
        comp("b", &[("gain", &real(9.0))]),
        comp("c", &[]),
        real(0.5),
        real(7.0)
    );
    let r = run(&d.ssd(&body), "a.y,b.y,c.y");
    assert_eq!(last(&r, "a.y"), 0.5);
    assert_eq!(
        last(&r, "b.y"),
        1.0,
        "the connection overrides b's own binding"
    );
    assert_eq!(last(&r, "c.y"), 7.0);

    // SSP 1.0 section 5.3.5: a name of a system's binding that matches nothing of the
    // system is ignored; the rest of the set applies, and the loader names what it ignored.
    let renamed = d.ssd(&body.replace(r#"name="G">"#, r#"name="H">"#));
    let loaded = ssp::load(&renamed).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.ignored.len(), 1, "{:?}", loaded.ignored);
    assert_eq!(loaded.ignored[0].names, ["H"]);
    assert_eq!(
        loaded.ignored[0].set.line, 16,
        "{:?}",
        loaded.ignored[0].set
    );
    let r = run(&renamed, "a.y,b.y,c.y");
    assert_eq!(last(&r, "a.y"), 0.0, "G unbound: a keeps its start offset");
    assert_eq!(last(&r, "c.y"), 7.0, "c.offset of the same set applies");
}

/// SSP 1.0 section 5.3.3: a System is an element of its parent. Flattened: inner.c gets
/// u = 3 * (a.y + 1) = 3 * 2.5 = 7.5 (outer LinearTransformation offset 1, inner factor 3,
/// composed) and gain = inner's own binding of its connector p = 2: inner.c.y = 15,
/// handed out through inner.out to b.u: b.y = 15. The outer system's binding of
/// `inner.p` = 4 overrides the inner one: 30.
#[test]
fn nested_systems_are_flattened() {
    let d = PassthroughDir::new();
    let inner = |outer_binding: &str| {
        format!(
            r#"<ssd:Elements>{}
<ssd:System name="inner">
<ssd:Connectors><ssd:Connector name="in" kind="input"><ssc:Real/></ssd:Connector><ssd:Connector name="out" kind="output"><ssc:Real/></ssd:Connector><ssd:Connector name="p" kind="parameter"><ssc:Real/></ssd:Connector></ssd:Connectors>
<ssd:Elements>{}</ssd:Elements>
<ssd:Connections>
<ssd:Connection startElement="" startConnector="in" endElement="c" endConnector="u"><ssc:LinearTransformation factor="3"/></ssd:Connection>
<ssd:Connection startElement="c" startConnector="y" endElement="" endConnector="out"/>
<ssd:Connection startElement="" startConnector="p" endElement="c" endConnector="gain"/>
</ssd:Connections>
<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="inner"><ssv:Parameters><ssv:Parameter name="p">{}</ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
</ssd:System>
{}</ssd:Elements>
<ssd:Connections>
<ssd:Connection startElement="a" startConnector="y" endElement="inner" endConnector="in"><ssc:LinearTransformation offset="1"/></ssd:Connection>
<ssd:Connection startElement="inner" startConnector="out" endElement="b" endConnector="u"/>
</ssd:Connections>
{outer_binding}
<ssc:Annotations><ssc:Annotation type="org.gos.execution"><gos:Execution algorithm="gauss-seidel" order="a,inner.c,b" stepSize="0.1"/></ssc:Annotation></ssc:Annotations>"#,
            comp("a", &[("offset", &real(1.5))]),
            comp("c", &[]),
            real(2.0),
            comp("b", &[]),
        )
    };
    let path = d.ssd(&inner(""));
    let l = ssp::load(&path).unwrap();
    let names: Vec<&str> = l.ssd.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["a", "inner.c", "b"]);
    let r = run(&path, "inner.c.u,inner.c.y,b.y");
    assert_eq!(last(&r, "inner.c.u"), 7.5);
    assert_eq!(last(&r, "inner.c.y"), 15.0);
    assert_eq!(last(&r, "b.y"), 15.0);

    let outer = format!(
        r#"<ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="top"><ssv:Parameters><ssv:Parameter name="inner.p">{}</ssv:Parameter><ssv:Parameter name="inner.c.offset">{}</ssv:Parameter></ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#,
        real(4.0),
        real(0.5)
    );
    let r = run(&d.ssd(&inner(&outer)), "inner.c.y,b.y");
    assert_eq!(last(&r, "inner.c.y"), 30.5);
    assert_eq!(last(&r, "b.y"), 30.5);

    // An inner connector the outer system does not declare is an error naming the line.
    let bad = inner("").replace(
        r#"endElement="inner" endConnector="in""#,
        r#"endElement="inner" endConnector="inn""#,
    );
    let e = err_of(&d.ssd(&bad));
    assert!(
        e.contains("sys.ssd:") && e.contains("system inner has no connector \"inn\""),
        "{e}"
    );
}

/// Passthrough with u in "m" and y in "mm" (FMI 2.0 section 2.2.2 unit definitions).
fn unit_fmu(dir: &Path) {
    let xml = test_xml("Passthrough");
    let u = r#"<Real min="-1000000.0" max="1000000.0" start="0.0"/>"#;
    let y = "description=\"gain*u + offset\" causality=\"output\" variability=\"continuous\" initial=\"calculated\">\n      <Real/>";
    assert!(xml.contains(u) && xml.contains(y), "{xml}");
    let xml = xml
        .replacen(u, &u.replace("<Real", r#"<Real unit="m""#), 1)
        .replacen(y, &y.replace("<Real", r#"<Real unit="mm""#), 1)
        .replace(
            "<LogCategories>",
            r#"<UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit><Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit></UnitDefinitions>
  <LogCategories>"#,
        );
    let (so, _) = test_fmu_lib();
    write_zip(
        &dir.join("Units.fmu"),
        &[
            ("modelDescription.xml", xml.as_bytes()),
            (
                "binaries/linux64/Passthrough.so",
                &std::fs::read(so).unwrap(),
            ),
        ],
    );
}

/// SSP 1.0 section 5.3.4: a connection between connectors of different units (a.y in mm,
/// b.u in m) implies a unit conversion unless suppressUnitConversion="true". The master
/// does not convert, so it refuses rather than hand on a value 1000 times too large;
/// with suppressUnitConversion the value passes unconverted (b.u = a.y = 1.5).
#[test]
fn differing_units_without_conversion_are_refused() {
    let d = PassthroughDir::new();
    unit_fmu(d.dir.path());
    let body = |attr: &str| {
        format!(
            r#"<ssd:Elements>{}{}</ssd:Elements>
<ssd:Connections><ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"{attr}/></ssd:Connections>{GS_AB}"#,
            comp_src("a", "Units.fmu", &[("offset", &real(1.5))]),
            comp_src("b", "Units.fmu", &[])
        )
    };
    let e = err_of(&d.ssd(&body("")));
    assert!(
        e.contains("sys.ssd:9:") && e.contains("units differ (mm and m)"),
        "{e}"
    );
    let r = run(&d.ssd(&body(r#" suppressUnitConversion="true""#)), "b.u");
    assert_eq!(last(&r, "b.u"), 1.5);
}

/// SSP 1.0 sections 5.3.2 and 5.3.5: attributes that would change what is simulated or
/// applied, and that the master does not implement, are refused with their line.
#[test]
fn unsupported_binding_and_component_attributes_are_refused() {
    let d = PassthroughDir::new();
    let body = format!(
        "<ssd:Elements>{}</ssd:Elements>",
        comp("a", &[("offset", &real(1.5))])
    );
    for (from, to, msg) in [
        (
            "<ssd:ParameterBinding>",
            r#"<ssd:ParameterBinding type="application/x-other">"#,
            "type=\"application/x-other\" is not supported",
        ),
        (
            "<ssd:ParameterBinding>",
            r#"<ssd:ParameterBinding sourceBase="component">"#,
            "sourceBase=\"component\" is not supported",
        ),
        (
            r#"source="Passthrough.fmu""#,
            r#"source="Passthrough.fmu" implementation="ScheduledExecution""#,
            "implementation=\"ScheduledExecution\" is not supported",
        ),
    ] {
        let e = err_of(&d.ssd(&body.replace(from, to)));
        assert!(e.contains("sys.ssd:8:") && e.contains(msg), "{e}");
    }
}
