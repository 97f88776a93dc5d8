<?xml version="1.0"?>
<!-- A joint name that, written raw into a TOML comment, adds a limits line
     the original does not have. -->
<robot name="inject">
  <link name="base"/> <link name="l1"/> <link name="tool"/>
  <joint name="j1&#10;limits = [[-0.01, 0.01]]&#10;#" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/> <child link="tool"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
