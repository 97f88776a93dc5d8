<?xml version="1.0"?>
<!-- Non-unit and slightly-off axes, as real files write them; no axis gives x. -->
<robot name="axes">
  <link name="base"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="d"/>
  <joint name="minus_two_z" type="continuous">
    <parent link="base"/> <child link="a"/>
    <axis xyz="0 0 -2"/>
  </joint>
  <joint name="off_by_1e-7" type="continuous">
    <parent link="base"/> <child link="b"/>
    <axis xyz="1e-7 0 1"/>
  </joint>
  <joint name="default_axis" type="continuous">
    <parent link="base"/> <child link="c"/>
  </joint>
  <joint name="diagonal_slide" type="prismatic">
    <parent link="base"/> <child link="d"/>
    <axis xyz="3 4 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
