<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BouncingBall"
  description="FMI 3.0 Model Exchange face of BouncingBall: a ball bouncing on the ground (state events on h) (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  instantiationToken="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b02}"
  variableNamingConvention="structured">
  <ModelExchange modelIdentifier="BouncingBall3" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100" causality="independent" variability="continuous"/>
    <Float64 name="h" valueReference="0" causality="output" variability="continuous" initial="exact" start="1.0"/>
    <Float64 name="v" valueReference="1" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="der(h)" valueReference="2" causality="local" variability="continuous" derivative="0"/>
    <Float64 name="der(v)" valueReference="3" causality="local" variability="continuous" derivative="1"/>
    <Float64 name="g" valueReference="4" causality="parameter" variability="fixed" start="9.81"/>
    <Float64 name="e" valueReference="5" causality="parameter" variability="tunable" start="0.7"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0"/>
    <Output valueReference="1"/>
    <ContinuousStateDerivative valueReference="2"/>
    <ContinuousStateDerivative valueReference="3"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <EventIndicator valueReference="0"/>
  </ModelStructure>
</fmiModelDescription>
