<robot name="broken">
  <link name="base"/>
  <link name="upper"/>
  <link name="upper"/>
  <link name="fore"/>
  <joint name="shoulder" type="revolute">
    <parent link="bse"/> <child link="upper"/>
    <axis xyz="0 0 1"/> <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper"/> <child link="fore"/>
    <axis xyz="0 0 0"/> <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <joint name="wrist" type="revolutee">
    <parent link="fore"/> <child link="hand"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="base"/> <child link="fore"/>
    <axis xyz="1 0 0"/> <limit lower="0.5" upper="-0.5" effort="1" velocity="1"/>
  </joint>
  <link name="tool">
    <visual><geometry><mesh filename="package://no_such_package/meshes/tool.stl"/></geometry></visual>
  </link>
</robot>
