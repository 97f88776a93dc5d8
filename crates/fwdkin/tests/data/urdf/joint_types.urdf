<?xml version="1.0"?>
<!-- One joint of each URDF type, each from the root, for closed-form checks. -->
<robot name="joint_types" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="rev_link"/>
  <link name="pri_link"/>
  <link name="cont_link"/>
  <link name="fixed_link"/>
  <link name="float_link"/>
  <link name="planar_link"/>
  <link name="planar_x_link"/>
  <joint name="rev" type="revolute">
    <parent link="base"/>
    <child link="rev_link"/>
    <origin xyz="0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="2"/>
  </joint>
  <joint name="pri" type="prismatic">
    <parent link="base"/>
    <child link="pri_link"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="10" velocity="2"/>
  </joint>
  <joint name="cont" type="continuous">
    <parent link="base"/>
    <child link="cont_link"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <!-- A zero axis on a fixed joint is ignored, as real files write it. -->
  <joint name="fixed" type="fixed">
    <parent link="base"/>
    <child link="fixed_link"/>
    <origin xyz="0.5 -0.25 2" rpy="0.1 0.2 0.3"/>
    <axis xyz="0 0 0"/>
  </joint>
  <joint name="float" type="floating">
    <parent link="base"/>
    <child link="float_link"/>
    <origin xyz="0 0 1"/>
  </joint>
  <joint name="planar" type="planar">
    <parent link="base"/>
    <child link="planar_link"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="planar_x" type="planar">
    <parent link="base"/>
    <child link="planar_x_link"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
