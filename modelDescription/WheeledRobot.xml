<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WheeledRobot" guid="{5f28507f-326c-5915-804f-153717d7aec0}" description="LpzRobots&apos; Nimm4 four-wheeled robot in a 32 x 32 walled arena with four goals (rapier3d)" generationTool="gos-fmi 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="WheeledRobot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="0.1"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="motor[1]" valueReference="0" description="wheel command in [-1, 1] (saturated); FL, FR, RL, RR" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="motor[2]" valueReference="1" description="wheel command in [-1, 1] (saturated); FL, FR, RL, RR" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="motor[3]" valueReference="2" description="wheel command in [-1, 1] (saturated); FL, FR, RL, RR" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="motor[4]" valueReference="3" description="wheel command in [-1, 1] (saturated); FL, FR, RL, RR" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="wheel_velocity[1]" valueReference="4" description="wheel angular velocity relative to the body / max_wheel_speed, plus colored noise" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="wheel_velocity[2]" valueReference="5" description="wheel angular velocity relative to the body / max_wheel_speed, plus colored noise" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="wheel_velocity[3]" valueReference="6" description="wheel angular velocity relative to the body / max_wheel_speed, plus colored noise" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="wheel_velocity[4]" valueReference="7" description="wheel angular velocity relative to the body / max_wheel_speed, plus colored noise" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="goal_angle" valueReference="8" description="angle from the forward direction to the active goal, positive = goal on the right" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="x" valueReference="9" description="body centre x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="y" valueReference="10" description="body centre y (x, y, up right-handed)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="heading" valueReference="11" description="forward direction, counter-clockwise from +x" causality="output" variability="continuous" initial="calculated">
      <Real unit="deg"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="speed" valueReference="12" description="planar speed of the body centre" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="forward_speed" valueReference="13" description="planar velocity along the heading (negative when reversing)" causality="output" variability="continuous" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="yaw_rate" valueReference="14" description="rate of heading, positive = turning left" causality="output" variability="continuous" initial="exact">
      <Real unit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="goal_index" valueReference="0" description="active goal 0..3" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="goals_reached" valueReference="1" description="goals reached in order (cumulative)" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="collision" valueReference="0" description="the body or a wheel touched a wall or obstacle during the last step" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="wheel_load[1]" valueReference="15" description="normal force of the wheel on the ground" causality="output" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="wheel_load[2]" valueReference="16" description="normal force of the wheel on the ground" causality="output" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="wheel_load[3]" valueReference="17" description="normal force of the wheel on the ground" causality="output" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="wheel_load[4]" valueReference="18" description="normal force of the wheel on the ground" causality="output" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="z" valueReference="19" description="body centre height above the ground" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="orientation[1]" valueReference="20" description="body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="orientation[2]" valueReference="21" description="body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="orientation[3]" valueReference="22" description="body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="orientation[4]" valueReference="23" description="body orientation as a unit quaternion (w, x, y, z) in the frame (x, y, up)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="wheel_angle[1]" valueReference="24" description="rotation of the wheel relative to the body about its axle, positive rolling forward as built (a reversed wheel turns backwards for a positive command)" causality="output" variability="continuous" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="wheel_angle[2]" valueReference="25" description="rotation of the wheel relative to the body about its axle, positive rolling forward as built (a reversed wheel turns backwards for a positive command)" causality="output" variability="continuous" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="wheel_angle[3]" valueReference="26" description="rotation of the wheel relative to the body about its axle, positive rolling forward as built (a reversed wheel turns backwards for a positive command)" causality="output" variability="continuous" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="wheel_angle[4]" valueReference="27" description="rotation of the wheel relative to the body about its axle, positive rolling forward as built (a reversed wheel turns backwards for a positive command)" causality="output" variability="continuous" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="physics_step" valueReference="28" description="internal physics step; h must be a whole multiple" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="mu" valueReference="29" description="wheel-ground friction coefficient (tangential force cap mu*N per axis)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="100.0" start="2.4"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="slip" valueReference="30" description="force-dependent slip of the tyres (m/s per N)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="10.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="motor_torque" valueReference="31" description="wheel servo torque limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="max_wheel_speed" valueReference="32" description="wheel angular velocity at command 1 and sensor scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="1000.0" start="15.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="motor_factor" valueReference="33" description="gain of the wheel velocity servos (rapier motor factor)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-6" max="1000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="contact_frequency" valueReference="34" description="natural frequency of contacts with fixed bodies (softness)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="contact_damping_ratio" valueReference="35" description="damping ratio of contacts with fixed bodies" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="solver_substeps" valueReference="2" description="rapier solver substeps per physics step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="pgs_iterations" valueReference="3" description="rapier internal PGS iterations per substep" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="2"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="arena_size" valueReference="36" description="inner side of the square arena (larger than goal_square and at least 4 obstacle_size; the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact">
      <Real min="2.0" max="1000.0" start="32.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="goal_square" valueReference="37" description="side of the centred square whose corners are the goals (smaller than arena_size; the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="1000.0" start="16.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="goal_radius" valueReference="38" description="a goal is reached within this distance of the body centre" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="goal_timeout" valueReference="39" description="switch to the next goal after this time without reaching it (0 = never)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="obstacles" valueReference="1" description="boxes at the midpoints of the goal square&apos;s sides" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="obstacle_size" valueReference="40" description="side of the square obstacle boxes (height 1; at most arena_size / 4, and the obstacles must fit, see obstacle_offset)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.01" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="obstacle_offset" valueReference="41" description="shift of the obstacle boxes from the midpoints of the goal square&apos;s sides towards the arena centre (0 = on the straight paths, negative towards the walls); the boxes must fit: |goal_square / 2 - obstacle_offset| + obstacle_size / 2 &lt; arena_size / 2" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="defect_wheel" valueReference="4" description="defective wheel 1..4 (0 = none)" causality="parameter" variability="tunable" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="defect_mode" valueReference="0" description="how the defective wheel is broken (reversed_wheel: actuator and sensor reversed; motor_only: the command only): one of reversed_wheel, motor_only" causality="parameter" variability="tunable" initial="exact">
      <String start="reversed_wheel"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="noise" valueReference="42" description="amplitude of the colored sensor noise" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="seed" valueReference="5" description="seed of the sensor noise" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="start_x" valueReference="43" description="start position x" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="start_y" valueReference="44" description="start position y" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="start_heading" valueReference="45" description="start heading, counter-clockwise from +x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wheels" valueReference="6" description="number of wheels (FL, FR, RL, RR; defect_wheel counts from 1)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="goal_x[1]" valueReference="46" description="goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise from +x, +y)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="goal_x[2]" valueReference="47" description="goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise from +x, +y)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="goal_x[3]" valueReference="48" description="goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise from +x, +y)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="goal_x[4]" valueReference="49" description="goal centre x (goal i = goal_index i-1: corners of the goal square, counter-clockwise from +x, +y)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="goal_y[1]" valueReference="50" description="goal centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="goal_y[2]" valueReference="51" description="goal centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="goal_y[3]" valueReference="52" description="goal centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="goal_y[4]" valueReference="53" description="goal centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="obstacle_x[1]" valueReference="54" description="obstacle box centre x (box i between goals i and i+1; present while obstacles is true)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="obstacle_x[2]" valueReference="55" description="obstacle box centre x (box i between goals i and i+1; present while obstacles is true)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="obstacle_x[3]" valueReference="56" description="obstacle box centre x (box i between goals i and i+1; present while obstacles is true)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="obstacle_x[4]" valueReference="57" description="obstacle box centre x (box i between goals i and i+1; present while obstacles is true)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="obstacle_y[1]" valueReference="58" description="obstacle box centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="obstacle_y[2]" valueReference="59" description="obstacle box centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="obstacle_y[3]" valueReference="60" description="obstacle box centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="obstacle_y[4]" valueReference="61" description="obstacle box centre y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="obstacle_size_x[1]" valueReference="62" description="obstacle box side along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="obstacle_size_x[2]" valueReference="63" description="obstacle box side along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="obstacle_size_x[3]" valueReference="64" description="obstacle box side along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="obstacle_size_x[4]" valueReference="65" description="obstacle box side along x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="obstacle_size_y[1]" valueReference="66" description="obstacle box side along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="obstacle_size_y[2]" valueReference="67" description="obstacle box side along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="obstacle_size_y[3]" valueReference="68" description="obstacle box side along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="obstacle_size_y[4]" valueReference="69" description="obstacle box side along y" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="body_length" valueReference="70" description="length of the robot&apos;s body (a capsule along its heading), end to end" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="body_width" valueReference="71" description="width of the robot&apos;s body" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="body_height" valueReference="72" description="height of the robot&apos;s body (its centre is at z)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="wheel_radius" valueReference="73" description="radius of the (spherical) wheels" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="wheel_x[1]" valueReference="74" description="wheel centre along the heading from the body centre (FL, FR, RL, RR)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="wheel_x[2]" valueReference="75" description="wheel centre along the heading from the body centre (FL, FR, RL, RR)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="wheel_x[3]" valueReference="76" description="wheel centre along the heading from the body centre (FL, FR, RL, RR)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="wheel_x[4]" valueReference="77" description="wheel centre along the heading from the body centre (FL, FR, RL, RR)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="wheel_y[1]" valueReference="78" description="wheel centre to the robot&apos;s left of the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="wheel_y[2]" valueReference="79" description="wheel centre to the robot&apos;s left of the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="wheel_y[3]" valueReference="80" description="wheel centre to the robot&apos;s left of the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="wheel_y[4]" valueReference="81" description="wheel centre to the robot&apos;s left of the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="wheel_z[1]" valueReference="82" description="wheel centre above the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="wheel_z[2]" valueReference="83" description="wheel centre above the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wheel_z[3]" valueReference="84" description="wheel centre above the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wheel_z[4]" valueReference="85" description="wheel centre above the body centre" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="43 53 54 55"/>
      <Unknown index="10" dependencies="53"/>
      <Unknown index="11" dependencies="54"/>
      <Unknown index="12" dependencies="55"/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies="55"/>
      <Unknown index="25" dependencies="55"/>
      <Unknown index="26" dependencies="55"/>
      <Unknown index="27" dependencies="55"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies="43"/>
      <Unknown index="58" dependencies="43"/>
      <Unknown index="59" dependencies="43"/>
      <Unknown index="60" dependencies="43"/>
      <Unknown index="61" dependencies="43"/>
      <Unknown index="62" dependencies="43"/>
      <Unknown index="63" dependencies="43"/>
      <Unknown index="64" dependencies="43"/>
      <Unknown index="65" dependencies="43 48"/>
      <Unknown index="66" dependencies="43 48"/>
      <Unknown index="67" dependencies="43 48"/>
      <Unknown index="68" dependencies="43 48"/>
      <Unknown index="69" dependencies="43 48"/>
      <Unknown index="70" dependencies="43 48"/>
      <Unknown index="71" dependencies="43 48"/>
      <Unknown index="72" dependencies="43 48"/>
      <Unknown index="73" dependencies="47"/>
      <Unknown index="74" dependencies="47"/>
      <Unknown index="75" dependencies="47"/>
      <Unknown index="76" dependencies="47"/>
      <Unknown index="77" dependencies="47"/>
      <Unknown index="78" dependencies="47"/>
      <Unknown index="79" dependencies="47"/>
      <Unknown index="80" dependencies="47"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
