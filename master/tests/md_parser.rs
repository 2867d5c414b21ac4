//! modelDescription.xml parser on hand-written snippets.

use master::import::model_description::{
    Causality, Initial, ModelDescription, Value, VarType, Variability,
};
use std::path::Path;

fn parse(xml: &str) -> Result<ModelDescription, String> {
    ModelDescription::parse(xml, Path::new("snippet/modelDescription.xml"))
        .map_err(|e| e.to_string())
}

const LENIENT: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xmlns:vnd="urn:vendor"
    fmiVersion="2.0" modelName="Vendor.Model" guid="{1234}" description="a vendor model"
    generationTool="SomeTool 9" vnd:buildHost="ci-7" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="VendorModel" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="1" canSerializeFMUstate="false" vnd:extra="x">
    <SourceFiles><File name="a.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="rad/s"/>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logAll"/>
    <Category name="logVendor" description="vendor"/>
  </LogCategories>
  <DefaultExperiment startTime="1.5" stopTime="3" stepSize="1e-3"/>
  <VendorAnnotations>
    <Tool name="SomeTool"><Anything goes="here"><Nested/></Anything></Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="x" valueReference="0" causality="output" initial="exact" description="position">
      <Real start="0.25" unit="m" min="-1" max="1" vnd:color="red"/>
      <Annotations><Tool name="t"/></Annotations>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="u" valueReference="1">
      <Real/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed">
      <Integer start="-3"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="on" valueReference="0" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="tunable">
      <String start="a &amp; b"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="mode" valueReference="1" causality="parameter" variability="fixed">
      <Enumeration declaredType="Mode" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1" dependencies=""/></Outputs>
    <InitialUnknowns/>
  </ModelStructure>
</fmiModelDescription>
"#;

#[test]
fn lenient_vendor_model_parses_completely() {
    let md = parse(LENIENT).unwrap();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "Vendor.Model");
    assert_eq!(md.guid, "{1234}");
    assert_eq!(md.description, "a vendor model");
    assert_eq!(md.generation_tool, "SomeTool 9");
    let cs = &md.co_simulation;
    assert_eq!(cs.model_identifier, "VendorModel");
    assert!(cs.can_handle_variable_communication_step_size);
    assert!(cs.can_get_and_set_fmu_state, "xs:boolean \"1\" is true");
    assert!(!cs.can_serialize_fmu_state);
    assert_eq!(md.default_experiment.start_time, Some(1.5));
    assert_eq!(md.default_experiment.stop_time, Some(3.0));
    assert_eq!(md.default_experiment.step_size, Some(1e-3));
    assert_eq!(md.default_experiment.tolerance, None);
    assert_eq!(md.units, vec!["m", "rad/s"]);
    assert_eq!(md.log_categories, vec!["logAll", "logVendor"]);
    assert_eq!(md.variables.len(), 6);
    assert_eq!(md.outputs, vec![0]);

    let x = md.variable("x").unwrap();
    assert_eq!(
        (x.value_reference, x.ty, x.causality),
        (0, VarType::Real, Causality::Output)
    );
    assert_eq!(x.initial, Some(Initial::Exact));
    assert_eq!(x.start, Some(Value::Real(0.25)));
    assert_eq!((x.min, x.max), (Some(-1.0), Some(1.0)));
    assert_eq!(x.unit.as_deref(), Some("m"));
    assert_eq!(x.description, "position");

    // Defaults: causality local, variability continuous.
    let u = md.variable("u").unwrap();
    assert_eq!(u.causality, Causality::Local);
    assert_eq!(u.variability, Variability::Continuous);
    assert_eq!(u.start, None);

    assert_eq!(md.variable("n").unwrap().start, Some(Value::Integer(-3)));
    assert_eq!(md.variable("on").unwrap().start, Some(Value::Boolean(true)));
    assert_eq!(
        md.variable("label").unwrap().start,
        Some(Value::String("a & b".into()))
    );
    let mode = md.variable("mode").unwrap();
    assert_eq!(
        mode.ty,
        VarType::Integer,
        "Enumeration is handled as Integer"
    );
    assert!(mode.is_enumeration);
    assert_eq!(mode.declared_type.as_deref(), Some("Mode"));
    assert_eq!(mode.start, Some(Value::Integer(2)));
}

#[test]
fn fmi1_is_rejected_and_fmi3_parsed_by_its_rules() {
    // An FMI 2.0 description relabelled 3.0 lacks FMI 3.0's instantiationToken (section 2.4.1).
    for (v, want) in [
        ("1.0", "FMI 1.0 is not supported"),
        ("3.0", "has no attribute instantiationToken"),
    ] {
        let xml = LENIENT.replace(r#"fmiVersion="2.0""#, &format!(r#"fmiVersion="{v}""#));
        let e = parse(&xml).unwrap_err();
        assert!(e.contains(want), "{e}");
        assert!(
            e.contains("snippet/modelDescription.xml:2"),
            "names file and line: {e}"
        );
    }
    let xml = LENIENT.replace(r#"fmiVersion="2.0""#, r#"fmiVersion="banana""#);
    assert!(parse(&xml).unwrap_err().contains("is not FMI 2.0"));
}

/// FMI 2.0 sections 2.2.1 and 3.3.1: a Model Exchange only description is read with its
/// `<ModelExchange>` flags, the event indicators and the state derivatives; one with neither
/// element is refused.
#[test]
fn model_exchange_only_descriptions_are_read() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="m" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0"><Real/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1"><Real derivative="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Derivatives><Unknown index="2"/></Derivatives></ModelStructure>
</fmiModelDescription>"#;
    let md = master::ModelDescription::parse(xml, std::path::Path::new("m.xml")).unwrap();
    assert!(!md.has_co_simulation);
    let me = md.model_exchange.as_ref().unwrap();
    assert!(!me.needs_completed_integrator_step && me.can_get_and_set_fmu_state);
    assert_eq!(md.co_simulation.model_identifier, "m");
    assert!(md.co_simulation.can_get_and_set_fmu_state);
    assert_eq!(md.number_of_event_indicators, 2);
    assert_eq!(md.derivatives, vec![1]);
    let e = parse(&xml.replace(r#"<ModelExchange modelIdentifier="m" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true"/>"#, ""))
        .unwrap_err();
    assert!(
        e.contains("neither a Co-Simulation nor a Model Exchange FMU"),
        "{e}"
    );
}

#[test]
fn malformed_xml_names_file_and_line() {
    let xml = "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"g\">\n  <CoSimulation modelIdentifier=\"m\">\n  </Cosimulation>\n</fmiModelDescription>";
    let e = parse(xml).unwrap_err();
    assert!(e.starts_with("snippet/modelDescription.xml:"), "{e}");
    assert!(e.contains("malformed XML"), "{e}");
    let line: usize = e.split(':').nth(1).unwrap().trim().parse().unwrap();
    assert_eq!(line, 3, "{e}");
    let e = parse("<fmiModelDescription fmiVersion=\"2.0\"><CoSimulation").unwrap_err();
    assert!(e.contains("malformed XML"), "{e}");
    let e = parse("").unwrap_err();
    assert!(e.contains("no root element"), "{e}");
}

#[test]
fn bad_values_name_variable_and_attribute() {
    let xml = LENIENT.replace(r#"<Integer start="-3"/>"#, r#"<Integer start="three"/>"#);
    let e = parse(&xml).unwrap_err();
    assert!(
        e.contains("variable n") && e.contains("\"three\" is not an Integer"),
        "{e}"
    );
    let xml = LENIENT.replace(
        r#"causality="output" initial"#,
        r#"causality="sideways" initial"#,
    );
    let e = parse(&xml).unwrap_err();
    assert!(
        e.contains("variable x") && e.contains("unknown causality \"sideways\""),
        "{e}"
    );
    let xml = LENIENT.replace(r#"name="u" valueReference="1""#, r#"name="u""#);
    let e = parse(&xml).unwrap_err();
    assert!(e.contains("no attribute valueReference"), "{e}");
    let xml = LENIENT.replace(r#"<Unknown index="1""#, r#"<Unknown index="9""#);
    let e = parse(&xml).unwrap_err();
    assert!(e.contains("index=\"9\""), "{e}");
    let xml = LENIENT.replace(
        r#"name="u" valueReference="1""#,
        r#"name="x" valueReference="1""#,
    );
    assert!(parse(&xml).unwrap_err().contains("declared twice"));
}

#[test]
fn missing_type_element_is_an_error() {
    let xml = LENIENT.replace("<Real/>", "<Annotations/>");
    let e = parse(&xml).unwrap_err();
    assert!(
        e.contains("variable u") && e.contains("no type element"),
        "{e}"
    );
}

/// An FMI 3.0 description with the wide integer types at the ends of their ranges (FMI 3.0
/// section 2.4.7.4: Int64 and UInt64 start values; 2.4.4: enumeration item values are Int64).
fn fmi3_wide(start_u64: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Wide" instantiationToken="{{1}}">
  <CoSimulation modelIdentifier="Wide"/>
  <TypeDefinitions>
    <EnumerationType name="Big"><Item name="low" value="-9223372036854775808"/><Item name="high" value="1099511627776"/></EnumerationType>
  </TypeDefinitions>
  <ModelVariables>
    <Int64 name="i" valueReference="1" causality="parameter" variability="fixed" start="-9223372036854775808"/>
    <UInt64 name="u" valueReference="2" causality="parameter" variability="fixed" start="{start_u64}"/>
    <UInt32 name="w" valueReference="3" causality="parameter" variability="fixed" start="4294967295"/>
    <Enumeration name="e" valueReference="4" causality="parameter" variability="fixed" declaredType="Big" start="1099511627776"/>
  </ModelVariables>
</fmiModelDescription>
"#
    )
}

#[test]
fn fmi3_integers_keep_their_whole_range() {
    let md = parse(&fmi3_wide("18446744073709551615")).unwrap();
    let start = |n: &str| md.variable(n).unwrap().start.clone();
    assert_eq!(start("i"), Some(Value::Integer(i64::MIN.into())));
    assert_eq!(start("u"), Some(Value::Integer(u64::MAX.into())));
    assert_eq!(start("w"), Some(Value::Integer(u32::MAX.into())));
    assert_eq!(start("e"), Some(Value::Integer(1 << 40)));
    let items = md.enumeration_items(md.variable("e").unwrap()).unwrap();
    assert_eq!(items[0], ("low".to_string(), i64::MIN.into()));
    // One past UInt64's range: an error naming the file, line and variable, never a wrap.
    let e = parse(&fmi3_wide("18446744073709551616")).unwrap_err();
    assert!(
        e.contains("modelDescription.xml:9")
            && e.contains("variable u")
            && e.contains("18446744073709551616 is outside the range of UInt64"),
        "{e}"
    );
}

#[test]
fn an_fmi2_integer_start_beyond_32_bits_is_an_error() {
    // FMI 2.0 section 2.2.7: an Integer is an fmi2Integer (a 32-bit int).
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{1}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed">
      <Integer start="2147483648"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;
    let e = parse(xml).unwrap_err();
    assert!(
        e.contains("variable n") && e.contains("2147483648 does not fit an FMI 2.0 Integer"),
        "{e}"
    );
}
