<?xml version="1.0"?>
<!-- Synthetic 32-DOF humanoid for benchmarks: make_humanoid32.py -->
<robot name="humanoid32">
  <link name="base_link"/>
  <link name="waist_yaw_link"/>
  <link name="waist_yaw_marker"/>
  <link name="waist_roll_link"/>
  <link name="waist_roll_marker"/>
  <link name="waist_pitch_link"/>
  <link name="waist_pitch_marker"/>
  <link name="neck_yaw_link"/>
  <link name="neck_yaw_marker"/>
  <link name="neck_roll_link"/>
  <link name="neck_roll_marker"/>
  <link name="neck_pitch_link"/>
  <link name="neck_pitch_marker"/>
  <link name="left_camera"/>
  <link name="right_camera"/>
  <link name="head_imu"/>
  <link name="torso_mount0"/>
  <link name="torso_mount1"/>
  <link name="torso_mount2"/>
  <link name="torso_mount3"/>
  <link name="torso_mount4"/>
  <link name="torso_mount5"/>
  <link name="torso_mount6"/>
  <link name="torso_mount7"/>
  <link name="torso_mount8"/>
  <link name="torso_mount9"/>
  <link name="torso_mount10"/>
  <link name="left_arm_shoulder_pitch_link"/>
  <link name="left_arm_shoulder_pitch_marker"/>
  <link name="left_arm_shoulder_roll_link"/>
  <link name="left_arm_shoulder_roll_marker"/>
  <link name="left_arm_shoulder_yaw_link"/>
  <link name="left_arm_shoulder_yaw_marker"/>
  <link name="left_arm_elbow_link"/>
  <link name="left_arm_elbow_marker"/>
  <link name="left_arm_wrist_yaw_link"/>
  <link name="left_arm_wrist_yaw_marker"/>
  <link name="left_arm_wrist_pitch_link"/>
  <link name="left_arm_wrist_pitch_marker"/>
  <link name="left_arm_wrist_roll_link"/>
  <link name="left_arm_wrist_roll_marker"/>
  <link name="left_finger0_phalanx0"/>
  <link name="left_finger0_phalanx1"/>
  <link name="left_finger0_phalanx2"/>
  <link name="left_finger1_phalanx0"/>
  <link name="left_finger1_phalanx1"/>
  <link name="left_finger1_phalanx2"/>
  <link name="left_finger2_phalanx0"/>
  <link name="left_finger2_phalanx1"/>
  <link name="left_finger2_phalanx2"/>
  <link name="left_finger3_phalanx0"/>
  <link name="left_finger3_phalanx1"/>
  <link name="left_finger3_phalanx2"/>
  <link name="left_finger4_phalanx0"/>
  <link name="left_finger4_phalanx1"/>
  <link name="left_finger4_phalanx2"/>
  <link name="left_leg_hip_yaw_link"/>
  <link name="left_leg_hip_yaw_marker"/>
  <link name="left_leg_hip_roll_link"/>
  <link name="left_leg_hip_roll_marker"/>
  <link name="left_leg_hip_pitch_link"/>
  <link name="left_leg_hip_pitch_marker"/>
  <link name="left_leg_knee_link"/>
  <link name="left_leg_knee_marker"/>
  <link name="left_leg_ankle_pitch_link"/>
  <link name="left_leg_ankle_pitch_marker"/>
  <link name="left_leg_ankle_roll_link"/>
  <link name="left_leg_ankle_roll_marker"/>
  <link name="left_sole0"/>
  <link name="left_sole1"/>
  <link name="left_sole2"/>
  <link name="left_sole3"/>
  <link name="left_foot_ft"/>
  <link name="right_arm_shoulder_pitch_link"/>
  <link name="right_arm_shoulder_pitch_marker"/>
  <link name="right_arm_shoulder_roll_link"/>
  <link name="right_arm_shoulder_roll_marker"/>
  <link name="right_arm_shoulder_yaw_link"/>
  <link name="right_arm_shoulder_yaw_marker"/>
  <link name="right_arm_elbow_link"/>
  <link name="right_arm_elbow_marker"/>
  <link name="right_arm_wrist_yaw_link"/>
  <link name="right_arm_wrist_yaw_marker"/>
  <link name="right_arm_wrist_pitch_link"/>
  <link name="right_arm_wrist_pitch_marker"/>
  <link name="right_arm_wrist_roll_link"/>
  <link name="right_arm_wrist_roll_marker"/>
  <link name="right_finger0_phalanx0"/>
  <link name="right_finger0_phalanx1"/>
  <link name="right_finger0_phalanx2"/>
  <link name="right_finger1_phalanx0"/>
  <link name="right_finger1_phalanx1"/>
  <link name="right_finger1_phalanx2"/>
  <link name="right_finger2_phalanx0"/>
  <link name="right_finger2_phalanx1"/>
  <link name="right_finger2_phalanx2"/>
  <link name="right_finger3_phalanx0"/>
  <link name="right_finger3_phalanx1"/>
  <link name="right_finger3_phalanx2"/>
  <link name="right_finger4_phalanx0"/>
  <link name="right_finger4_phalanx1"/>
  <link name="right_finger4_phalanx2"/>
  <link name="right_leg_hip_yaw_link"/>
  <link name="right_leg_hip_yaw_marker"/>
  <link name="right_leg_hip_roll_link"/>
  <link name="right_leg_hip_roll_marker"/>
  <link name="right_leg_hip_pitch_link"/>
  <link name="right_leg_hip_pitch_marker"/>
  <link name="right_leg_knee_link"/>
  <link name="right_leg_knee_marker"/>
  <link name="right_leg_ankle_pitch_link"/>
  <link name="right_leg_ankle_pitch_marker"/>
  <link name="right_leg_ankle_roll_link"/>
  <link name="right_leg_ankle_roll_marker"/>
  <link name="right_sole0"/>
  <link name="right_sole1"/>
  <link name="right_sole2"/>
  <link name="right_sole3"/>
  <link name="right_foot_ft"/>
  <link name="base_imu"/>
  <joint name="waist_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="waist_yaw_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="waist_yaw_marker_joint" type="fixed">
    <parent link="waist_yaw_link"/>
    <child link="waist_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="waist_roll" type="revolute">
    <parent link="waist_yaw_link"/>
    <child link="waist_roll_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="waist_roll_marker_joint" type="fixed">
    <parent link="waist_roll_link"/>
    <child link="waist_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="waist_pitch" type="revolute">
    <parent link="waist_roll_link"/>
    <child link="waist_pitch_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="waist_pitch_marker_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="waist_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="neck_yaw" type="revolute">
    <parent link="waist_pitch_link"/>
    <child link="neck_yaw_link"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="neck_yaw_marker_joint" type="fixed">
    <parent link="neck_yaw_link"/>
    <child link="neck_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="neck_roll" type="revolute">
    <parent link="neck_yaw_link"/>
    <child link="neck_roll_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="neck_roll_marker_joint" type="fixed">
    <parent link="neck_roll_link"/>
    <child link="neck_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="neck_pitch" type="revolute">
    <parent link="neck_roll_link"/>
    <child link="neck_pitch_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="neck_pitch_marker_joint" type="fixed">
    <parent link="neck_pitch_link"/>
    <child link="neck_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_camera_joint" type="fixed">
    <parent link="neck_pitch_link"/>
    <child link="left_camera"/>
    <origin xyz="0.08 0.03 0.06" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <joint name="right_camera_joint" type="fixed">
    <parent link="neck_pitch_link"/>
    <child link="right_camera"/>
    <origin xyz="0.08 -0.03 0.06" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <joint name="head_imu_joint" type="fixed">
    <parent link="neck_pitch_link"/>
    <child link="head_imu"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount0_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount0"/>
    <origin xyz="0.1 0.0 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount1_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount1"/>
    <origin xyz="0.054 0.0841 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount2_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount2"/>
    <origin xyz="-0.0416 0.0909 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount3_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount3"/>
    <origin xyz="-0.099 0.0141 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount4_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount4"/>
    <origin xyz="-0.0654 -0.0757 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount5_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount5"/>
    <origin xyz="0.0284 -0.0959 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount6_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount6"/>
    <origin xyz="0.096 -0.0279 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount7_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount7"/>
    <origin xyz="0.0754 0.0657 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount8_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount8"/>
    <origin xyz="-0.0146 0.0989 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount9_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount9"/>
    <origin xyz="-0.0911 0.0412 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="torso_mount10_joint" type="fixed">
    <parent link="waist_pitch_link"/>
    <child link="torso_mount10"/>
    <origin xyz="-0.0839 -0.0544 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_shoulder_pitch" type="revolute">
    <parent link="waist_pitch_link"/>
    <child link="left_arm_shoulder_pitch_link"/>
    <origin xyz="0 0.2 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_shoulder_pitch_marker_joint" type="fixed">
    <parent link="left_arm_shoulder_pitch_link"/>
    <child link="left_arm_shoulder_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_shoulder_roll" type="revolute">
    <parent link="left_arm_shoulder_pitch_link"/>
    <child link="left_arm_shoulder_roll_link"/>
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_shoulder_roll_marker_joint" type="fixed">
    <parent link="left_arm_shoulder_roll_link"/>
    <child link="left_arm_shoulder_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_shoulder_yaw" type="revolute">
    <parent link="left_arm_shoulder_roll_link"/>
    <child link="left_arm_shoulder_yaw_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_shoulder_yaw_marker_joint" type="fixed">
    <parent link="left_arm_shoulder_yaw_link"/>
    <child link="left_arm_shoulder_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_elbow" type="revolute">
    <parent link="left_arm_shoulder_yaw_link"/>
    <child link="left_arm_elbow_link"/>
    <origin xyz="0.02 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_elbow_marker_joint" type="fixed">
    <parent link="left_arm_elbow_link"/>
    <child link="left_arm_elbow_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_wrist_yaw" type="revolute">
    <parent link="left_arm_elbow_link"/>
    <child link="left_arm_wrist_yaw_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_wrist_yaw_marker_joint" type="fixed">
    <parent link="left_arm_wrist_yaw_link"/>
    <child link="left_arm_wrist_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_wrist_pitch" type="revolute">
    <parent link="left_arm_wrist_yaw_link"/>
    <child link="left_arm_wrist_pitch_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_wrist_pitch_marker_joint" type="fixed">
    <parent link="left_arm_wrist_pitch_link"/>
    <child link="left_arm_wrist_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_arm_wrist_roll" type="revolute">
    <parent link="left_arm_wrist_pitch_link"/>
    <child link="left_arm_wrist_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_arm_wrist_roll_marker_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_arm_wrist_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_finger0_phalanx0_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_finger0_phalanx0"/>
    <origin xyz="-0.02 -0.02 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="left_finger0_phalanx1_joint" type="fixed">
    <parent link="left_finger0_phalanx0"/>
    <child link="left_finger0_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="left_finger0_phalanx2_joint" type="fixed">
    <parent link="left_finger0_phalanx1"/>
    <child link="left_finger0_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="left_finger1_phalanx0_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_finger1_phalanx0"/>
    <origin xyz="-0.01 -0.01 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="left_finger1_phalanx1_joint" type="fixed">
    <parent link="left_finger1_phalanx0"/>
    <child link="left_finger1_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="left_finger1_phalanx2_joint" type="fixed">
    <parent link="left_finger1_phalanx1"/>
    <child link="left_finger1_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="left_finger2_phalanx0_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_finger2_phalanx0"/>
    <origin xyz="0.0 0.0 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="left_finger2_phalanx1_joint" type="fixed">
    <parent link="left_finger2_phalanx0"/>
    <child link="left_finger2_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="left_finger2_phalanx2_joint" type="fixed">
    <parent link="left_finger2_phalanx1"/>
    <child link="left_finger2_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="left_finger3_phalanx0_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_finger3_phalanx0"/>
    <origin xyz="0.01 0.01 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="left_finger3_phalanx1_joint" type="fixed">
    <parent link="left_finger3_phalanx0"/>
    <child link="left_finger3_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="left_finger3_phalanx2_joint" type="fixed">
    <parent link="left_finger3_phalanx1"/>
    <child link="left_finger3_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="left_finger4_phalanx0_joint" type="fixed">
    <parent link="left_arm_wrist_roll_link"/>
    <child link="left_finger4_phalanx0"/>
    <origin xyz="0.02 0.02 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="left_finger4_phalanx1_joint" type="fixed">
    <parent link="left_finger4_phalanx0"/>
    <child link="left_finger4_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="left_finger4_phalanx2_joint" type="fixed">
    <parent link="left_finger4_phalanx1"/>
    <child link="left_finger4_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="left_leg_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="left_leg_hip_yaw_link"/>
    <origin xyz="0 0.1 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_hip_yaw_marker_joint" type="fixed">
    <parent link="left_leg_hip_yaw_link"/>
    <child link="left_leg_hip_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_leg_hip_roll" type="revolute">
    <parent link="left_leg_hip_yaw_link"/>
    <child link="left_leg_hip_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_hip_roll_marker_joint" type="fixed">
    <parent link="left_leg_hip_roll_link"/>
    <child link="left_leg_hip_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_leg_hip_pitch" type="revolute">
    <parent link="left_leg_hip_roll_link"/>
    <child link="left_leg_hip_pitch_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_hip_pitch_marker_joint" type="fixed">
    <parent link="left_leg_hip_pitch_link"/>
    <child link="left_leg_hip_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_leg_knee" type="revolute">
    <parent link="left_leg_hip_pitch_link"/>
    <child link="left_leg_knee_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_knee_marker_joint" type="fixed">
    <parent link="left_leg_knee_link"/>
    <child link="left_leg_knee_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_leg_ankle_pitch" type="revolute">
    <parent link="left_leg_knee_link"/>
    <child link="left_leg_ankle_pitch_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_ankle_pitch_marker_joint" type="fixed">
    <parent link="left_leg_ankle_pitch_link"/>
    <child link="left_leg_ankle_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_leg_ankle_roll" type="revolute">
    <parent link="left_leg_ankle_pitch_link"/>
    <child link="left_leg_ankle_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="left_leg_ankle_roll_marker_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_leg_ankle_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="left_sole0_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_sole0"/>
    <origin xyz="0.1 0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="left_sole1_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_sole1"/>
    <origin xyz="0.1 -0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="left_sole2_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_sole2"/>
    <origin xyz="-0.05 0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="left_sole3_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_sole3"/>
    <origin xyz="-0.05 -0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="left_foot_ft_joint" type="fixed">
    <parent link="left_leg_ankle_roll_link"/>
    <child link="left_foot_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_shoulder_pitch" type="revolute">
    <parent link="waist_pitch_link"/>
    <child link="right_arm_shoulder_pitch_link"/>
    <origin xyz="0 -0.2 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_shoulder_pitch_marker_joint" type="fixed">
    <parent link="right_arm_shoulder_pitch_link"/>
    <child link="right_arm_shoulder_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_shoulder_roll" type="revolute">
    <parent link="right_arm_shoulder_pitch_link"/>
    <child link="right_arm_shoulder_roll_link"/>
    <origin xyz="0 -0.05 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_shoulder_roll_marker_joint" type="fixed">
    <parent link="right_arm_shoulder_roll_link"/>
    <child link="right_arm_shoulder_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_shoulder_yaw" type="revolute">
    <parent link="right_arm_shoulder_roll_link"/>
    <child link="right_arm_shoulder_yaw_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_shoulder_yaw_marker_joint" type="fixed">
    <parent link="right_arm_shoulder_yaw_link"/>
    <child link="right_arm_shoulder_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_elbow" type="revolute">
    <parent link="right_arm_shoulder_yaw_link"/>
    <child link="right_arm_elbow_link"/>
    <origin xyz="0.02 0 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_elbow_marker_joint" type="fixed">
    <parent link="right_arm_elbow_link"/>
    <child link="right_arm_elbow_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_wrist_yaw" type="revolute">
    <parent link="right_arm_elbow_link"/>
    <child link="right_arm_wrist_yaw_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_wrist_yaw_marker_joint" type="fixed">
    <parent link="right_arm_wrist_yaw_link"/>
    <child link="right_arm_wrist_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_wrist_pitch" type="revolute">
    <parent link="right_arm_wrist_yaw_link"/>
    <child link="right_arm_wrist_pitch_link"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_wrist_pitch_marker_joint" type="fixed">
    <parent link="right_arm_wrist_pitch_link"/>
    <child link="right_arm_wrist_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_arm_wrist_roll" type="revolute">
    <parent link="right_arm_wrist_pitch_link"/>
    <child link="right_arm_wrist_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_arm_wrist_roll_marker_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_arm_wrist_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_finger0_phalanx0_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_finger0_phalanx0"/>
    <origin xyz="-0.02 0.02 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="right_finger0_phalanx1_joint" type="fixed">
    <parent link="right_finger0_phalanx0"/>
    <child link="right_finger0_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="right_finger0_phalanx2_joint" type="fixed">
    <parent link="right_finger0_phalanx1"/>
    <child link="right_finger0_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="right_finger1_phalanx0_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_finger1_phalanx0"/>
    <origin xyz="-0.01 0.01 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="right_finger1_phalanx1_joint" type="fixed">
    <parent link="right_finger1_phalanx0"/>
    <child link="right_finger1_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="right_finger1_phalanx2_joint" type="fixed">
    <parent link="right_finger1_phalanx1"/>
    <child link="right_finger1_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="right_finger2_phalanx0_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_finger2_phalanx0"/>
    <origin xyz="0.0 -0.0 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="right_finger2_phalanx1_joint" type="fixed">
    <parent link="right_finger2_phalanx0"/>
    <child link="right_finger2_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="right_finger2_phalanx2_joint" type="fixed">
    <parent link="right_finger2_phalanx1"/>
    <child link="right_finger2_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="right_finger3_phalanx0_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_finger3_phalanx0"/>
    <origin xyz="0.01 -0.01 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="right_finger3_phalanx1_joint" type="fixed">
    <parent link="right_finger3_phalanx0"/>
    <child link="right_finger3_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="right_finger3_phalanx2_joint" type="fixed">
    <parent link="right_finger3_phalanx1"/>
    <child link="right_finger3_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="right_finger4_phalanx0_joint" type="fixed">
    <parent link="right_arm_wrist_roll_link"/>
    <child link="right_finger4_phalanx0"/>
    <origin xyz="0.02 -0.02 -0.03" rpy="0 0.0 0"/>
  </joint>
  <joint name="right_finger4_phalanx1_joint" type="fixed">
    <parent link="right_finger4_phalanx0"/>
    <child link="right_finger4_phalanx1"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.1 0"/>
  </joint>
  <joint name="right_finger4_phalanx2_joint" type="fixed">
    <parent link="right_finger4_phalanx1"/>
    <child link="right_finger4_phalanx2"/>
    <origin xyz="0.02 0 -0.03" rpy="0 0.2 0"/>
  </joint>
  <joint name="right_leg_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="right_leg_hip_yaw_link"/>
    <origin xyz="0 -0.1 -0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_hip_yaw_marker_joint" type="fixed">
    <parent link="right_leg_hip_yaw_link"/>
    <child link="right_leg_hip_yaw_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_leg_hip_roll" type="revolute">
    <parent link="right_leg_hip_yaw_link"/>
    <child link="right_leg_hip_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_hip_roll_marker_joint" type="fixed">
    <parent link="right_leg_hip_roll_link"/>
    <child link="right_leg_hip_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_leg_hip_pitch" type="revolute">
    <parent link="right_leg_hip_roll_link"/>
    <child link="right_leg_hip_pitch_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_hip_pitch_marker_joint" type="fixed">
    <parent link="right_leg_hip_pitch_link"/>
    <child link="right_leg_hip_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_leg_knee" type="revolute">
    <parent link="right_leg_hip_pitch_link"/>
    <child link="right_leg_knee_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_knee_marker_joint" type="fixed">
    <parent link="right_leg_knee_link"/>
    <child link="right_leg_knee_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_leg_ankle_pitch" type="revolute">
    <parent link="right_leg_knee_link"/>
    <child link="right_leg_ankle_pitch_link"/>
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_ankle_pitch_marker_joint" type="fixed">
    <parent link="right_leg_ankle_pitch_link"/>
    <child link="right_leg_ankle_pitch_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_leg_ankle_roll" type="revolute">
    <parent link="right_leg_ankle_pitch_link"/>
    <child link="right_leg_ankle_roll_link"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="5"/>
  </joint>
  <joint name="right_leg_ankle_roll_marker_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_leg_ankle_roll_marker"/>
    <origin xyz="0.01 0.0 0.02" rpy="0 0 0"/>
  </joint>
  <joint name="right_sole0_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_sole0"/>
    <origin xyz="0.1 0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="right_sole1_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_sole1"/>
    <origin xyz="0.1 -0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="right_sole2_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_sole2"/>
    <origin xyz="-0.05 0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="right_sole3_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_sole3"/>
    <origin xyz="-0.05 -0.05 -0.08" rpy="0 0 0"/>
  </joint>
  <joint name="right_foot_ft_joint" type="fixed">
    <parent link="right_leg_ankle_roll_link"/>
    <child link="right_foot_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <joint name="base_imu_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_imu"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
  </joint>
</robot>
