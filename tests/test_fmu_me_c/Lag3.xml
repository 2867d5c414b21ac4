<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Lag"
  description="FMI 3.0 Model Exchange face of Lag: x' = (u - x) / tau, an input held between communication points (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  instantiationToken="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b08}"
  variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Lag3" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="der(x)" valueReference="1" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="u" valueReference="2" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="tau" valueReference="3" causality="parameter" variability="fixed" start="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <ContinuousStateDerivative valueReference="1"/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>
