<?xml version="1.0"?>
<robot name="bad">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <child link="b"/>
  </joint>
</robot>
