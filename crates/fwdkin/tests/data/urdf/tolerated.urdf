<?xml version="1.0" encoding="utf-8"?>
<!-- Elements and attributes for other tools, which fwdkin ignores. -->
<robot name="tolerated" xmlns:xacro="http://www.ros.org/wiki/xacro" version="1.0">
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <link name="base" unknown_attribute="x">
    <visual name="v">
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
      <material name="blue"/>
    </visual>
    <visual><geometry><capsule radius="1" length="2"/></geometry></visual>
    <collision><geometry><box size="1 2 3"/></geometry></collision>
    <collision><geometry><sphere radius="0.5"/></geometry></collision>
    <sensor name="cam"><nested><deeper/></nested></sensor>
  </link>
  <link name="arm">
    <visual><geometry><mesh filename="package://robot/meshes/arm.stl" scale="0.001 0.001 0.001"/></geometry></visual>
    <collision><geometry><mesh filename="file:///opt/robot/arm.dae"/></geometry></collision>
  </link>
  <joint name="j" type="revolute" unknown="1">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <!-- no <limit>: loads with a warning -->
    <dynamics damping="0.5" friction="0.25"/>
    <calibration rising="0.1" falling="-0.1"/>
    <safety_controller soft_lower_limit="-1" soft_upper_limit="1" k_position="10" k_velocity="5"/>
    <something_new value="7"/>
  </joint>
  <gazebo reference="arm"><material>Gazebo/Blue</material></gazebo>
  <transmission name="t">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <!-- A <joint> inside another element is not a joint of the robot. -->
  <gazebo><joint name="not_a_joint" type="bogus"/></gazebo>
</robot>
