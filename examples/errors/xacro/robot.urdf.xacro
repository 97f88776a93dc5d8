<?xml version="1.0"?>
<!-- A xacro file whose included macro calls a misspelt macro: fwdkin names
     the file, line and column of the call, then the macro-call and include stack. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="arm">
  <xacro:include filename="arm.xacro"/>
  <link name="world"/>
  <xacro:arm parent="world"/>
</robot>
