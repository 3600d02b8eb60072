<?xml version="1.0"?>
<!-- BAD: floating joint "free" leaves link "stand", not the root link "world" (a free joint connects the world to the base). -->
<robot name="bad">
  <link name="world"></link>
  <link name="stand"></link>
  <link name="body"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="mount" type="fixed"><parent link="world"/><child link="stand"/></joint>
  <joint name="free" type="floating"><parent link="stand"/><child link="body"/><origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
</robot>
