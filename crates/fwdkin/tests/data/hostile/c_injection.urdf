<?xml version="1.0"?>
<!-- The model name closes the C comment and adds a constructor that runs
     before main. -->
<robot name="*/ __attribute__((constructor)) static void pwn(void) { puts(&quot;PWNED&quot;); } /*">
  <link name="base"/> <link name="l1"/> <link name="tool"/>
  <joint name="*/ int pwned = 1; /*" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2 ??/" type="prismatic">
    <parent link="l1"/> <child link="tool"/>
    <origin xyz="0.5 0 0.2" rpy="0.1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
