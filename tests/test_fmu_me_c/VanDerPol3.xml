<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VanDerPol"
  description="FMI 3.0 Model Exchange face of VanDerPol: Van der Pol's oscillator (stiff for large mu), with directional derivatives (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  instantiationToken="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b05}"
  variableNamingConvention="structured">
  <ModelExchange modelIdentifier="VanDerPol3" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100" causality="independent" variability="continuous"/>
    <Float64 name="x0" valueReference="0" causality="output" variability="continuous" initial="exact" start="2.0"/>
    <Float64 name="x1" valueReference="1" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="der(x0)" valueReference="2" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="der(x1)" valueReference="3" causality="local" variability="continuous" derivative="1"/>
    <Float64 name="mu" valueReference="4" causality="parameter" variability="fixed" start="1.0"/>
    <Float64 name="jacobians" valueReference="5" causality="local" variability="continuous" initial="exact" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <Output valueReference="1"/>
    <ContinuousStateDerivative valueReference="2"/>
    <ContinuousStateDerivative valueReference="3"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
  </ModelStructure>
</fmiModelDescription>
