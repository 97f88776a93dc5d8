<?xml version="1.0"?>
<!-- A joint named float/x beside a floating joint float, whose generated
     variables are float/x, float/y, ... -->
<robot name="collision">
  <link name="world"/> <link name="body"/> <link name="arm"/>
  <joint name="float" type="floating">
    <parent link="world"/> <child link="body"/>
  </joint>
  <joint name="float/x" type="revolute">
    <parent link="body"/> <child link="arm"/>
    <origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
