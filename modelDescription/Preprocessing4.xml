<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Preprocessing4" guid="{89b968ec-03cc-59fb-b6ee-828f6bd474e1}" description="Goal-orientation framework, pre-processing N with 4 channels: x^C = (x^R - b q) / p (Eq. 3) or the general Eq. 2; model G x^R(t+1) ~ b y^R(t) learned online" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Preprocessing4" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <LogCategories>
    <Category name="logEvents" description="Events and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="xR[1]" valueReference="0" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="xR[2]" valueReference="1" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="xR[3]" valueReference="2" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="xR[4]" valueReference="3" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="yR[1]" valueReference="4" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="yR[2]" valueReference="5" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="yR[3]" valueReference="6" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="yR[4]" valueReference="7" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="p[1]" valueReference="8" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p[2]" valueReference="9" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="p[3]" valueReference="10" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="p[4]" valueReference="11" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q[1]" valueReference="12" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="q[2]" valueReference="13" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="q[3]" valueReference="14" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="q[4]" valueReference="15" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="xC[1]" valueReference="16" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="xC[2]" valueReference="17" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="xC[3]" valueReference="18" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="xC[4]" valueReference="19" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="b[1]" valueReference="20" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="b[2]" valueReference="21" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="b[3]" valueReference="22" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="b[4]" valueReference="23" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="eps_b" valueReference="24" description="learning rate of model G" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="b_init" valueReference="25" description="initial response strength (B = b_init I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="learn_b" valueReference="0" description="model G learns (tunable)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="general" valueReference="1" description="general Eq. 2 with a full matrix B instead of the simplified Eq. 3" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="B[1,1]" valueReference="26" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="B[1,2]" valueReference="27" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="B[1,3]" valueReference="28" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="B[1,4]" valueReference="29" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="B[2,1]" valueReference="30" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="B[2,2]" valueReference="31" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="B[2,3]" valueReference="32" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="B[2,4]" valueReference="33" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="B[3,1]" valueReference="34" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="B[3,2]" valueReference="35" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="B[3,3]" valueReference="36" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="B[3,4]" valueReference="37" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="B[4,1]" valueReference="38" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="B[4,2]" valueReference="39" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="B[4,3]" valueReference="40" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="B[4,4]" valueReference="41" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="fallbacks" valueReference="0" description="Eq. 2 evaluations that fell back to Eq. 3" causality="local" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies="1 5 9 13 26 28"/>
      <Unknown index="18" dependencies="2 6 10 14 26 28"/>
      <Unknown index="19" dependencies="3 7 11 15 26 28"/>
      <Unknown index="20" dependencies="4 8 12 16 26 28"/>
      <Unknown index="21" dependencies="26"/>
      <Unknown index="22" dependencies="26"/>
      <Unknown index="23" dependencies="26"/>
      <Unknown index="24" dependencies="26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
