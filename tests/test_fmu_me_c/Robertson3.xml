<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Robertson"
  description="FMI 3.0 Model Exchange face of Robertson: Robertson's stiff chemical kinetics (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  instantiationToken="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b04}"
  variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Robertson3" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100" causality="independent" variability="continuous"/>
    <Float64 name="y1" valueReference="0" causality="output" variability="continuous" initial="exact" start="1.0"/>
    <Float64 name="y2" valueReference="1" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="y3" valueReference="2" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="der(y1)" valueReference="3" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="der(y2)" valueReference="4" causality="local" variability="continuous" derivative="1"/>
    <Float64 name="der(y3)" valueReference="5" causality="local" variability="continuous" derivative="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <Output valueReference="1"/>
    <Output valueReference="2"/>
    <ContinuousStateDerivative valueReference="3"/>
    <ContinuousStateDerivative valueReference="4"/>
    <ContinuousStateDerivative valueReference="5"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
  </ModelStructure>
</fmiModelDescription>
