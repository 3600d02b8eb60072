<?xml version="1.0"?>
<!--
  Made up for tests/approximations.rs: a planar chain about parallel z axes whose joints j2 and j3 mimic j1
  with multipliers 0.1 and 0.2, so the trigonometric identities form the angle (0.1 + 0.2) q1, which is
  0.30000000000000004 q1 in f64 and is moved onto the angle grid (0.3 q1); and an origin that writes the
  rounding residue of sin(pi) (-1.2246e-17 m, as exporters do) where 0 is meant, which the calculating graph
  takes as 0. One DOF (j1).
-->
<robot name="mimic_grid">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0.4 -1.2246e-17 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
    <mimic joint="j1" multiplier="0.1" offset="0"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.006" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/>
    <mimic joint="j1" multiplier="0.2" offset="0"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/>
    </inertial>
  </link>
</robot>
