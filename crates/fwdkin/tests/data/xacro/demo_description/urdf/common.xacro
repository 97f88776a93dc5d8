<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="default_mass" value="${2 * half_mass}"/>
  <xacro:property name="half_mass" value="0.5"/>
  <xacro:macro name="inertial_box" params="mass:=${default_mass} x y z *origin">
    <inertial>
      <xacro:insert_block name="origin"/>
      <mass value="${mass}"/>
      <inertia ixx="${mass / 12.0 * (y*y + z*z)}" ixy="0" ixz="0"
               iyy="${mass / 12.0 * (x*x + z*z)}" iyz="0"
               izz="${mass / 12.0 * (x*x + y*y)}"/>
    </inertial>
  </xacro:macro>
  <xacro:macro name="chain" params="prefix n parent length">
    <xacro:if value="${n > 0}">
      <link name="${prefix}finger_${n}"/>
      <joint name="${prefix}finger_joint_${n}" type="revolute">
        <parent link="${parent}"/>
        <child link="${prefix}finger_${n}"/>
        <origin xyz="${length} 0 0" rpy="0 0 ${radians(10)}"/>
        <axis xyz="0 0 1"/>
        <limit lower="${-pi/4}" upper="${pi/4}" effort="1" velocity="1"/>
        <xacro:unless value="${n == 3}">
          <mimic joint="${prefix}finger_joint_3" multiplier="${0.5 ** (3 - n)}"/>
        </xacro:unless>
      </joint>
      <xacro:chain prefix="${prefix}" n="${n - 1}" parent="${prefix}finger_${n}" length="${length * 0.8}"/>
    </xacro:if>
  </xacro:macro>
</robot>
