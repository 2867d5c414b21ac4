<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Passthrough" guid="{8d20e2f3-a455-52ae-bc31-b76389de4bd3}" description="Test FMU: y = gain*u + offset, with fault injection" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Passthrough" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents" description="Events and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
    <Category name="logPassthrough" description="Messages of the Passthrough model"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="u" valueReference="0" description="input" causality="input" variability="continuous">
      <Real min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="y" valueReference="1" description="gain*u + offset" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="gain" valueReference="2" description="tunable gain" causality="parameter" variability="tunable" initial="exact">
      <Real min="-100.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="offset" valueReference="3" description="tunable offset" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="gain2" valueReference="4" description="2*gain at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="time" valueReference="5" description="end of the last step" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="fault_time" valueReference="6" description="fault fires at the first call at/after this time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="steps" valueReference="0" description="number of doSteps" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k" valueReference="1" description="integer input" causality="input" variability="discrete">
      <Integer min="-5" max="5" start="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="k_out" valueReference="2" description="k from the last step" causality="output" variability="discrete" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="flag" valueReference="0" description="boolean input" causality="input" variability="discrete">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="flag_out" valueReference="1" description="not flag, from the last step" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="fault_call" valueReference="0" description="call to fault: &apos;&apos;, doStep, getReal, ..." causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="fault_status" valueReference="1" description="warning, discard, error, fatal or panic" causality="parameter" variability="fixed" initial="exact">
      <String start="error"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="label" valueReference="2" description="a tunable string with a % sign" causality="parameter" variability="tunable" initial="exact">
      <String start="50% &lt;test&gt; &amp; &quot;x&quot;"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="12" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
