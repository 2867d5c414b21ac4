<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="WheeledRobot" instantiationToken="{63a05e6c-c98d-5aa4-8d4a-310869c432ec}" description="LpzRobots&apos; Nimm4 four-wheeled robot in a 32 x 32 walled arena with four goals (rapier3d)" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="WheeledRobot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="Hz"/>
    <Unit name="N"/>
    <Unit name="N.m"/>
    <Unit name="deg"/>
    <Unit name="deg/s"/>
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
    <Float64 name="motor" valueReference="1" description="wheel command in [-1, 1] (saturated); FL, FR, RL, RR" causality="input" variability="continuous" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel_velocity" valueReference="2" description="wheel angular velocity relative to the body / max_wheel_speed, plus colored noise" causality="output" variability="continuous" initial="exact" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="goal_angle" valueReference="3" description="angle from the forward direction to the active goal, positive = goal on the right" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="x" valueReference="4" description="body centre x" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y" valueReference="5" description="body centre y (x, y, up right-handed)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="heading" valueReference="6" description="forward direction, counter-clockwise from +x" causality="output" variability="continuous" initial="calculated" unit="deg"/>
    <Float64 name="speed" valueReference="7" description="planar speed of the body centre" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="forward_speed" valueReference="8" description="planar velocity along the heading (negative when reversing)" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="yaw_rate" valueReference="9" description="rate of heading, positive = turning left" causality="output" variability="continuous" initial="exact" unit="deg/s" start="0.0"/>
    <Int32 name="goal_index" valueReference="10" description="active goal 0..3" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int32 name="goals_reached" valueReference="11" description="goals reached in order (cumulative)" causality="output" variability="discrete" initial="exact" start="0"/>
    <Boolean name="collision" valueReference="12" description="the body or a wheel touched a wall or obstacle during the last step" causality="output" variability="discrete" initial="exact" start="false"/>
    <Float64 name="wheel_load" valueReference="13" description="normal force of the wheel on the ground" causality="output" variability="continuous" initial="exact" unit="N" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="z" valueReference="14" description="body centre height above the ground" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="orientation" valueReference="15" description="body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel_angle" valueReference="16" description="rotation of the wheel relative to the body about its axle, positive rolling forward as built (a reversed wheel turns backwards for a positive command)" causality="output" variability="continuous" initial="exact" unit="deg" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="physics_step" valueReference="17" description="internal physics step; h must be a whole multiple" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="0.1" start="0.01"/>
    <Float64 name="mu" valueReference="18" description="wheel-ground friction coefficient (tangential force cap mu*N per axis)" causality="parameter" variability="fixed" initial="exact" min="0.0" max="100.0" start="2.4"/>
    <Float64 name="slip" valueReference="19" description="force-dependent slip of the tyres (m/s per N)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="10.0" start="0.01"/>
    <Float64 name="motor_torque" valueReference="20" description="wheel servo torque limit" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="10000.0" start="3.0"/>
    <Float64 name="max_wheel_speed" valueReference="21" description="wheel angular velocity at command 1 and sensor scale" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.001" max="1000.0" start="15.0"/>
    <Float64 name="motor_factor" valueReference="22" description="gain of the wheel velocity servos (rapier motor factor)" causality="parameter" variability="fixed" initial="exact" min="1e-6" max="1000000.0" start="10000.0"/>
    <Float64 name="contact_frequency" valueReference="23" description="natural frequency of contacts with fixed bodies (softness)" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.001" max="10000.0" start="10.0"/>
    <Float64 name="contact_damping_ratio" valueReference="24" description="damping ratio of contacts with fixed bodies" causality="parameter" variability="fixed" initial="exact" min="0.0" max="1000.0" start="10.0"/>
    <Int32 name="solver_substeps" valueReference="25" description="rapier solver substeps per physics step" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="4"/>
    <Int32 name="pgs_iterations" valueReference="26" description="rapier internal PGS iterations per substep" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="2"/>
    <Float64 name="arena_size" valueReference="27" description="inner side of the square arena (larger than goal_square and at least 4 obstacle_size; the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact" min="2.0" max="1000.0" start="32.0"/>
    <Float64 name="goal_square" valueReference="28" description="side of the centred square whose corners are the goals (smaller than arena_size; the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact" min="0.1" max="1000.0" start="16.0"/>
    <Float64 name="goal_radius" valueReference="29" description="a goal is reached within this distance of the body centre" causality="parameter" variability="fixed" initial="exact" min="0.001" max="1000.0" start="1.0"/>
    <Float64 name="goal_timeout" valueReference="30" description="switch to the next goal after this time without reaching it (0 = never)" causality="parameter" variability="tunable" initial="exact" unit="s" min="0.0" max="1000000000.0" start="0.0"/>
    <Boolean name="obstacles" valueReference="31" description="boxes at the midpoints of the goal square&apos;s sides" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Float64 name="obstacle_size" valueReference="32" description="side of the square obstacle boxes (height 1; at most arena_size / 4, and the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact" min="0.01" max="1000.0" start="2.0"/>
    <Float64 name="obstacle_offset" valueReference="33" description="shift of the obstacle boxes from the midpoints of the goal square&apos;s sides towards the arena centre (0 = on the straight paths, negative towards the walls); the boxes must fit: |goal_square / 2 - obstacle_offset| + obstacle_size / 2 &lt; arena_size / 2" causality="parameter" variability="fixed" initial="exact" min="-1000.0" max="1000.0" start="0.0"/>
    <Int32 name="defect_wheel" valueReference="34" description="defective wheel 1..4 (0 = none)" causality="parameter" variability="tunable" initial="exact" min="0" max="4" start="0"/>
    <String name="defect_mode" valueReference="35" description="how the defective wheel is broken (reversed_wheel: actuator and sensor reversed; motor_only: the command only): one of reversed_wheel, motor_only" causality="parameter" variability="tunable" initial="exact">
      <Start value="reversed_wheel"/>
    </String>
    <Float64 name="noise" valueReference="36" description="amplitude of the colored sensor noise" causality="parameter" variability="tunable" initial="exact" min="0.0" max="10.0" start="0.05"/>
    <Int32 name="seed" valueReference="37" description="seed of the sensor noise" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="start_x" valueReference="38" description="start position x" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="start_y" valueReference="39" description="start position y" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="start_heading" valueReference="40" description="start heading, counter-clockwise from +x" causality="parameter" variability="fixed" initial="exact" unit="deg" start="0.0"/>
    <Int32 name="wheels" valueReference="41" description="number of wheels (FL, FR, RL, RR; defect_wheel counts from 1)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="goal_x" valueReference="42" description="goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise from +x, +y)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="goal_y" valueReference="43" description="goal centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="obstacle_x" valueReference="44" description="obstacle box centre x (box i between goals i and i+1; present while obstacles is true)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="obstacle_y" valueReference="45" description="obstacle box centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="obstacle_size_x" valueReference="46" description="obstacle box side along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="obstacle_size_y" valueReference="47" description="obstacle box side along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="body_length" valueReference="48" description="length of the robot&apos;s body (a capsule along its heading), end to end" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="body_width" valueReference="49" description="width of the robot&apos;s body" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="body_height" valueReference="50" description="height of the robot&apos;s body (its centre is at z)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_radius" valueReference="51" description="radius of the (spherical) wheels" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_x" valueReference="52" description="wheel centre along the heading from the body centre (FL, FR, RL, RR)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel_y" valueReference="53" description="wheel centre to the robot&apos;s left of the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel_z" valueReference="54" description="wheel centre above the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Dimension start="4"/>
    </Float64>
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
    <InitialUnknown valueReference="3" dependencies="28 38 39 40"/>
    <InitialUnknown valueReference="4" dependencies="38"/>
    <InitialUnknown valueReference="5" dependencies="39"/>
    <InitialUnknown valueReference="6" dependencies="40"/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies="40"/>
    <InitialUnknown valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="42" dependencies="28"/>
    <InitialUnknown valueReference="43" dependencies="28"/>
    <InitialUnknown valueReference="44" dependencies="28 33"/>
    <InitialUnknown valueReference="45" dependencies="28 33"/>
    <InitialUnknown valueReference="46" dependencies="32"/>
    <InitialUnknown valueReference="47" dependencies="32"/>
    <InitialUnknown valueReference="48" dependencies=""/>
    <InitialUnknown valueReference="49" dependencies=""/>
    <InitialUnknown valueReference="50" dependencies=""/>
    <InitialUnknown valueReference="51" dependencies=""/>
    <InitialUnknown valueReference="52" dependencies=""/>
    <InitialUnknown valueReference="53" dependencies=""/>
    <InitialUnknown valueReference="54" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
