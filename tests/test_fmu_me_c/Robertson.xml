<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Robertson"
  description="Robertson's stiff chemical kinetics (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  guid="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b04}"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Robertson" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="y1" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="y2" valueReference="1" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="y3" valueReference="2" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <ScalarVariable name="der(y1)" valueReference="3" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="der(y2)" valueReference="4" causality="local" variability="continuous" initial="calculated"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="der(y3)" valueReference="5" causality="local" variability="continuous" initial="calculated"><Real derivative="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
    </Outputs>
    <Derivatives>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
