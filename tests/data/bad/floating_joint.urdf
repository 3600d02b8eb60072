<?xml version="1.0"?>
<!-- BAD: unsupported joint type: joint "free" is type="floating" (only revolute, continuous, prismatic, fixed are supported). -->
<robot name="bad">
  <link name="world"></link>
  <link name="body"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/><origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
</robot>
