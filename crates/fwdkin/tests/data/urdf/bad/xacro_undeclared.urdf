<?xml version="1.0"?>
<robot name="x">
  <xacro:include filename="arm.xacro"/>
  <link name="a"/>
</robot>
