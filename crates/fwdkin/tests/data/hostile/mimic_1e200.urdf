<?xml version="1.0"?>
<!-- A mimic chain with multipliers 1e200 · 1e200 (product 1e400, not an
     f64): at q = 0 the exact pose is Rz(0.5), composed it is NaN. -->
<robot name="mimic_overflow">
  <link name="base"/> <link name="l1"/> <link name="l2"/> <link name="tool"/>
  <joint name="j1" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="l1"/> <child link="l2"/>
  </joint>
  <joint name="m1" type="revolute">
    <parent link="l2"/> <child link="tool"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="m0" multiplier="1e200" offset="0.5"/>
  </joint>
  <link name="side"/>
  <joint name="m0" type="revolute">
    <parent link="base"/> <child link="side"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="1e200" offset="0"/>
  </joint>
</robot>
