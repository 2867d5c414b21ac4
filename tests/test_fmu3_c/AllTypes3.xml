<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="AllTypes3"
  description="A parameter, an input and an output of every FMI 3.0 type, arrays and a structural parameter (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu3_c"
  instantiationToken="{8c4e810f-3df3-4a00-8276-176fa3c9f003}"
  variableNamingConvention="flat">
  <CoSimulation modelIdentifier="AllTypes3" canHandleVariableCommunicationStepSize="true" hasEventMode="false"
    canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Gain" unit="m"/>
    <EnumerationType name="Color">
      <Item name="red" value="1"/>
      <Item name="green" value="2"/>
      <Item name="blue" value="3"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: wrong state, unknown value reference, unsupported function"/>
    <Category name="logEvents" description="discarded steps and other events"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" unit="s" description="the independent variable"/>
    <Float32 name="p_Float32" valueReference="11" causality="parameter" variability="fixed" start="0.1"/>
    <Float32 name="u_Float32" valueReference="12" causality="input" variability="continuous" start="3.3"/>
    <Float32 name="y_Float32" valueReference="13" causality="output" variability="continuous"/>
    <Float64 name="p_Float64" valueReference="21" causality="parameter" variability="fixed" declaredType="Gain" start="0.1"/>
    <Float64 name="u_Float64" valueReference="22" causality="input" variability="continuous" unit="m" start="2.5"/>
    <Float64 name="y_Float64" valueReference="23" causality="output" variability="continuous" unit="m"/>
    <Int8 name="p_Int8" valueReference="31" causality="parameter" variability="fixed" start="-100"/>
    <Int8 name="u_Int8" valueReference="32" causality="input" variability="discrete" start="100"/>
    <Int8 name="y_Int8" valueReference="33" causality="output" variability="discrete"/>
    <UInt8 name="p_UInt8" valueReference="41" causality="parameter" variability="fixed" start="200"/>
    <UInt8 name="u_UInt8" valueReference="42" causality="input" variability="discrete" start="100"/>
    <UInt8 name="y_UInt8" valueReference="43" causality="output" variability="discrete"/>
    <Int16 name="p_Int16" valueReference="51" causality="parameter" variability="fixed" start="-30000"/>
    <Int16 name="u_Int16" valueReference="52" causality="input" variability="discrete" start="30000"/>
    <Int16 name="y_Int16" valueReference="53" causality="output" variability="discrete"/>
    <UInt16 name="p_UInt16" valueReference="61" causality="parameter" variability="fixed" start="60000"/>
    <UInt16 name="u_UInt16" valueReference="62" causality="input" variability="discrete" start="1000"/>
    <UInt16 name="y_UInt16" valueReference="63" causality="output" variability="discrete"/>
    <Int32 name="p_Int32" valueReference="71" causality="parameter" variability="fixed" start="-2000000000"/>
    <Int32 name="u_Int32" valueReference="72" causality="input" variability="discrete" start="2000000000"/>
    <Int32 name="y_Int32" valueReference="73" causality="output" variability="discrete"/>
    <UInt32 name="p_UInt32" valueReference="81" causality="parameter" variability="fixed" start="4000000000"/>
    <UInt32 name="u_UInt32" valueReference="82" causality="input" variability="discrete" start="300000000"/>
    <UInt32 name="y_UInt32" valueReference="83" causality="output" variability="discrete"/>
    <Int64 name="p_Int64" valueReference="91" causality="parameter" variability="fixed" start="-9007199254740993"/>
    <Int64 name="u_Int64" valueReference="92" causality="input" variability="discrete" start="-9223372036854775000"/>
    <Int64 name="y_Int64" valueReference="93" causality="output" variability="discrete"/>
    <UInt64 name="p_UInt64" valueReference="101" causality="parameter" variability="fixed" start="9223372036854775809"/>
    <UInt64 name="u_UInt64" valueReference="102" causality="input" variability="discrete" start="18446744073709551000"/>
    <UInt64 name="y_UInt64" valueReference="103" causality="output" variability="discrete"/>
    <Boolean name="p_Boolean" valueReference="111" causality="parameter" variability="fixed" start="true"/>
    <Boolean name="u_Boolean" valueReference="112" causality="input" variability="discrete" start="false"/>
    <Boolean name="y_Boolean" valueReference="113" causality="output" variability="discrete"/>
    <String name="p_String" valueReference="121" causality="parameter" variability="fixed">
      <Start value="hello"/>
    </String>
    <String name="u_String" valueReference="122" causality="input" variability="discrete">
      <Start value="world"/>
    </String>
    <String name="y_String" valueReference="123" causality="output" variability="discrete"/>
    <Binary name="p_Binary" valueReference="131" causality="parameter" variability="fixed">
      <Start value="00ff10"/>
    </Binary>
    <Binary name="u_Binary" valueReference="132" causality="input" variability="discrete">
      <Start value="a0b1c2d3"/>
    </Binary>
    <Binary name="y_Binary" valueReference="133" causality="output" variability="discrete"/>
    <Enumeration name="p_Enumeration" valueReference="141" causality="parameter" variability="fixed" declaredType="Color" start="2"/>
    <Enumeration name="u_Enumeration" valueReference="142" causality="input" variability="discrete" declaredType="Color" start="3"/>
    <Enumeration name="y_Enumeration" valueReference="143" causality="output" variability="discrete" declaredType="Color"/>
    <Float64 name="u_vec" valueReference="201" causality="input" variability="continuous" unit="m" start="1.5 -2.25 1e-7">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="y_vec" valueReference="202" causality="output" variability="continuous" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="y_mat" valueReference="203" causality="output" variability="discrete">
      <Dimension start="2"/>
      <Dimension start="3"/>
    </Int32>
    <UInt64 name="n_dyn" valueReference="210" causality="structuralParameter" variability="fixed" start="4" min="1" max="1000"/>
    <Float64 name="y_dyn" valueReference="211" causality="output" variability="continuous">
      <Dimension valueReference="210"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="13"/>
    <Output valueReference="23"/>
    <Output valueReference="33"/>
    <Output valueReference="43"/>
    <Output valueReference="53"/>
    <Output valueReference="63"/>
    <Output valueReference="73"/>
    <Output valueReference="83"/>
    <Output valueReference="93"/>
    <Output valueReference="103"/>
    <Output valueReference="113"/>
    <Output valueReference="123"/>
    <Output valueReference="133"/>
    <Output valueReference="143"/>
    <Output valueReference="202"/>
    <Output valueReference="203"/>
    <Output valueReference="211"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="211"/>
  </ModelStructure>
</fmiModelDescription>
