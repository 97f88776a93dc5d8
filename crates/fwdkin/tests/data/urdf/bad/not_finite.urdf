<?xml version="1.0"?>
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/>
    <child link="b"/>
    <origin rpy="0 nan 0"/>
  </joint>
</robot>
