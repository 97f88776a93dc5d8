<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find demo_description)/urdf/common.xacro"/>
  <xacro:macro name="arm" params="prefix parent kinematics_file:=$(find demo_description)/config/kinematics.yaml *origin **extra use_gripper:=^|false">
    <xacro:property name="config" value="${xacro.load_yaml(kinematics_file)}"/>
    <xacro:property name="k" value="${config['kinematics']}"/>
    <xacro:property name="names" value="${config.joints}"/>
    <joint name="${prefix}base_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="${prefix}base_link"/>
      <xacro:insert_block name="origin"/>
    </joint>
    <link name="${prefix}base_link">
      <xacro:inertial_box x="0.1" y="0.1" z="0.05">
        <origin xyz="0 0 0.025"/>
      </xacro:inertial_box>
      <visual>
        <geometry><mesh filename="package://demo_description/meshes/base.stl"/></geometry>
        <material name="${prefix}grey"><color rgba="0.5 0.5 0.5 1"/></material>
      </visual>
    </link>
    <link name="${prefix}shoulder_link"/>
    <link name="${prefix}upper_arm_link"/>
    <link name="${prefix}forearm_link"/>
    <joint name="${prefix}${names[0]}_joint" type="revolute">
      <parent link="${prefix}base_link"/>
      <child link="${prefix}shoulder_link"/>
      <origin xyz="${k.shoulder.x} ${k.shoulder.y} ${k.shoulder.z}" rpy="${k.shoulder.roll} 0 0"/>
      <axis xyz="0 0 1"/>
      <limit lower="${config.limits[0].lower}" upper="${config.limits[0]['upper']}"
             effort="${config.limits[0].effort}" velocity="${config.limits[0].velocity}"/>
    </joint>
    <joint name="${prefix}${names[1]}_joint" type="revolute">
      <parent link="${prefix}shoulder_link"/>
      <child link="${prefix}upper_arm_link"/>
      <origin xyz="0 0 0" rpy="${pi/2} 0 0"/>
      <axis xyz="0 0 1"/>
      <limit lower="${config.limits[1].lower}" upper="${config.limits[1].upper}" effort="150" velocity="3.14"/>
    </joint>
    <joint name="${prefix}${names[2]}_joint" type="revolute">
      <parent link="${prefix}upper_arm_link"/>
      <child link="${prefix}forearm_link"/>
      <origin xyz="${k.upper_arm.x} 0 ${k.upper_arm.z}" rpy="0 0 ${k.upper_arm.pitch}"/>
      <axis xyz="0 0 1"/>
      <limit lower="${config.limits[2].lower}" upper="${config.limits[2].upper}" effort="${config.limits[2].effort}" velocity="3.14"/>
    </joint>
    <link name="${prefix}tool0"/>
    <joint name="${prefix}tool_joint" type="fixed">
      <parent link="${prefix}forearm_link"/>
      <child link="${prefix}tool0"/>
      <origin xyz="${k.forearm.x} 0 0" rpy="0 0 ${k.forearm.yaw}"/>
    </joint>
    <xacro:insert_block name="extra"/>
    <xacro:if value="${use_gripper}">
      <xacro:chain prefix="${prefix}" n="3" parent="${prefix}tool0" length="0.05"/>
    </xacro:if>
  </xacro:macro>
</robot>
