<?xml version="1.0"?>
<!-- BAD: the robot has no links at all. -->
<robot name="bad">
</robot>
