<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Preprocessing15" guid="{d19ce0a2-6493-5f2d-8dcd-fcc741610d69}" description="Goal-orientation framework, pre-processing N with 15 channels: x^C = (x^R - b q) / p (Eq. 3) or the general Eq. 2; model G x^R(t+1) ~ b y^R(t) learned online" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Preprocessing15" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="xR[5]" valueReference="4" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="xR[6]" valueReference="5" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="xR[7]" valueReference="6" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="xR[8]" valueReference="7" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="xR[9]" valueReference="8" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="xR[10]" valueReference="9" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="xR[11]" valueReference="10" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="xR[12]" valueReference="11" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="xR[13]" valueReference="12" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="xR[14]" valueReference="13" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="xR[15]" valueReference="14" description="robot sensor x^R(t)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="yR[1]" valueReference="15" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="yR[2]" valueReference="16" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="yR[3]" valueReference="17" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="yR[4]" valueReference="18" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="yR[5]" valueReference="19" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="yR[6]" valueReference="20" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="yR[7]" valueReference="21" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="yR[8]" valueReference="22" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="yR[9]" valueReference="23" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="yR[10]" valueReference="24" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="yR[11]" valueReference="25" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="yR[12]" valueReference="26" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="yR[13]" valueReference="27" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="yR[14]" valueReference="28" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="yR[15]" valueReference="29" description="motor command Post applied over the last step (it produced xR)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="p[1]" valueReference="30" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="p[2]" valueReference="31" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="p[3]" valueReference="32" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p[4]" valueReference="33" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p[5]" valueReference="34" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="p[6]" valueReference="35" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="p[7]" valueReference="36" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="p[8]" valueReference="37" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="p[9]" valueReference="38" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="p[10]" valueReference="39" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="p[11]" valueReference="40" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p[12]" valueReference="41" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="p[13]" valueReference="42" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="p[14]" valueReference="43" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="p[15]" valueReference="44" description="p Post applied over the last step (&gt; 0; a value &lt;= 0 counts as this start value at initialization, where the Pre/Post loop may still be cut)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="q[1]" valueReference="45" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="q[2]" valueReference="46" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="q[3]" valueReference="47" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q[4]" valueReference="48" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="q[5]" valueReference="49" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="q[6]" valueReference="50" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="q[7]" valueReference="51" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="q[8]" valueReference="52" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="q[9]" valueReference="53" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="q[10]" valueReference="54" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="q[11]" valueReference="55" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q[12]" valueReference="56" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="q[13]" valueReference="57" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q[14]" valueReference="58" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="q[15]" valueReference="59" description="q Post applied over the last step" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="xC[1]" valueReference="60" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="xC[2]" valueReference="61" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="xC[3]" valueReference="62" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="xC[4]" valueReference="63" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="xC[5]" valueReference="64" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="xC[6]" valueReference="65" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="xC[7]" valueReference="66" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="xC[8]" valueReference="67" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="xC[9]" valueReference="68" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="xC[10]" valueReference="69" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="xC[11]" valueReference="70" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="xC[12]" valueReference="71" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="xC[13]" valueReference="72" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="xC[14]" valueReference="73" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="xC[15]" valueReference="74" description="controller sensor x^C" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="b[1]" valueReference="75" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="b[2]" valueReference="76" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="b[3]" valueReference="77" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="b[4]" valueReference="78" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="b[5]" valueReference="79" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="b[6]" valueReference="80" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="b[7]" valueReference="81" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="b[8]" valueReference="82" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="b[9]" valueReference="83" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="b[10]" valueReference="84" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="b[11]" valueReference="85" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="b[12]" valueReference="86" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="b[13]" valueReference="87" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="b[14]" valueReference="88" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="b[15]" valueReference="89" description="model G response strength b_i (B_ii)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="eps_b" valueReference="90" description="learning rate of model G" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="b_init" valueReference="91" description="initial response strength (B = b_init I)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="learn_b" valueReference="0" description="model G learns (tunable)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="general" valueReference="1" description="general Eq. 2 with a full matrix B instead of the simplified Eq. 3" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="B[1,1]" valueReference="92" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="B[1,2]" valueReference="93" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="B[1,3]" valueReference="94" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="B[1,4]" valueReference="95" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="B[1,5]" valueReference="96" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="B[1,6]" valueReference="97" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="B[1,7]" valueReference="98" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="B[1,8]" valueReference="99" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="B[1,9]" valueReference="100" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="B[1,10]" valueReference="101" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="B[1,11]" valueReference="102" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="B[1,12]" valueReference="103" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="B[1,13]" valueReference="104" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="B[1,14]" valueReference="105" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="B[1,15]" valueReference="106" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="B[2,1]" valueReference="107" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="B[2,2]" valueReference="108" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="B[2,3]" valueReference="109" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="B[2,4]" valueReference="110" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="B[2,5]" valueReference="111" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="B[2,6]" valueReference="112" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="B[2,7]" valueReference="113" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="B[2,8]" valueReference="114" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="B[2,9]" valueReference="115" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="B[2,10]" valueReference="116" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="B[2,11]" valueReference="117" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="B[2,12]" valueReference="118" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="B[2,13]" valueReference="119" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="B[2,14]" valueReference="120" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="B[2,15]" valueReference="121" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="B[3,1]" valueReference="122" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="B[3,2]" valueReference="123" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="B[3,3]" valueReference="124" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="B[3,4]" valueReference="125" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="B[3,5]" valueReference="126" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="B[3,6]" valueReference="127" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="B[3,7]" valueReference="128" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="B[3,8]" valueReference="129" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="B[3,9]" valueReference="130" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="B[3,10]" valueReference="131" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="B[3,11]" valueReference="132" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="B[3,12]" valueReference="133" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="B[3,13]" valueReference="134" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="B[3,14]" valueReference="135" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="B[3,15]" valueReference="136" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="B[4,1]" valueReference="137" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="B[4,2]" valueReference="138" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="B[4,3]" valueReference="139" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="B[4,4]" valueReference="140" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="B[4,5]" valueReference="141" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="B[4,6]" valueReference="142" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="B[4,7]" valueReference="143" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="B[4,8]" valueReference="144" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="B[4,9]" valueReference="145" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="B[4,10]" valueReference="146" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="B[4,11]" valueReference="147" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="B[4,12]" valueReference="148" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="B[4,13]" valueReference="149" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="B[4,14]" valueReference="150" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="B[4,15]" valueReference="151" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="B[5,1]" valueReference="152" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="B[5,2]" valueReference="153" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="B[5,3]" valueReference="154" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="B[5,4]" valueReference="155" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="B[5,5]" valueReference="156" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="B[5,6]" valueReference="157" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="B[5,7]" valueReference="158" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="B[5,8]" valueReference="159" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="B[5,9]" valueReference="160" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="B[5,10]" valueReference="161" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="B[5,11]" valueReference="162" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="B[5,12]" valueReference="163" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="B[5,13]" valueReference="164" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="B[5,14]" valueReference="165" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="B[5,15]" valueReference="166" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="B[6,1]" valueReference="167" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="B[6,2]" valueReference="168" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="B[6,3]" valueReference="169" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="B[6,4]" valueReference="170" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="B[6,5]" valueReference="171" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="B[6,6]" valueReference="172" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="B[6,7]" valueReference="173" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="B[6,8]" valueReference="174" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="B[6,9]" valueReference="175" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="B[6,10]" valueReference="176" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="B[6,11]" valueReference="177" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="B[6,12]" valueReference="178" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="B[6,13]" valueReference="179" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="B[6,14]" valueReference="180" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="B[6,15]" valueReference="181" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="B[7,1]" valueReference="182" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="B[7,2]" valueReference="183" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="B[7,3]" valueReference="184" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="B[7,4]" valueReference="185" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="B[7,5]" valueReference="186" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="B[7,6]" valueReference="187" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="B[7,7]" valueReference="188" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="B[7,8]" valueReference="189" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="B[7,9]" valueReference="190" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="B[7,10]" valueReference="191" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="B[7,11]" valueReference="192" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="B[7,12]" valueReference="193" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="B[7,13]" valueReference="194" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="B[7,14]" valueReference="195" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="B[7,15]" valueReference="196" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="B[8,1]" valueReference="197" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="B[8,2]" valueReference="198" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="B[8,3]" valueReference="199" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="B[8,4]" valueReference="200" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="B[8,5]" valueReference="201" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="B[8,6]" valueReference="202" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="B[8,7]" valueReference="203" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="B[8,8]" valueReference="204" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="B[8,9]" valueReference="205" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="B[8,10]" valueReference="206" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="B[8,11]" valueReference="207" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="B[8,12]" valueReference="208" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="B[8,13]" valueReference="209" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="B[8,14]" valueReference="210" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="B[8,15]" valueReference="211" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="B[9,1]" valueReference="212" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="B[9,2]" valueReference="213" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="B[9,3]" valueReference="214" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="B[9,4]" valueReference="215" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="B[9,5]" valueReference="216" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="B[9,6]" valueReference="217" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="B[9,7]" valueReference="218" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="B[9,8]" valueReference="219" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="B[9,9]" valueReference="220" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="B[9,10]" valueReference="221" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="B[9,11]" valueReference="222" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="B[9,12]" valueReference="223" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="B[9,13]" valueReference="224" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="B[9,14]" valueReference="225" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="B[9,15]" valueReference="226" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="B[10,1]" valueReference="227" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="B[10,2]" valueReference="228" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="B[10,3]" valueReference="229" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="B[10,4]" valueReference="230" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="B[10,5]" valueReference="231" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="B[10,6]" valueReference="232" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="B[10,7]" valueReference="233" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="B[10,8]" valueReference="234" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="B[10,9]" valueReference="235" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="B[10,10]" valueReference="236" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="B[10,11]" valueReference="237" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="B[10,12]" valueReference="238" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="B[10,13]" valueReference="239" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="B[10,14]" valueReference="240" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="B[10,15]" valueReference="241" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="B[11,1]" valueReference="242" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="B[11,2]" valueReference="243" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="B[11,3]" valueReference="244" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="B[11,4]" valueReference="245" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="B[11,5]" valueReference="246" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="B[11,6]" valueReference="247" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="B[11,7]" valueReference="248" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="B[11,8]" valueReference="249" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="B[11,9]" valueReference="250" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="B[11,10]" valueReference="251" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="B[11,11]" valueReference="252" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="B[11,12]" valueReference="253" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="B[11,13]" valueReference="254" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="B[11,14]" valueReference="255" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="B[11,15]" valueReference="256" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="B[12,1]" valueReference="257" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="B[12,2]" valueReference="258" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="B[12,3]" valueReference="259" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="B[12,4]" valueReference="260" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="B[12,5]" valueReference="261" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="B[12,6]" valueReference="262" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="B[12,7]" valueReference="263" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="B[12,8]" valueReference="264" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="B[12,9]" valueReference="265" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="B[12,10]" valueReference="266" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="B[12,11]" valueReference="267" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="B[12,12]" valueReference="268" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="B[12,13]" valueReference="269" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="B[12,14]" valueReference="270" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="B[12,15]" valueReference="271" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="B[13,1]" valueReference="272" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="B[13,2]" valueReference="273" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="B[13,3]" valueReference="274" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="B[13,4]" valueReference="275" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="B[13,5]" valueReference="276" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="B[13,6]" valueReference="277" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="B[13,7]" valueReference="278" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="B[13,8]" valueReference="279" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="B[13,9]" valueReference="280" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="B[13,10]" valueReference="281" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="B[13,11]" valueReference="282" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="B[13,12]" valueReference="283" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="B[13,13]" valueReference="284" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="B[13,14]" valueReference="285" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="B[13,15]" valueReference="286" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="B[14,1]" valueReference="287" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="B[14,2]" valueReference="288" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="B[14,3]" valueReference="289" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="B[14,4]" valueReference="290" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="B[14,5]" valueReference="291" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="B[14,6]" valueReference="292" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="B[14,7]" valueReference="293" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="B[14,8]" valueReference="294" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="B[14,9]" valueReference="295" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="B[14,10]" valueReference="296" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="B[14,11]" valueReference="297" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="B[14,12]" valueReference="298" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="B[14,13]" valueReference="299" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="B[14,14]" valueReference="300" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="B[14,15]" valueReference="301" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="B[15,1]" valueReference="302" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="B[15,2]" valueReference="303" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="B[15,3]" valueReference="304" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="B[15,4]" valueReference="305" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="B[15,5]" valueReference="306" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="B[15,6]" valueReference="307" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="B[15,7]" valueReference="308" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="B[15,8]" valueReference="309" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="B[15,9]" valueReference="310" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="B[15,10]" valueReference="311" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="B[15,11]" valueReference="312" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="B[15,12]" valueReference="313" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="B[15,13]" valueReference="314" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="B[15,14]" valueReference="315" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="B[15,15]" valueReference="316" description="model G matrix entry B_ij" causality="local" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="fallbacks" valueReference="0" description="Eq. 2 evaluations that fell back to Eq. 3" causality="local" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61" dependencies="1 16 31 46 92 94"/>
      <Unknown index="62" dependencies="2 17 32 47 92 94"/>
      <Unknown index="63" dependencies="3 18 33 48 92 94"/>
      <Unknown index="64" dependencies="4 19 34 49 92 94"/>
      <Unknown index="65" dependencies="5 20 35 50 92 94"/>
      <Unknown index="66" dependencies="6 21 36 51 92 94"/>
      <Unknown index="67" dependencies="7 22 37 52 92 94"/>
      <Unknown index="68" dependencies="8 23 38 53 92 94"/>
      <Unknown index="69" dependencies="9 24 39 54 92 94"/>
      <Unknown index="70" dependencies="10 25 40 55 92 94"/>
      <Unknown index="71" dependencies="11 26 41 56 92 94"/>
      <Unknown index="72" dependencies="12 27 42 57 92 94"/>
      <Unknown index="73" dependencies="13 28 43 58 92 94"/>
      <Unknown index="74" dependencies="14 29 44 59 92 94"/>
      <Unknown index="75" dependencies="15 30 45 60 92 94"/>
      <Unknown index="76" dependencies="92"/>
      <Unknown index="77" dependencies="92"/>
      <Unknown index="78" dependencies="92"/>
      <Unknown index="79" dependencies="92"/>
      <Unknown index="80" dependencies="92"/>
      <Unknown index="81" dependencies="92"/>
      <Unknown index="82" dependencies="92"/>
      <Unknown index="83" dependencies="92"/>
      <Unknown index="84" dependencies="92"/>
      <Unknown index="85" dependencies="92"/>
      <Unknown index="86" dependencies="92"/>
      <Unknown index="87" dependencies="92"/>
      <Unknown index="88" dependencies="92"/>
      <Unknown index="89" dependencies="92"/>
      <Unknown index="90" dependencies="92"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
