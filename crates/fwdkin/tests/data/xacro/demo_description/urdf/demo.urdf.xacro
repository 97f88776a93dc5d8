<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="demo">
  <xacro:arg name="name" default="demo"/>
  <xacro:arg name="prefix" default="left_"/>
  <xacro:arg name="with_gripper" default="true"/>
  <xacro:include filename="arm_macro.xacro"/>
  <xacro:include filename="$(dirname)/common.xacro" ns="extra"/>
  <xacro:property name="use_gripper" value="$(arg with_gripper)"/>
  <xacro:property name="block_prop">
    <link name="sensor_mount"/>
  </xacro:property>
  <link name="world"/>
  <xacro:arm prefix="$(arg prefix)" parent="world">
    <origin xyz="0 ${-0.25 if '$(arg prefix)' == 'left_' else 0.25} 0.75" rpy="0 0 ${radians(-90)}"/>
    <extra>
      <link name="$(arg prefix)camera_link"/>
      <joint name="$(arg prefix)camera_joint" type="fixed">
        <parent link="$(arg prefix)tool0"/>
        <child link="$(arg prefix)camera_link"/>
        <origin xyz="0 0 ${extra.default_mass / 10}"/>
      </joint>
    </extra>
  </xacro:arm>
  <xacro:insert_block name="block_prop"/>
  <joint name="mount_joint" type="fixed">
    <parent link="world"/>
    <child link="sensor_mount"/>
    <xacro:element xacro:name="origin" xyz="1 2 ${3 // 2 + 2 ** 2 % 3}"/>
  </joint>
  <xacro:extra.chain prefix="aux_" n="3" parent="world" length="${max(0.1, 0.2)}"/>
  <link name="lamp">
    <xacro:attribute name="type" value="${'on' if not False else 'off'}"/>
  </link>
  <joint name="lamp_joint" type="prismatic">
    <parent link="world"/><child link="lamp"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="${len('abc') * 0.1}" effort="10" velocity="${python.abs(-0.5)}"/>
  </joint>
</robot>
