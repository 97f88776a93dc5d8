<?xml version="1.0"?>
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="f" type="fixed">
    <parent link="a"/>
    <child link="b"/>
  </joint>
  <joint name="j" type="revolute">
    <parent link="b"/>
    <child link="c"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="f"/>
  </joint>
</robot>
