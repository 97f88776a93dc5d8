<?xml version="1.0"?>
<!-- Numbers as real files write them. -->
<robot name="numbers">
  <link name="base"/>
  <link name="tip">
    <inertial>
      <origin xyz=".1 0 0"/>
      <mass value="+0.5"/>
      <inertia ixx="1e-08" ixy="0" ixz="0" iyy="1E-8" iyz="0" izz=".649"/>
    </inertial>
  </link>
  <joint name="j" type="fixed">
    <parent link="base"/>
    <child link="tip"/>
    <origin xyz="  .649
        +0.5	-1e-08 " rpy="0   0
      0"/>
  </joint>
</robot>
