<?xml version="1.0"?>
<package format="2">
  <name>viewer_test</name>
  <version>0.0.1</version>
  <description>fwdkin viewer test robot</description>
  <maintainer email="none@example.com">fwdkin</maintainer>
  <license>MIT</license>
</package>
