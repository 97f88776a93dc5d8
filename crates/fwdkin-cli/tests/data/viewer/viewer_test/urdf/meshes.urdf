<?xml version="1.0"?>
<!-- fwdkin viewer test robot: one link per mesh format, a missing mesh,
     primitives, a mimic joint and a link whose name is HTML. -->
<robot name="viewer_test">
  <material name="red"><color rgba="0.9 0.05 0.05 1"/></material>
  <link name="base">
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.4 0.4 0.1"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material></visual>
  </link>
  <link name="stl_binary">
    <visual><origin xyz="0 0 0.15"/><geometry><mesh filename="package://viewer_test/meshes/cube_binary.stl" scale="0.2 0.2 0.3"/></geometry>
      <material name="red"/></visual>
  </link>
  <link name="stl_ascii">
    <visual><origin xyz="0 0 0.15"/><geometry><mesh filename="../meshes/cube_ascii.stl" scale="0.2 0.2 0.3"/></geometry>
      <material name="green"><color rgba="0.05 0.8 0.05 1"/></material></visual>
  </link>
  <link name="obj">
    <visual><origin xyz="0 0 0.15"/><geometry><mesh filename="package://viewer_test/meshes/cube.obj" scale="0.2 0.2 0.3"/></geometry>
      <material name="yellow"><color rgba="0.95 0.85 0.05 1"/></material></visual>
  </link>
  <link name="dae">
    <visual><origin xyz="0 0 0.15"/><geometry><mesh filename="package://viewer_test/meshes/cube.dae" scale="0.2 0.2 0.3"/></geometry></visual>
  </link>
  <link name="missing">
    <visual><geometry><mesh filename="package://viewer_test/meshes/does_not_exist.stl"/></geometry></visual>
  </link>
  <link name="&lt;img src=x onerror=&quot;window.pwned=1&quot;&gt;">
    <visual><geometry><sphere radius="0.05"/></geometry><material name="red"/></visual>
  </link>
  <link name="finger">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.02" length="0.1"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="stl_binary"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="stl_binary"/><child link="stl_ascii"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j3" type="continuous"><parent link="stl_ascii"/><child link="obj"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="j4" type="prismatic"><parent link="obj"/><child link="dae"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="j5" type="fixed"><parent link="dae"/><child link="missing"/><origin xyz="0 0 0.3"/></joint>
  <joint name="hostile" type="fixed"><parent link="missing"/><child link="&lt;img src=x onerror=&quot;window.pwned=1&quot;&gt;"/><origin xyz="0 0 0.05"/></joint>
  <joint name="finger_joint" type="prismatic"><parent link="missing"/><child link="finger"/>
    <origin xyz="0.05 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.04" effort="1" velocity="1"/>
    <mimic joint="j4" multiplier="0.4"/></joint>
</robot>
