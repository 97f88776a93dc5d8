<?xml version="1.0"?>
<package format="3">
  <name>demo_description</name>
  <version>0.1.0</version>
  <description>fwdkin xacro test package</description>
  <maintainer email="none@example.com">fwdkin</maintainer>
  <license>MIT</license>
</package>
