<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Decay"
  description="FMI 3.0 Model Exchange face of Decay: x' = -k x + q x^2 (q = 0: exact solution x0 exp(-k t)); NaN derivative after nan_at (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  instantiationToken="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b01}"
  variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Decay3" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="1.0"/>
    <Float64 name="der(x)" valueReference="1" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="1.0"/>
    <Float64 name="nan_at" valueReference="3" causality="parameter" variability="fixed" start="1e+300"/>
    <Float64 name="q" valueReference="4" causality="parameter" variability="fixed" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <ContinuousStateDerivative valueReference="1"/>
    <InitialUnknown valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>
