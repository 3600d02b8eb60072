<?xml version="1.0"?>
<!-- Offset slider-crank on an inclined slide, in the x-z plane, revolute joints about +y, gravity -z.
     Spanning tree: base -> crank -> rod, and base -> slider (prismatic along the slide, inclined 0.2 rad
     upwards, its line 0.02 m above the crank pivot); the loop joint "close" is the wrist pin between the
     rod's end and the slider. 3 tree DOF, 1 driven (crank). Crank 0.08 m, rod 0.25 m: the crank turns fully.
     Part of symdyn's tests (MIT OR Apache-2.0). -->
<robot name="slider_crank">
  <link name="base">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>

  <link name="crank">
    <inertial>
      <!-- a counterweighted crank: centre of mass behind the pivot -->
      <origin xyz="-0.01 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="9e-05" ixy="0" ixz="0" iyy="0.00037" iyz="0" izz="0.00037"/>
    </inertial>
  </link>

  <link name="rod">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="2.1e-05" ixy="1e-06" ixz="0" iyy="0.0021" iyz="0" izz="0.0021"/>
    </inertial>
  </link>

  <link name="slider">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00022" ixy="0" ixz="0" iyy="0.00035" iyz="0" izz="0.00035"/>
    </inertial>
  </link>

  <joint name="crank" type="revolute">
    <parent link="base"/>
    <child link="crank"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="20"/>
  </joint>

  <joint name="rod" type="revolute">
    <parent link="crank"/>
    <child link="rod"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="20"/>
  </joint>

  <joint name="slider" type="prismatic">
    <parent link="base"/>
    <child link="slider"/>
    <origin xyz="0 0 0.02" rpy="0 -0.2 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.05" upper="0.45" effort="100" velocity="5"/>
  </joint>

  <!-- loop closure: the wrist pin (ignored by URDF tools that see only the tree) -->
  <loop_joint name="close" type="revolute">
    <link1 link="rod" xyz="0.25 0 0" rpy="0 0 0"/>
    <link2 link="slider" xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </loop_joint>

  <transmission name="crank_transmission">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="crank">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="crank_motor">
      <mechanicalReduction>1</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
