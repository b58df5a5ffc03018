<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="PandaEnvironment"
  guid="{0dd9ca77-7004-8f32-873b-9a105007f8d3}"
  description="Franka Emika Panda (Gaz et al. 2019 dynamics and friction, Franka Hand) or a point mass, against a variable-stiffness surface with a force sensor"
  author="hybrid-fmi contributors"
  version="0.1.0"
  generationTool="fmi2-slave 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="PandaEnvironment"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="PlantMode" description="what moves against the surface">
      <Enumeration>
        <Item name="panda" value="1" description="the 7-DoF Panda driven by joint torques tau"/>
        <Item name="point_mass" value="2" description="a gravity-compensated point mass along z driven by F_ctrl[3]"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ProfileAxis" description="abscissa of the stiffness profile">
      <Enumeration>
        <Item name="time" value="1" description="s = t, the simulation time [s]"/>
        <Item name="x" value="2" description="s = x - x0, the TCP&apos;s x position relative to its initial one [m]"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="debug: every FMI call with its arguments"/>
    <Category name="logAll" description="all of the above"/>
  </LogCategories>

  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.001"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="tau[1]" valueReference="1" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="tau[2]" valueReference="2" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="tau[3]" valueReference="3" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="tau[4]" valueReference="4" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="tau[5]" valueReference="5" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="tau[6]" valueReference="6" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="tau[7]" valueReference="7" description="joint torque command (robot.mode = panda); the plant adds g(q) when add_gravity" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="F_ctrl[1]" valueReference="11" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="F_ctrl[2]" valueReference="12" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="F_ctrl[3]" valueReference="13" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="F_ctrl[4]" valueReference="14" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="F_ctrl[5]" valueReference="15" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="F_ctrl[6]" valueReference="16" description="force on the point mass, only F_ctrl[3] acts (robot.mode = point_mass)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="q[1]" valueReference="101" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="q[2]" valueReference="102" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="q[3]" valueReference="103" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="q[4]" valueReference="104" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="q[5]" valueReference="105" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="q[6]" valueReference="106" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="q[7]" valueReference="107" description="joint positions" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="dq[1]" valueReference="111" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="dq[2]" valueReference="112" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="dq[3]" valueReference="113" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="dq[4]" valueReference="114" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="dq[5]" valueReference="115" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="dq[6]" valueReference="116" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="dq[7]" valueReference="117" description="joint velocities" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="x[1]" valueReference="121" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="x[2]" valueReference="122" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="x[3]" valueReference="123" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="x[4]" valueReference="124" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="x[5]" valueReference="125" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="x[6]" valueReference="126" description="TCP pose [x, y, z, roll, pitch, yaw], base frame, R = Rz(yaw) Ry(pitch) Rx(roll)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="dx[1]" valueReference="131" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="dx[2]" valueReference="132" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="dx[3]" valueReference="133" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="dx[4]" valueReference="134" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="dx[5]" valueReference="135" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="dx[6]" valueReference="136" description="TCP twist [vx, vy, vz, wx, wy, wz], base frame" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="Mx[1]" valueReference="141" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="Mx[2]" valueReference="142" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="Mx[3]" valueReference="143" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="Mx[4]" valueReference="144" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="Mx[5]" valueReference="145" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="Mx[6]" valueReference="146" description="diagonal of the dynamically consistent Cartesian inertia (J M^-1 J^T)^-1 at the TCP; the mass in point_mass mode" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="F_ext[1]" valueReference="151" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="F_ext[2]" valueReference="152" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="F_ext[3]" valueReference="153" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="F_ext[4]" valueReference="154" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="F_ext[5]" valueReference="155" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="F_ext[6]" valueReference="156" description="contact wrench the environment exerts on the robot at the TCP, base frame, as measured by the sensor" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="K_env[1]" valueReference="161" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="K_env[2]" valueReference="162" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="K_env[3]" valueReference="163" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N/m"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="K_env[4]" valueReference="164" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="K_env[5]" valueReference="165" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="K_env[6]" valueReference="166" description="true environment stiffness per DoF: the profile along z while in contact, 0 in free space and along the other DoFs" causality="output" variability="continuous">
      <Real unit="N.m/rad"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="contact" valueReference="171" description="the TCP touches the surface and the surface pushes" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="penetration" valueReference="172" description="depth of the TCP below the surface (0 when free)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="robot.mode" valueReference="201" description="panda: the 7-DoF arm; point_mass: the 1-DoF tuning study of the paper (section 3.2.1)" causality="parameter" variability="fixed">
      <Enumeration declaredType="PlantMode" start="1"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="mass" valueReference="202" description="point mass (robot.mode = point_mass)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-9" start="1.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="q_init[1]" valueReference="211" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="q_init[2]" valueReference="212" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-0.7853981633974483"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="q_init[3]" valueReference="213" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="q_init[4]" valueReference="214" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="-2.356194490192345"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="q_init[5]" valueReference="215" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="q_init[6]" valueReference="216" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="1.5707963267948966"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="q_init[7]" valueReference="217" description="initial joint positions, at rest (default: the Franka ready pose)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="hand" valueReference="221" description="Franka Hand mounted: its load and its TCP 0.1034 m beyond the flange" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="add_gravity" valueReference="222" description="the plant adds g(q) of the communication point to tau, like a real Franka" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="friction" valueReference="223" description="joint friction of Gaz et al. 2019 on" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="env.offset" valueReference="231" description="surface height relative to the initial TCP height (negative: below)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.05"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="env.D" valueReference="232" description="contact damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="env.mu" valueReference="233" description="Coulomb friction coefficient in the plane" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="env.axis" valueReference="234" description="abscissa of the piecewise-linear stiffness profile" causality="parameter" variability="fixed">
      <Enumeration declaredType="ProfileAxis" start="1"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="env.points" valueReference="235" description="breakpoints of the stiffness profile in use" causality="parameter" variability="fixed">
      <Integer min="1" max="16" start="1"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="env.s[1]" valueReference="241" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="env.s[2]" valueReference="242" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="env.s[3]" valueReference="243" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="env.s[4]" valueReference="244" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="env.s[5]" valueReference="245" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="env.s[6]" valueReference="246" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="env.s[7]" valueReference="247" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="env.s[8]" valueReference="248" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="env.s[9]" valueReference="249" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="env.s[10]" valueReference="250" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="env.s[11]" valueReference="251" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="env.s[12]" valueReference="252" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="env.s[13]" valueReference="253" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="env.s[14]" valueReference="254" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="env.s[15]" valueReference="255" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="env.s[16]" valueReference="256" description="profile abscissas, non-decreasing (two equal make a step) [s or m]" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="env.K[1]" valueReference="261" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="1000.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="env.K[2]" valueReference="262" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="env.K[3]" valueReference="263" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="env.K[4]" valueReference="264" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="env.K[5]" valueReference="265" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="env.K[6]" valueReference="266" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="env.K[7]" valueReference="267" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="env.K[8]" valueReference="268" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="env.K[9]" valueReference="269" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="env.K[10]" valueReference="270" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="env.K[11]" valueReference="271" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="env.K[12]" valueReference="272" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="env.K[13]" valueReference="273" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="env.K[14]" valueReference="274" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="env.K[15]" valueReference="275" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="env.K[16]" valueReference="276" description="profile stiffnesses" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="env.K_always" valueReference="236" description="K_env reports the profile&apos;s stiffness also in free space (the paper&apos;s Fig. 16b), not only in contact" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="sensor.noise" valueReference="281" description="standard deviation of the sensor&apos;s white noise on each axis (0 = off)" causality="parameter" variability="fixed">
      <Real unit="N" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="sensor.seed" valueReference="282" description="seed of the sensor noise" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="sensor.cutoff" valueReference="283" description="cut-off of the sensor&apos;s first-order low-pass (0 = off)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="solver.substeps" valueReference="291" description="integration sub-steps per communication step (explicit midpoint rule, two model evaluations each)" causality="parameter" variability="fixed">
      <Integer min="1" max="10000" start="1"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="robot.mode_code" valueReference="10201" description="`robot.mode` as an Integer, for engines that ignore Enumerations: 1 = panda, 2 = point_mass" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="env.axis_code" valueReference="10234" description="`env.axis` as an Integer, for engines that ignore Enumerations: 1 = time, 2 = x" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
