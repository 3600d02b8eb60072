<?xml version="1.0"?>
<!-- BAD: zero joint axis: joint "shoulder" axis xyz="0 0 0". -->
<robot name="bad">
  <link name="world"></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="world"/><child link="arm"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
</robot>
