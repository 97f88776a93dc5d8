<?xml version="1.0"?>
<!-- The model name ends the Rust doc comment and adds a function;
     a carriage return and a right-to-left override (rejected by rustc in
     comments) are in the joint names. -->
<robot name="x&#10;pub fn injected() -> i32 { 42 }&#10;///">
  <link name="base"/> <link name="l1"/> <link name="tool"/>
  <joint name="j1&#13;pub fn injected2() {}" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2&#x202e;" type="revolute">
    <parent link="l1"/> <child link="tool"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
