<?xml version="1.0"?>
<robot name="bad">
  <link name="a">
    <visual><geometry><mesh scale="1 1 1"/></geometry></visual>
  </link>
</robot>
