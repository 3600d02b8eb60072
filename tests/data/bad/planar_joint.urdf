<?xml version="1.0"?>
<!-- BAD: unsupported joint type: joint "slide" is type="planar". -->
<robot name="bad">
  <link name="world"></link>
  <link name="puck"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="slide" type="planar"><parent link="world"/><child link="puck"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
