<?xml version="1.0"?>
<!-- Planar four-bar linkage (crank-rocker) in the x-z plane, every joint about +y, gravity -z.
     Spanning tree: base -> crank -> coupler (-> coupler_tip, fixed) and base -> rocker; the loop joint
     "close" joins the coupler's end (on coupler_tip) to the rocker's end. 3 tree DOF, 1 driven (crank).
     Ground 0.30 m, crank 0.10 m, coupler 0.35057 m (pivot to the anchor at (0.35, 0, -0.02) in the coupler
     frame), rocker 0.25 m: Grashof, the crank turns fully. Part of symdyn's tests (MIT OR Apache-2.0). -->
<robot name="fourbar">
  <link name="base">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016"/>
    </inertial>
  </link>

  <link name="crank">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="3.4e-05" ixy="0" ixz="0" iyy="0.00044" iyz="0" izz="0.00044"/>
    </inertial>
  </link>

  <link name="coupler">
    <inertial>
      <origin xyz="0.175 0 -0.005" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="5.4e-05" ixy="0" ixz="2e-05" iyy="0.0082" iyz="0" izz="0.0082"/>
    </inertial>
  </link>

  <!-- a pin block welded to the coupler's end (fixed joint: merged into the coupler body) -->
  <link name="coupler_tip">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4e-06" ixy="0" ixz="0" iyy="4e-06" iyz="0" izz="4e-06"/>
    </inertial>
  </link>

  <link name="rocker">
    <inertial>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="4.7e-05" ixy="0" ixz="0" iyy="0.0037" iyz="0" izz="0.0037"/>
    </inertial>
  </link>

  <joint name="crank" type="revolute">
    <parent link="base"/>
    <child link="crank"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="10"/>
  </joint>

  <joint name="coupler" type="revolute">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="10"/>
  </joint>

  <joint name="coupler_tip_weld" type="fixed">
    <parent link="coupler"/>
    <child link="coupler_tip"/>
    <origin xyz="0.35 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>

  <joint name="rocker" type="revolute">
    <parent link="base"/>
    <child link="rocker"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="20" velocity="10"/>
  </joint>

  <!-- loop closure (ignored by URDF tools that see only the tree). The link1 anchor (0.02, 0, 0) on
       coupler_tip is the point (0.35, 0, -0.02) of the coupler frame. -->
  <loop_joint name="close" type="revolute">
    <link1 link="coupler_tip" xyz="0.02 0 0" rpy="0 0 0"/>
    <link2 link="rocker" xyz="0.25 0 0" rpy="0 0 0"/>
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
