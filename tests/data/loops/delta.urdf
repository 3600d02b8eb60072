<?xml version="1.0"?>
<!-- Delta-like 3-RRS parallel mechanism, hanging from the base (gravity -z). Three legs 120 degrees apart
     around z, each a shoulder (driven) and an elbow, both about the leg's tangential axis (local y):
     upper arms 0.20 m from shoulders on a 0.20 m radius, forearms 0.45 m. Leg 1 carries the platform
     through a 3-revolute wrist (y, x, z at the forearm's end: a ball joint as a tree) and a fixed mount;
     legs 2 and 3 are closed by ball joints on the platform (0.10 m radius): leg 2 by a loop_joint, leg 3 by
     Drake's drake:ball_constraint. 9 tree DOF, 6 constraint rows, 3 DOF; driven: the three shoulders.
     Part of symdyn's tests (MIT OR Apache-2.0). -->
<robot name="delta" xmlns:drake="http://drake.mit.edu">
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.08"/>
    </inertial>
  </link>

  <!-- leg 1 -->
  <link name="upper_1">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0014"/>
    </inertial>
  </link>
  <link name="fore_1">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0051"/>
    </inertial>
  </link>
  <!-- leg 2 -->
  <link name="upper_2">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0014"/>
    </inertial>
  </link>
  <link name="fore_2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0051"/>
    </inertial>
  </link>
  <!-- leg 3 -->
  <link name="upper_3">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="0.0014" iyz="0" izz="0.0014"/>
    </inertial>
  </link>
  <link name="fore_3">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2e-05" ixy="0" ixz="0" iyy="0.0051" iyz="0" izz="0.0051"/>
    </inertial>
  </link>
  <!-- leg 1's wrist (a ball joint as three revolutes) and the platform -->
  <link name="wrist_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <link name="wrist_b">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <link name="wrist_c">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="2e-06" ixy="0" ixz="0" iyy="2e-06" iyz="0" izz="2e-06"/>
    </inertial>
  </link>
  <!-- the platform frame's origin is leg 1's ball centre; its centre is 0.10 m along -x -->
  <link name="platform">
    <inertial>
      <origin xyz="-0.1 0 -0.01" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0026" ixy="0" ixz="0" iyy="0.0026" iyz="0" izz="0.0052"/>
    </inertial>
  </link>

  <joint name="shoulder_1" type="revolute">
    <parent link="base"/>
    <child link="upper_1"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="50" velocity="10"/>
  </joint>
  <joint name="elbow_1" type="revolute">
    <parent link="upper_1"/>
    <child link="fore_1"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="3.1" effort="50" velocity="10"/>
  </joint>
  <joint name="shoulder_2" type="revolute">
    <parent link="base"/>
    <child link="upper_2"/>
    <origin xyz="-0.1 0.17320508075688773 0" rpy="0 0 2.0943951023931953"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="50" velocity="10"/>
  </joint>
  <joint name="elbow_2" type="revolute">
    <parent link="upper_2"/>
    <child link="fore_2"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="3.1" effort="50" velocity="10"/>
  </joint>
  <joint name="shoulder_3" type="revolute">
    <parent link="base"/>
    <child link="upper_3"/>
    <origin xyz="-0.1 -0.17320508075688773 0" rpy="0 0 -2.0943951023931953"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="1.6" effort="50" velocity="10"/>
  </joint>
  <joint name="elbow_3" type="revolute">
    <parent link="upper_3"/>
    <child link="fore_3"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="3.1" effort="50" velocity="10"/>
  </joint>
  <joint name="wrist_y" type="revolute">
    <parent link="fore_1"/>
    <child link="wrist_a"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10" velocity="10"/>
  </joint>
  <joint name="wrist_x" type="revolute">
    <parent link="wrist_a"/>
    <child link="wrist_b"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="10"/>
  </joint>
  <joint name="wrist_z" type="revolute">
    <parent link="wrist_b"/>
    <child link="wrist_c"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10" velocity="10"/>
  </joint>
  <!-- the mount turns the platform level when leg 1's shoulder + elbow angle is 2.23 rad and the wrist is at 0 -->
  <joint name="platform_mount" type="fixed">
    <parent link="wrist_c"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 -2.23 0"/>
  </joint>

  <!-- loop closures (ignored by URDF tools that see only the tree): legs 2 and 3 meet the platform at
       (-0.15, +-0.08660254037844387, 0) in the platform frame, 0.10 m from its centre at 120 and 240 degrees -->
  <loop_joint name="leg_2" type="spherical">
    <link1 link="fore_2" xyz="0.45 0 0" rpy="0 0 0"/>
    <link2 link="platform" xyz="-0.15 0.08660254037844387 0" rpy="0 0 0"/>
  </loop_joint>
  <drake:ball_constraint>
    <drake:ball_constraint_body_A name="platform"/>
    <drake:ball_constraint_body_B name="fore_3"/>
    <drake:ball_constraint_p_AP value="-0.15 -0.08660254037844387 0"/>
    <drake:ball_constraint_p_BQ value="0.45 0 0"/>
  </drake:ball_constraint>

  <transmission name="shoulder_1_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_1">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_1_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="shoulder_2_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_2">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_2_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="shoulder_3_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_3">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="shoulder_3_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
