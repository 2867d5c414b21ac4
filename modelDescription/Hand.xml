<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Hand" guid="{db582005-bd90-53f5-8c26-30e8cdee0202}" description="Anthropomorphic hand with 15 position-servo joints (rapier3d) onto whose palm spheres are dropped" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Hand" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s"/>
    <Unit name="N.m"/>
    <Unit name="deg"/>
    <Unit name="rad/s"/>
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
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="motor[1]" valueReference="0" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="motor[2]" valueReference="1" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="motor[3]" valueReference="2" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="motor[4]" valueReference="3" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="motor[5]" valueReference="4" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="motor[6]" valueReference="5" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="motor[7]" valueReference="6" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="motor[8]" valueReference="7" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor[9]" valueReference="8" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor[10]" valueReference="9" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="motor[11]" valueReference="10" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="motor[12]" valueReference="11" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="motor[13]" valueReference="12" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="motor[14]" valueReference="13" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="motor[15]" valueReference="14" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous">
      <Real start="-1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="angle[1]" valueReference="15" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="angle[2]" valueReference="16" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="angle[3]" valueReference="17" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="angle[4]" valueReference="18" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="angle[5]" valueReference="19" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="angle[6]" valueReference="20" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="angle[7]" valueReference="21" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="angle[8]" valueReference="22" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="angle[9]" valueReference="23" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="angle[10]" valueReference="24" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="angle[11]" valueReference="25" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="angle[12]" valueReference="26" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="angle[13]" valueReference="27" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="angle[14]" valueReference="28" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="angle[15]" valueReference="29" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="object_present" valueReference="0" description="A ball is inside the hand&apos;s volume (the framework&apos;s trigger)" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="objects_dropped" valueReference="0" description="Number of balls dropped so far" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="objects_placed" valueReference="1" description="Number of balls that came to rest on the palm within place_window" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="objects_lost" valueReference="2" description="Number of balls that fell below the palm (lost)" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="object_in_play" valueReference="1" description="A ball is in play (dropped and not yet removed)" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="object_x" valueReference="30" description="x of the centre of the ball in play (0 when none); the palm spans -0.9..0.9" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="object_y" valueReference="31" description="Height of the centre of the ball in play (0 when none); the palm&apos;s top is at 0.15" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="object_z" valueReference="32" description="z of the centre of the ball in play (0 when none); the fingers leave the palm at z = 0.9" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="segment_x[1]" valueReference="33" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="segment_x[2]" valueReference="34" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="segment_x[3]" valueReference="35" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="segment_x[4]" valueReference="36" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="segment_x[5]" valueReference="37" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="segment_x[6]" valueReference="38" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="segment_x[7]" valueReference="39" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="segment_x[8]" valueReference="40" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="segment_x[9]" valueReference="41" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="segment_x[10]" valueReference="42" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="segment_x[11]" valueReference="43" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="segment_x[12]" valueReference="44" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="segment_x[13]" valueReference="45" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="segment_x[14]" valueReference="46" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="segment_x[15]" valueReference="47" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="segment_y[1]" valueReference="48" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="segment_y[2]" valueReference="49" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="segment_y[3]" valueReference="50" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="segment_y[4]" valueReference="51" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="segment_y[5]" valueReference="52" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="segment_y[6]" valueReference="53" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="segment_y[7]" valueReference="54" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="segment_y[8]" valueReference="55" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="segment_y[9]" valueReference="56" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="segment_y[10]" valueReference="57" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="segment_y[11]" valueReference="58" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="segment_y[12]" valueReference="59" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="segment_y[13]" valueReference="60" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="segment_y[14]" valueReference="61" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="segment_y[15]" valueReference="62" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="segment_z[1]" valueReference="63" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="segment_z[2]" valueReference="64" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="segment_z[3]" valueReference="65" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="segment_z[4]" valueReference="66" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="segment_z[5]" valueReference="67" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="segment_z[6]" valueReference="68" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="segment_z[7]" valueReference="69" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="segment_z[8]" valueReference="70" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="segment_z[9]" valueReference="71" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="segment_z[10]" valueReference="72" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="segment_z[11]" valueReference="73" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="segment_z[12]" valueReference="74" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="segment_z[13]" valueReference="75" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="segment_z[14]" valueReference="76" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="segment_z[15]" valueReference="77" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="segment_qw[1]" valueReference="78" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="segment_qw[2]" valueReference="79" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="segment_qw[3]" valueReference="80" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="segment_qw[4]" valueReference="81" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="segment_qw[5]" valueReference="82" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="segment_qw[6]" valueReference="83" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="segment_qw[7]" valueReference="84" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="segment_qw[8]" valueReference="85" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="segment_qw[9]" valueReference="86" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="segment_qw[10]" valueReference="87" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="segment_qw[11]" valueReference="88" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="segment_qw[12]" valueReference="89" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="segment_qw[13]" valueReference="90" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="segment_qw[14]" valueReference="91" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="segment_qw[15]" valueReference="92" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="segment_qx[1]" valueReference="93" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="segment_qx[2]" valueReference="94" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="segment_qx[3]" valueReference="95" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="segment_qx[4]" valueReference="96" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="segment_qx[5]" valueReference="97" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="segment_qx[6]" valueReference="98" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="segment_qx[7]" valueReference="99" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="segment_qx[8]" valueReference="100" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="segment_qx[9]" valueReference="101" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="segment_qx[10]" valueReference="102" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="segment_qx[11]" valueReference="103" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="segment_qx[12]" valueReference="104" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="segment_qx[13]" valueReference="105" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="segment_qx[14]" valueReference="106" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="segment_qx[15]" valueReference="107" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="segment_qy[1]" valueReference="108" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="segment_qy[2]" valueReference="109" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="segment_qy[3]" valueReference="110" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="segment_qy[4]" valueReference="111" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="segment_qy[5]" valueReference="112" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="segment_qy[6]" valueReference="113" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="segment_qy[7]" valueReference="114" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="segment_qy[8]" valueReference="115" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="segment_qy[9]" valueReference="116" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="segment_qy[10]" valueReference="117" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="segment_qy[11]" valueReference="118" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="segment_qy[12]" valueReference="119" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="segment_qy[13]" valueReference="120" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="segment_qy[14]" valueReference="121" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="segment_qy[15]" valueReference="122" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="segment_qz[1]" valueReference="123" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="segment_qz[2]" valueReference="124" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="segment_qz[3]" valueReference="125" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="segment_qz[4]" valueReference="126" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="segment_qz[5]" valueReference="127" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="segment_qz[6]" valueReference="128" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="segment_qz[7]" valueReference="129" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="segment_qz[8]" valueReference="130" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="segment_qz[9]" valueReference="131" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="segment_qz[10]" valueReference="132" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="segment_qz[11]" valueReference="133" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="segment_qz[12]" valueReference="134" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="segment_qz[13]" valueReference="135" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="segment_qz[14]" valueReference="136" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="segment_qz[15]" valueReference="137" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="physics_step" valueReference="138" description="Internal physics step; h must be a whole multiple" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="noise" valueReference="139" description="Colored sensor noise amplitude sigma (tau = 0.1)" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="seed" valueReference="3" description="Seed of the sensor noise and the drop offsets" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="joint_range" valueReference="140" description="Joint range from straight (0) to fully curled (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" min="5e-324" max="180.0" start="72.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="servo_gain" valueReference="141" description="Position servo: target joint velocity = gain * angle error (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="5e-324" max="10000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="servo_max_speed" valueReference="142" description="Largest joint velocity the servo commands (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="5e-324" max="1000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="servo_torque" valueReference="143" description="Torque limit of each joint motor (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="5e-324" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="segment_density" valueReference="144" description="Density of the finger segments (palm fixed)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="solver_substeps" valueReference="4" description="rapier solver substeps per physics step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="1"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="drop_start" valueReference="145" description="Drops begin at this time (the experiments&apos; settle time)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="1000000000.0" start="300.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="drops_enabled" valueReference="2" description="Whether balls are dropped" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="drop_delay" valueReference="146" description="Time the hand must be empty before the next drop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="objects_per_trial" valueReference="5" description="Number of drops in a trial (one run)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="hold_time" valueReference="147" description="A ball is removed this long after its drop (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="5e-324" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="place_window" valueReference="148" description="A ball counts as placed if at rest on the palm within this time of its drop (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="5e-324" max="1000000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="ball_radius" valueReference="149" description="Radius of the dropped sphere (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="5e-324" max="0.9" start="0.5"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="ball_mass" valueReference="150" description="Mass of the dropped sphere" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="drop_height" valueReference="151" description="Height of the ball&apos;s centre above the palm&apos;s top face at the drop (at least ball_radius: the ball starts above the palm)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="drop_offset" valueReference="152" description="Largest horizontal drop offset from the palm&apos;s centre (uniform, x and z)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.9" start="0.2"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="palm_size_x" valueReference="153" description="Palm box side along x (centred at the origin)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="palm_size_y" valueReference="154" description="Palm box thickness (y is up; the top face is at palm_size_y / 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="palm_size_z" valueReference="155" description="Palm box side along z (the fingers leave the +z edge)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="digit_base_x[1]" valueReference="156" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="digit_base_x[2]" valueReference="157" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="digit_base_x[3]" valueReference="158" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="digit_base_x[4]" valueReference="159" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="digit_base_x[5]" valueReference="160" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="digit_base_y[1]" valueReference="161" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="digit_base_y[2]" valueReference="162" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="digit_base_y[3]" valueReference="163" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="digit_base_y[4]" valueReference="164" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="digit_base_y[5]" valueReference="165" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="digit_base_z[1]" valueReference="166" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="digit_base_z[2]" valueReference="167" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="digit_base_z[3]" valueReference="168" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="digit_base_z[4]" valueReference="169" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="digit_base_z[5]" valueReference="170" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="digit_axis_x[1]" valueReference="171" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="digit_axis_x[2]" valueReference="172" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="digit_axis_x[3]" valueReference="173" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="digit_axis_x[4]" valueReference="174" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="digit_axis_x[5]" valueReference="175" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="digit_axis_y[1]" valueReference="176" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="digit_axis_y[2]" valueReference="177" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="digit_axis_y[3]" valueReference="178" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="digit_axis_y[4]" valueReference="179" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="digit_axis_y[5]" valueReference="180" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="digit_axis_z[1]" valueReference="181" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="digit_axis_z[2]" valueReference="182" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="digit_axis_z[3]" valueReference="183" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="digit_axis_z[4]" valueReference="184" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="digit_axis_z[5]" valueReference="185" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="segment_length[1]" valueReference="186" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="segment_length[2]" valueReference="187" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="segment_length[3]" valueReference="188" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="segment_length[4]" valueReference="189" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="segment_length[5]" valueReference="190" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="segment_length[6]" valueReference="191" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="segment_length[7]" valueReference="192" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="segment_length[8]" valueReference="193" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="segment_length[9]" valueReference="194" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="segment_length[10]" valueReference="195" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="segment_length[11]" valueReference="196" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="segment_length[12]" valueReference="197" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="segment_length[13]" valueReference="198" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="segment_length[14]" valueReference="199" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="segment_length[15]" valueReference="200" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="segment_radius" valueReference="201" description="Radius of the capsule of every segment" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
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
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16" dependencies="145 146"/>
      <Unknown index="17" dependencies="145 146"/>
      <Unknown index="18" dependencies="145 146"/>
      <Unknown index="19" dependencies="145 146"/>
      <Unknown index="20" dependencies="145 146"/>
      <Unknown index="21" dependencies="145 146"/>
      <Unknown index="22" dependencies="145 146"/>
      <Unknown index="23" dependencies="145 146"/>
      <Unknown index="24" dependencies="145 146"/>
      <Unknown index="25" dependencies="145 146"/>
      <Unknown index="26" dependencies="145 146"/>
      <Unknown index="27" dependencies="145 146"/>
      <Unknown index="28" dependencies="145 146"/>
      <Unknown index="29" dependencies="145 146"/>
      <Unknown index="30" dependencies="145 146"/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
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
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
