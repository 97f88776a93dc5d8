<?xml version="1.0"?>
<robot name="bad">
  <material name="m"/>
</robot>
