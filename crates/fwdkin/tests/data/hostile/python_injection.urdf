<?xml version="1.0"?>
<!-- The model name closes a Python docstring and runs a command on import;
     the joint names add triple quotes, a backslash and U+2028. -->
<robot name="r&quot;&quot;&quot;&#10;import os; os.system(&quot;echo PWNED&quot;)&#10;x = &quot;&quot;&quot;">
  <link name="base"/> <link name="l1"/> <link name="tool"/>
  <joint name="j&quot;&quot;&quot;1\" type="revolute">
    <parent link="base"/> <child link="l1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2&#x2028;print(&quot;PWNED&quot;)" type="revolute">
    <parent link="l1"/> <child link="tool"/>
    <origin xyz="1 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
</robot>
