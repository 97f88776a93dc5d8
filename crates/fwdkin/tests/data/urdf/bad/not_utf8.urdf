<?xml version="1.0"?>
<robot name="café">
  <link name="a"/>
</robot>
