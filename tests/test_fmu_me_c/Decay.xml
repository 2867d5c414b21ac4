<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Decay"
  description="x' = -k x + q x^2 (q = 0: exact solution x0 exp(-k t)); NaN derivative after nan_at (C test FMU of gos-fmi)"
  generationTool="gos-fmi tests/test_fmu_me_c"
  guid="{8c4e4b1a-2f6e-4a35-9d0b-6e1f0c2a3b01}"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Decay" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="1" causality="local" variability="continuous" initial="calculated"><Real derivative="1"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"><Real start="1.0"/></ScalarVariable>
    <ScalarVariable name="nan_at" valueReference="3" causality="parameter" variability="fixed"><Real start="1e+300"/></ScalarVariable>
    <ScalarVariable name="q" valueReference="4" causality="parameter" variability="fixed"><Real start="0.0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
