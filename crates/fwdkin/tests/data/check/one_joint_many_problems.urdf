<?xml version="1.0"?>
<robot name="many">
  <link name="base"/>
  <link name="upper"/>
  <link name="lower">
    <inertial><mass value="heavy"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><geometry><cylinder radius="-" length="1"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="bse"/>
    <child link="upper"/>
    <origin xyz="0 0 abc" rpy="0 0 nan"/>
    <axis xyz="0 0 0"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolutee">
    <parent link="upper"/>
    <child link="lowr"/>
    <limit lower="x" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
