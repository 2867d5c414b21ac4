<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Hand" instantiationToken="{ab7a96c9-bcb0-597b-9231-89378d63cb6d}" description="Anthropomorphic hand with 15 position-servo joints (rapier3d) onto whose palm spheres are dropped" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Hand" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1/s"/>
    <Unit name="N.m"/>
    <Unit name="deg"/>
    <Unit name="rad/s"/>
    <Unit name="s"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi3Discard"/>
    <Category name="logStatusError" description="Calls that return fmi3Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="motor" valueReference="1" description="Servo command in [-1, 1] (saturated): -1 = joint straight (open), +1 = fully curled" causality="input" variability="continuous" start="-1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0 -1.0">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="angle" valueReference="2" description="Normalized joint angle (-1 = straight/open, +1 = joint_range) plus colored noise" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Boolean name="object_present" valueReference="3" description="A ball is inside the hand&apos;s volume (the framework&apos;s trigger)" causality="output" variability="discrete" initial="exact" start="false"/>
    <Int32 name="objects_dropped" valueReference="4" description="Number of balls dropped so far" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int32 name="objects_placed" valueReference="5" description="Number of balls that came to rest on the palm within place_window" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int32 name="objects_lost" valueReference="6" description="Number of balls that fell below the palm (lost)" causality="output" variability="discrete" initial="exact" start="0"/>
    <Boolean name="object_in_play" valueReference="7" description="A ball is in play (dropped and not yet removed)" causality="output" variability="discrete" initial="exact" start="false"/>
    <Float64 name="object_x" valueReference="8" description="x of the centre of the ball in play (0 when none); the palm spans -0.9..0.9" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="object_y" valueReference="9" description="Height of the centre of the ball in play (0 when none); the palm&apos;s top is at 0.15" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="object_z" valueReference="10" description="z of the centre of the ball in play (0 when none); the fingers leave the palm at z = 0.9" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="segment_x" valueReference="11" description="x of segment i&apos;s proximal joint (the segment&apos;s origin; joint order), palm frame y up" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_y" valueReference="12" description="y (height) of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_z" valueReference="13" description="z of segment i&apos;s proximal joint" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_qw" valueReference="14" description="w of segment i&apos;s orientation (unit quaternion w, x, y, z; 1, 0, 0, 0 = straight)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_qx" valueReference="15" description="x of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_qy" valueReference="16" description="y of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_qz" valueReference="17" description="z of segment i&apos;s orientation quaternion" causality="output" variability="continuous" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="physics_step" valueReference="18" description="Internal physics step; h must be a whole multiple" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="0.1" start="0.01"/>
    <Float64 name="noise" valueReference="19" description="Colored sensor noise amplitude sigma (tau = 0.1)" causality="parameter" variability="tunable" initial="exact" min="0.0" max="10.0" start="0.05"/>
    <Int32 name="seed" valueReference="20" description="Seed of the sensor noise and the drop offsets" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="joint_range" valueReference="21" description="Joint range from straight (0) to fully curled (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="deg" min="5e-324" max="180.0" start="72.0"/>
    <Float64 name="servo_gain" valueReference="22" description="Position servo: target joint velocity = gain * angle error (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="5e-324" max="10000.0" start="20.0"/>
    <Float64 name="servo_max_speed" valueReference="23" description="Largest joint velocity the servo commands (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="5e-324" max="1000.0" start="5.0"/>
    <Float64 name="servo_torque" valueReference="24" description="Torque limit of each joint motor (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="5e-324" max="10000.0" start="5.0"/>
    <Float64 name="segment_density" valueReference="25" description="Density of the finger segments (palm fixed)" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000.0" start="0.25"/>
    <Int32 name="solver_substeps" valueReference="26" description="rapier solver substeps per physics step" causality="parameter" variability="fixed" initial="exact" min="1" max="16" start="1"/>
    <Float64 name="drop_start" valueReference="27" description="Drops begin at this time (the experiments&apos; settle time)" causality="parameter" variability="tunable" initial="exact" unit="s" min="0.0" max="1000000000.0" start="300.0"/>
    <Boolean name="drops_enabled" valueReference="28" description="Whether balls are dropped" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Float64 name="drop_delay" valueReference="29" description="Time the hand must be empty before the next drop" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000000000.0" start="3.0"/>
    <Int32 name="objects_per_trial" valueReference="30" description="Number of drops in a trial (one run)" causality="parameter" variability="fixed" initial="exact" min="0" max="1000000" start="10"/>
    <Float64 name="hold_time" valueReference="31" description="A ball is removed this long after its drop (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="s" min="5e-324" max="1000000000.0" start="10.0"/>
    <Float64 name="place_window" valueReference="32" description="A ball counts as placed if at rest on the palm within this time of its drop (&gt; 0)" causality="parameter" variability="fixed" initial="exact" unit="s" min="5e-324" max="1000000000.0" start="5.0"/>
    <Float64 name="ball_radius" valueReference="33" description="Radius of the dropped sphere (&gt; 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.9" start="0.5"/>
    <Float64 name="ball_mass" valueReference="34" description="Mass of the dropped sphere" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000.0" start="0.3"/>
    <Float64 name="drop_height" valueReference="35" description="Height of the ball&apos;s centre above the palm&apos;s top face at the drop (at least ball_radius: the ball starts above the palm)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000.0" start="2.5"/>
    <Float64 name="drop_offset" valueReference="36" description="Largest horizontal drop offset from the palm&apos;s centre (uniform, x and z)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="0.9" start="0.2"/>
    <Float64 name="palm_size_x" valueReference="37" description="Palm box side along x (centred at the origin)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="palm_size_y" valueReference="38" description="Palm box thickness (y is up; the top face is at palm_size_y / 2)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="palm_size_z" valueReference="39" description="Palm box side along z (the fingers leave the +z edge)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="digit_base_x" valueReference="40" description="x of the point where digit i leaves the palm (thumb, index, middle, ring, little)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="digit_base_y" valueReference="41" description="y of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="digit_base_z" valueReference="42" description="z of the point where digit i leaves the palm" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="digit_axis_x" valueReference="43" description="x of the direction of straight digit i (its joints turn about axis x up)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="digit_axis_y" valueReference="44" description="y of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="digit_axis_z" valueReference="45" description="z of the direction of straight digit i" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="5"/>
    </Float64>
    <Float64 name="segment_length" valueReference="46" description="Joint-to-joint length of segment i (joint order: digit by digit, proximal to distal)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="15"/>
    </Float64>
    <Float64 name="segment_radius" valueReference="47" description="Radius of the capsule of every segment" causality="calculatedParameter" variability="fixed" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="19 20"/>
    <InitialUnknown valueReference="11" dependencies=""/>
    <InitialUnknown valueReference="12" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies=""/>
    <InitialUnknown valueReference="17" dependencies=""/>
    <InitialUnknown valueReference="37" dependencies=""/>
    <InitialUnknown valueReference="38" dependencies=""/>
    <InitialUnknown valueReference="39" dependencies=""/>
    <InitialUnknown valueReference="40" dependencies=""/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies=""/>
    <InitialUnknown valueReference="43" dependencies=""/>
    <InitialUnknown valueReference="44" dependencies=""/>
    <InitialUnknown valueReference="45" dependencies=""/>
    <InitialUnknown valueReference="46" dependencies=""/>
    <InitialUnknown valueReference="47" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
