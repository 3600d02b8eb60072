<?xml version="1.0"?>
<!-- BAD: moving subtree without mass: joint "wrist" moves links "hand" and "finger", none of which has an inertial (mass) - its row of M would be zero (singular M). -->
<robot name="bad">
  <link name="world"></link>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="hand"></link>
  <link name="finger"></link>
  <joint name="shoulder" type="revolute"><parent link="world"/><child link="arm"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="wrist" type="revolute"><parent link="arm"/><child link="hand"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <joint name="finger_fix" type="fixed"><parent link="hand"/><child link="finger"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
