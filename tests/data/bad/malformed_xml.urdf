<?xml version="1.0"?>
<!-- BAD: malformed XML: the <link name="arm"> element (line 5) is never closed; parsers report the mismatch at `</robot>`, line 8. -->
<robot name="bad">
  <link name="world"></link>
  <link name="arm">
    <inertial><mass value="1"/></inertial>
  <joint name="shoulder" type="revolute"><parent link="world"/><child link="arm"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
</robot>
