<?xml version="1.0"?>
<!-- Two origins of 1e308 in a row: each finite, their sum not. -->
<robot name="overflow">
  <link name="base"/> <link name="l1"/> <link name="tool"/>
  <joint name="j1" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <origin xyz="1e308 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="l1"/> <child link="tool"/>
    <origin xyz="1e308 0 0"/>
  </joint>
</robot>
