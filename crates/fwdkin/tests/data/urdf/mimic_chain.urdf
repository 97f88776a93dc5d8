<?xml version="1.0"?>
<!-- j3 mimics j2, which mimics j1; j3 is declared before the joint it follows. -->
<robot name="mimic_chain">
  <link name="l0"/> <link name="l1"/> <link name="l2"/> <link name="l3"/> <link name="l4"/>
  <joint name="j3" type="prismatic">
    <parent link="l2"/> <child link="l3"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
    <mimic joint="j2" multiplier="-0.5" offset="0.2"/>
  </joint>
  <joint name="j1" type="prismatic">
    <parent link="l0"/> <child link="l1"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1"/> <child link="l2"/>
    <limit lower="-10" upper="10" effort="1" velocity="1"/>
    <mimic joint="j1" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="free_after" type="revolute">
    <parent link="l3"/> <child link="l4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
