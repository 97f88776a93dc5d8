<?xml version="1.0"?>
<package format="3">
  <name>ur_description</name>
  <version>0.1.0</version>
  <description>A part of Universal Robots' ur_description (config/ur5e and urdf/inc/ur_common.xacro) for fwdkin's xacro tests; urdf/ur5e.urdf.xacro written for them</description>
  <maintainer email="none@example.com">fwdkin</maintainer>
  <license>BSD-3-Clause</license>
</package>
