<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm_link" params="name">
    <link name="${name}"/>
  </xacro:macro>
  <xacro:macro name="arm" params="parent">
    <xacro:arm_link name="upper"/>
    <joint name="shoulder" type="revolute">
      <parent link="${parent}"/>
      <child link="upper"/>
      <axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
    <xacro:arm_lnk name="fore"/>
  </xacro:macro>
</robot>
