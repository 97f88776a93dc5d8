<?xml version="1.0"?>
<!-- Hand-written for fwdkin: floating, planar, continuous and mimic joints, for the MJCF export. -->
<robot name="export_joints">
  <link name="base"/>
  <link name="float"/>
  <link name="slider"/>
  <link name="arm"/>
  <link name="finger_a"/>
  <link name="finger_b"/>
  <joint name="free" type="floating">
    <parent link="base"/><child link="float"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/>
  </joint>
  <joint name="plane" type="planar">
    <parent link="float"/><child link="slider"/>
    <origin xyz="0 0 0.5"/><axis xyz="0.2 0.3 1"/>
  </joint>
  <joint name="turn" type="continuous">
    <parent link="slider"/><child link="arm"/>
    <origin xyz="0.4 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 1"/>
  </joint>
  <joint name="grip" type="prismatic">
    <parent link="arm"/><child link="finger_a"/>
    <origin xyz="0 0 0.2"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="1" velocity="1"/>
  </joint>
  <joint name="grip_mimic" type="prismatic">
    <parent link="arm"/><child link="finger_b"/>
    <origin xyz="0 0 0.2" rpy="0 0 3.141592653589793"/><axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.2" effort="1" velocity="1"/>
    <mimic joint="grip" multiplier="-2" offset="0.01"/>
  </joint>
</robot>
