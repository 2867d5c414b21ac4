//! SSD parser on hand-written snippets.

use master::ssp::{ConnectorKind, Ssd};
use master::{Algorithm, Value, VarType};
use std::path::Path;

fn parse(xml: &str) -> Result<Ssd, String> {
    Ssd::parse(xml, Path::new("x/SystemStructure.ssd"), Path::new("x")).map_err(|e| e.to_string())
}

const SSD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:gos="urn:gos:ssp-execution" version="1.0" name="demo">
  <ssd:System name="sys" description="two components">
    <ssd:Elements>
      <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="resources/A.fmu">
        <ssd:Connectors>
          <ssd:Connector name="y" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="mode" kind="parameter"/>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="a_par">
                <ssv:Parameters>
                  <ssv:Parameter name="k"><ssv:Real value="2.5"/></ssv:Parameter>
                  <ssv:Parameter name="n"><ssv:Integer value="-4"/></ssv:Parameter>
                  <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
                  <ssv:Parameter name="mode"><ssv:String value="q &amp; a"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
        <ssc:Annotations><ssc:Annotation type="com.vendor.layout"><v:Pos xmlns:v="urn:v" x="1"/></ssc:Annotation></ssc:Annotations>
      </ssd:Component>
      <ssd:Component name="b" source="resources/B.fmu">
        <ssd:Connectors>
          <ssd:Connector name="u" kind="input"><ssc:Real unit="m"/></ssd:Connector>
          <ssd:Connector name="b_flag" kind="calculatedParameter"><ssc:Boolean/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="y" endElement="b" endConnector="u"/>
    </ssd:Connections>
    <ssc:Annotations>
      <ssc:Annotation type="com.other.tool"><o:Thing xmlns:o="urn:o"/></ssc:Annotation>
      <ssc:Annotation type="org.gos.execution"><gos:Execution algorithm="gauss-seidel" order="b,a" stepSize="0.05"/></ssc:Annotation>
    </ssc:Annotations>
  </ssd:System>
  <ssd:DefaultExperiment startTime="2" stopTime="12"/>
</ssd:SystemStructureDescription>
"#;

#[test]
fn full_ssd_parses() {
    let s = parse(SSD).unwrap();
    assert_eq!(s.name, "demo");
    assert_eq!(s.system_name, "sys");
    assert_eq!(s.components.len(), 2);
    let a = &s.components[0];
    assert_eq!(
        (a.name.as_str(), a.source.as_str()),
        ("a", "resources/A.fmu")
    );
    assert_eq!(a.connectors.len(), 3);
    assert_eq!(a.connectors[0].kind, ConnectorKind::Output);
    assert_eq!(a.connectors[0].ty, Some(VarType::Real));
    assert_eq!(a.connectors[1].ty, Some(VarType::Integer));
    assert_eq!(a.connectors[2].ty, None);
    let params: Vec<(String, Value)> = a
        .parameters
        .iter()
        .map(|p| (p.name.clone(), p.value.value.clone()))
        .collect();
    assert_eq!(
        params,
        vec![
            ("k".to_string(), Value::Real(2.5)),
            ("n".to_string(), Value::Integer(-4)),
            ("on".to_string(), Value::Boolean(true)),
            ("mode".to_string(), Value::String("q & a".into())),
        ]
    );
    let b = &s.components[1];
    assert_eq!(b.connectors[0].kind, ConnectorKind::Input);
    assert_eq!(b.connectors[1].kind, ConnectorKind::CalculatedParameter);
    assert_eq!(s.connections.len(), 1);
    let c = &s.connections[0];
    assert_eq!(
        (
            c.start_element.as_str(),
            c.start_connector.as_str(),
            c.end_element.as_str(),
            c.end_connector.as_str()
        ),
        ("a", "y", "b", "u")
    );
    assert_eq!((s.start_time, s.stop_time), (Some(2.0), Some(12.0)));
    assert_eq!(s.execution.algorithm, Some(Algorithm::GaussSeidel));
    assert_eq!(
        s.execution.order,
        Some(vec!["b".to_string(), "a".to_string()])
    );
    assert_eq!(s.execution.step_size, Some(0.05));
}

#[test]
fn without_annotation_nothing_is_set() {
    let xml = SSD.replace("org.gos.execution", "org.someone.else");
    let s = parse(&xml).unwrap();
    assert_eq!(s.execution.algorithm, None);
    assert_eq!(s.execution.order, None);
    assert_eq!(s.execution.step_size, None);
}

/// SSP 1.0 section 5.3.4: an empty startElement/endElement names the system's own
/// connector, which must be declared in the system's `<ssd:Connectors>`.
#[test]
fn undeclared_system_connectors_are_errors_naming_the_line() {
    let xml = SSD.replace(
        r#"startElement="a" startConnector="y""#,
        r#"startConnector="sysIn""#,
    );
    let e = parse(&xml).unwrap_err();
    assert!(
        e.contains("x/SystemStructure.ssd:38:") && e.contains("no connector \"sysIn\""),
        "{e}"
    );
}

#[test]
fn bad_snippets_are_errors() {
    let e = parse(&SSD.replace(r#"kind="input""#, r#"kind="sideways""#)).unwrap_err();
    assert!(
        e.contains("component b") && e.contains("unknown kind \"sideways\""),
        "{e}"
    );
    let e = parse(&SSD.replace(r#"<ssv:Real value="2.5"/>"#, r#"<ssv:Real value="fast"/>"#))
        .unwrap_err();
    assert!(e.contains("parameter k") && e.contains("not a Real"), "{e}");
    let e = parse(&SSD.replace(
        r#"source="resources/B.fmu""#,
        r#"source="resources/B.fmu" type="application/x-ssp-package""#,
    ))
    .unwrap_err();
    assert!(
        e.contains("component b") && e.contains("not supported"),
        "{e}"
    );
    let e =
        parse(&SSD.replace(r#"algorithm="gauss-seidel""#, r#"algorithm="newton""#)).unwrap_err();
    assert!(e.contains("unknown algorithm \"newton\""), "{e}");
    let e = parse(&SSD.replace("</ssd:Connections>", "</ssd:Connection>")).unwrap_err();
    assert!(e.contains("malformed XML"), "{e}");
    let e = parse("<ssd:SystemStructureDescription xmlns:ssd=\"u\"/>").unwrap_err();
    assert!(e.contains("no <ssd:System>"), "{e}");
    let nested = SSD.replace(
        "<ssd:Component name=\"b\"",
        "<ssd:System name=\"inner\"><ssd:Connections><ssd:Connection startElement=\"q\" startConnector=\"y\" endElement=\"\" endConnector=\"o\"/></ssd:Connections></ssd:System><ssd:Component name=\"b\"",
    );
    let e = parse(&nested).unwrap_err();
    assert!(
        e.contains("SystemStructure.ssd:30:")
            && e.contains("unknown element \"q\"")
            && e.contains("in system inner"),
        "{e}"
    );
    let e = parse(&SSD.replace(
        "<ssd:Connections>",
        "<ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\" endConnector=\"u\"><ssc:LinearTransformation factor=\"x\"/></ssd:Connection>",
    ))
    .unwrap_err();
    assert!(
        e.contains("SystemStructure.ssd:37:") && e.contains("factor=\"x\" is not a number"),
        "{e}"
    );
    let e = parse(&SSD.replace(
        "<ssd:Connections>",
        "<ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\" endConnector=\"u\"><ssc:IntegerMappingTransformation><ssc:MapEntry source=\"1\" target=\"2\"/><ssc:MapEntry source=\"1\" target=\"3\"/></ssc:IntegerMappingTransformation></ssd:Connection>",
    ))
    .unwrap_err();
    assert!(e.contains("two MapEntry elements"), "{e}");
    let e = parse(&SSD.replace(
        r#"<ssv:Real value="2.5"/>"#,
        r#"<ssv:Binary value="00ff"/>"#,
    ))
    .unwrap_err();
    assert!(
        e.contains("SystemStructure.ssd:19:") && e.contains("ssv:Binary"),
        "{e}"
    );
}

#[test]
fn shipped_systems_parse_with_the_paper_order() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("systems");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().and_then(|e| e.to_str()) != Some("ssd") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        let s = Ssd::parse(&text, &p, &dir).unwrap_or_else(|e| panic!("{e}"));
        seen += 1;
        assert!(
            !s.components.is_empty() && !s.connections.is_empty(),
            "{}",
            p.display()
        );
        let order = s
            .execution
            .order
            .clone()
            .unwrap_or_else(|| panic!("{}: no execution order", p.display()));
        assert_eq!(order.len(), s.components.len(), "{}", p.display());
        assert_eq!(
            order.last().map(String::as_str),
            Some("plant"),
            "{}: the plant steps last",
            p.display()
        );
        assert_eq!(s.execution.algorithm, Some(Algorithm::GaussSeidel));
        for c in &s.connections {
            for el in [&c.start_element, &c.end_element] {
                assert!(
                    s.components.iter().any(|k| &k.name == el),
                    "{}: {el}",
                    p.display()
                );
            }
        }
        if s.name == "wheeled_framework" {
            assert_eq!(
                order,
                ["pre", "ctrl1", "ctrl2", "ctrl3", "ctrl4", "post", "plant"]
            );
            assert_eq!(s.execution.step_size, Some(0.1));
        }
    }
    assert!(seen >= 2, "found {seen} shipped systems");
}
