<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Primitives4" guid="{0a016a54-b213-5a66-b184-5ff832b19053}" description="Predefined primitives (no adaptation): drive straight, reverse when the wheel velocities collapse (collision)" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Primitives4" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x[1]" valueReference="0" description="measured wheel velocity (normalized)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="x[2]" valueReference="1" description="measured wheel velocity (normalized)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x[3]" valueReference="2" description="measured wheel velocity (normalized)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x[4]" valueReference="3" description="measured wheel velocity (normalized)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="y[1]" valueReference="4" description="wheel command" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="y[2]" valueReference="5" description="wheel command" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="y[3]" valueReference="6" description="wheel command" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="y[4]" valueReference="7" description="wheel command" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="speed" valueReference="8" description="command magnitude" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="stall_threshold" valueReference="9" description="stall when mean(direction*x) &lt; stall_threshold*speed" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="stall_time" valueReference="10" description="stall duration before reversing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="reverse_hold" valueReference="11" description="stall detection off for this long after a reversal and at the start" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="direction" valueReference="0" description="+1 forward, -1 backward" causality="local" variability="discrete" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="reversals" valueReference="1" description="reversals so far" causality="local" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
