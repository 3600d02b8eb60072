<?xml version="1.0"?>
<!-- Spatial closed chain: two 3-revolute arms (yaw about z, then shoulder and elbow about y) standing on the
     base 0.30 m apart, arm B's yaw axis tilted 0.2 rad about x; their tips are joined by a ball joint (the
     spherical loop joint "ball"). 6 tree DOF, 3 constraint rows, 3 DOF; driven: a_yaw, a_shoulder, b_yaw.
     Upper arms and forearms 0.30 m. Part of symdyn's tests (MIT OR Apache-2.0). -->
<robot name="spatial">
  <link name="base">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.06"/>
    </inertial>
  </link>

  <!-- arm A -->
  <link name="a_turret">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00017"/>
    </inertial>
  </link>
  <link name="a_upper">
    <inertial>
      <origin xyz="0.15 0.005 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="9e-05" ixy="2e-06" ixz="0" iyy="0.0046" iyz="0" izz="0.0046"/>
    </inertial>
  </link>
  <link name="a_fore">
    <inertial>
      <origin xyz="0.14 0 0.004" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="5.3e-05" ixy="0" ixz="0" iyy="0.0038" iyz="1e-06" izz="0.0038"/>
    </inertial>
  </link>

  <!-- arm B -->
  <link name="b_turret">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00017"/>
    </inertial>
  </link>
  <link name="b_upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="9e-05" ixy="0" ixz="0" iyy="0.0046" iyz="0" izz="0.0046"/>
    </inertial>
  </link>
  <link name="b_fore">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0.3 0 0"/>
      <mass value="0.55"/>
      <inertia ixx="6e-05" ixy="0" ixz="0" iyy="0.00414" iyz="0" izz="0.00417"/>
    </inertial>
  </link>

  <joint name="a_yaw" type="revolute">
    <parent link="base"/>
    <child link="a_turret"/>
    <origin xyz="0 -0.15 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>
  <joint name="a_shoulder" type="revolute">
    <parent link="a_turret"/>
    <child link="a_upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>
  <joint name="a_elbow" type="revolute">
    <parent link="a_upper"/>
    <child link="a_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>

  <joint name="b_yaw" type="revolute">
    <parent link="base"/>
    <child link="b_turret"/>
    <origin xyz="0 0.15 0" rpy="0.2 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>
  <joint name="b_shoulder" type="revolute">
    <parent link="b_turret"/>
    <child link="b_upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>
  <joint name="b_elbow" type="revolute">
    <parent link="b_upper"/>
    <child link="b_fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="5"/>
  </joint>

  <!-- loop closure: a ball joint between the two tips (the anchor rpy does not matter for a spherical loop) -->
  <loop_joint name="ball" type="spherical">
    <link1 link="a_fore" xyz="0.3 0 0" rpy="0.1 0.2 0.3"/>
    <link2 link="b_fore" xyz="0.3 0 0" rpy="0 0 0"/>
  </loop_joint>

  <transmission name="a_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="a_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="a_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="a_shoulder_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="a_shoulder">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="a_shoulder_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
  <transmission name="b_yaw_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="b_yaw">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="b_yaw_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
