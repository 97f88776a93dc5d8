<robot name="hand">
  <link name="palm"/>
  <link name="Left_index_l1"/>
  <link name="Left_index_l2"/>
  <link name="Left_middle_l1"/>
  <link name="Left_middle_l2"/>
  <link name="Left_ring_l1"/>
  <link name="Left_ring_l2"/>
  <link name="Left_pinky_l1"/>
  <link name="Left_pinky_l2"/>
  <joint name="Left_index_q1" type="revolute">
    <parent link="palm"/> <child link="Left_index_l1"/>
    <origin xyz="0.02 0 0.1"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="Left_index_q2" type="revolute">
    <parent link="Left_index_l1"/> <child link="Left_index_l2"/>
    <origin xyz="0 0 0.04"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
    <mimic joint="left_index_q1" multiplier="1.1"/>
  </joint>
  <joint name="Left_middle_q1" type="revolute">
    <parent link="palm"/> <child link="Left_middle_l1"/>
    <origin xyz="0.02 0 0.1"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="Left_middle_q2" type="revolute">
    <parent link="Left_middle_l1"/> <child link="Left_middle_l2"/>
    <origin xyz="0 0 0.04"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
    <mimic joint="left_middle_q1" multiplier="1.1"/>
  </joint>
  <joint name="Left_ring_q1" type="revolute">
    <parent link="palm"/> <child link="Left_ring_l1"/>
    <origin xyz="0.02 0 0.1"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="Left_ring_q2" type="revolute">
    <parent link="Left_ring_l1"/> <child link="Left_ring_l2"/>
    <origin xyz="0 0 0.04"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
    <mimic joint="left_ring_q1" multiplier="1.1"/>
  </joint>
  <joint name="Left_pinky_q1" type="revolute">
    <parent link="palm"/> <child link="Left_pinky_l1"/>
    <origin xyz="0.02 0 0.1"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="Left_pinky_q2" type="revolute">
    <parent link="Left_pinky_l1"/> <child link="Left_pinky_l2"/>
    <origin xyz="0 0 0.04"/> <axis xyz="0 1 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
    <mimic joint="left_pinky_q1" multiplier="1.1"/>
  </joint>
</robot>
