<?xml version="1.0"?>
<!--
  A UR5e arm built the way Universal Robots' ur_description builds it
  (urdf/ur_macro.xacro): the parameters come from the package's YAML files
  through ur_common.xacro's read_model_data (xacro.load_yaml), meshes through
  its get_mesh macros. Written for fwdkin's tests; ur_common.xacro and the
  YAML files are Universal Robots' own (see the README beside this package).
-->
<robot xmlns:xacro="http://wiki.ros.org/xacro" name="ur5e">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="kinematics_params" default="$(find ur_description)/config/ur5e/default_kinematics.yaml"/>

  <xacro:include filename="$(find ur_description)/urdf/inc/ur_common.xacro"/>

  <xacro:macro name="ur_arm" params="prefix parent *origin
      joint_limits_parameters_file kinematics_parameters_file
      physical_parameters_file visual_parameters_file
      safety_limits:=false safety_pos_margin:=0.15 safety_k_position:=20">
    <xacro:read_model_data
      joint_limits_parameters_file="${joint_limits_parameters_file}"
      kinematics_parameters_file="${kinematics_parameters_file}"
      physical_parameters_file="${physical_parameters_file}"
      visual_parameters_file="${visual_parameters_file}"
      force_abs_paths="false"/>

    <!-- A link with the package's meshes and a cylinder inertia. -->
    <xacro:macro name="arm_link" params="link mesh radius length mass rpy:='0 0 0' z:=0 *inertial_origin">
      <link name="${prefix}${link}">
        <visual>
          <origin xyz="0 0 ${z}" rpy="${rpy}"/>
          <geometry>
            <xacro:get_mesh name="${mesh}" type="visual"/>
          </geometry>
          <material name="${sec_mesh_files[mesh]['visual']['material']['name']}">
            <color rgba="${sec_mesh_files[mesh]['visual']['material']['color']}"/>
          </material>
        </visual>
        <collision>
          <origin xyz="0 0 ${z}" rpy="${rpy}"/>
          <geometry>
            <xacro:get_mesh name="${mesh}" type="collision"/>
          </geometry>
        </collision>
        <xacro:cylinder_inertial radius="${radius}" length="${length}" mass="${mass}">
          <xacro:insert_block name="inertial_origin"/>
        </xacro:cylinder_inertial>
      </link>
    </xacro:macro>

    <!-- A revolute joint placed by default_kinematics.yaml (xyz, rpy), limited by joint_limits.yaml. -->
    <xacro:macro name="arm_joint" params="joint parent child xyz rpy lower upper effort velocity">
      <joint name="${prefix}${joint}" type="revolute">
        <parent link="${prefix}${parent}"/>
        <child link="${prefix}${child}"/>
        <origin xyz="${xyz}" rpy="${rpy}"/>
        <axis xyz="0 0 1"/>
        <limit lower="${lower}" upper="${upper}" effort="${effort}" velocity="${velocity}"/>
        <xacro:if value="${safety_limits}">
          <safety_controller soft_lower_limit="${lower + safety_pos_margin}" soft_upper_limit="${upper - safety_pos_margin}" k_position="${safety_k_position}" k_velocity="0.0"/>
        </xacro:if>
        <dynamics damping="0" friction="0"/>
      </joint>
    </xacro:macro>

    <link name="${prefix}base_link"/>
    <xacro:arm_link link="base_link_inertia" mesh="base" rpy="0 0 ${pi}"
        radius="${base_inertia_radius}" length="${base_inertia_length}" mass="${base_mass}">
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="shoulder_link" mesh="shoulder" rpy="0 0 ${pi}"
        radius="${shoulder_inertia_radius}" length="${shoulder_inertia_length}" mass="${shoulder_mass}">
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="upper_arm_link" mesh="upper_arm" rpy="${pi/2} 0 ${-pi/2}" z="${shoulder_offset}"
        radius="${upperarm_inertia_radius}" length="${upperarm_inertia_length}" mass="${upper_arm_mass}">
      <origin xyz="${-0.5 * upperarm_inertia_length} 0.0 ${upper_arm_inertia_offset}" rpy="0 ${pi/2} 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="forearm_link" mesh="forearm" rpy="${pi/2} 0 ${-pi/2}" z="${elbow_offset}"
        radius="${forearm_inertia_radius}" length="${forearm_inertia_length}" mass="${forearm_mass}">
      <origin xyz="${-0.5 * forearm_inertia_length} 0.0 ${elbow_offset}" rpy="0 ${pi/2} 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="wrist_1_link" mesh="wrist_1" rpy="${pi/2} 0 0" z="${sec_mesh_files['wrist_1']['visual_offset']}"
        radius="${wrist_1_inertia_radius}" length="${wrist_1_inertia_length}" mass="${wrist_1_mass}">
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="wrist_2_link" mesh="wrist_2" z="${sec_mesh_files['wrist_2']['visual_offset']}"
        radius="${wrist_2_inertia_radius}" length="${wrist_2_inertia_length}" mass="${wrist_2_mass}">
      <origin xyz="0 0 0" rpy="0 0 0"/>
    </xacro:arm_link>
    <xacro:arm_link link="wrist_3_link" mesh="wrist_3" rpy="${pi/2} 0 0" z="${sec_mesh_files['wrist_3']['visual_offset']}"
        radius="${wrist_3_inertia_radius}" length="${wrist_3_inertia_length}" mass="${wrist_3_mass}">
      <origin xyz="0.0 0.0 ${-0.5 * wrist_3_inertia_length}" rpy="0 0 0"/>
    </xacro:arm_link>

    <joint name="${prefix}base_joint" type="fixed">
      <xacro:insert_block name="origin"/>
      <parent link="${parent}"/>
      <child link="${prefix}base_link"/>
    </joint>
    <joint name="${prefix}base_link-base_link_inertia" type="fixed">
      <parent link="${prefix}base_link"/>
      <child link="${prefix}base_link_inertia"/>
      <origin xyz="0 0 0" rpy="0 0 ${pi}"/>
    </joint>
    <xacro:arm_joint joint="shoulder_pan_joint" parent="base_link_inertia" child="shoulder_link"
        xyz="${shoulder_x} ${shoulder_y} ${shoulder_z}" rpy="${shoulder_roll} ${shoulder_pitch} ${shoulder_yaw}"
        lower="${shoulder_pan_lower_limit}" upper="${shoulder_pan_upper_limit}"
        effort="${shoulder_pan_effort_limit}" velocity="${shoulder_pan_velocity_limit}"/>
    <xacro:arm_joint joint="shoulder_lift_joint" parent="shoulder_link" child="upper_arm_link"
        xyz="${upper_arm_x} ${upper_arm_y} ${upper_arm_z}" rpy="${upper_arm_roll} ${upper_arm_pitch} ${upper_arm_yaw}"
        lower="${shoulder_lift_lower_limit}" upper="${shoulder_lift_upper_limit}"
        effort="${shoulder_lift_effort_limit}" velocity="${shoulder_lift_velocity_limit}"/>
    <xacro:arm_joint joint="elbow_joint" parent="upper_arm_link" child="forearm_link"
        xyz="${forearm_x} ${forearm_y} ${forearm_z}" rpy="${forearm_roll} ${forearm_pitch} ${forearm_yaw}"
        lower="${elbow_joint_lower_limit}" upper="${elbow_joint_upper_limit}"
        effort="${elbow_joint_effort_limit}" velocity="${elbow_joint_velocity_limit}"/>
    <xacro:arm_joint joint="wrist_1_joint" parent="forearm_link" child="wrist_1_link"
        xyz="${wrist_1_x} ${wrist_1_y} ${wrist_1_z}" rpy="${wrist_1_roll} ${wrist_1_pitch} ${wrist_1_yaw}"
        lower="${wrist_1_lower_limit}" upper="${wrist_1_upper_limit}"
        effort="${wrist_1_effort_limit}" velocity="${wrist_1_velocity_limit}"/>
    <xacro:arm_joint joint="wrist_2_joint" parent="wrist_1_link" child="wrist_2_link"
        xyz="${wrist_2_x} ${wrist_2_y} ${wrist_2_z}" rpy="${wrist_2_roll} ${wrist_2_pitch} ${wrist_2_yaw}"
        lower="${wrist_2_lower_limit}" upper="${wrist_2_upper_limit}"
        effort="${wrist_2_effort_limit}" velocity="${wrist_2_velocity_limit}"/>
    <xacro:arm_joint joint="wrist_3_joint" parent="wrist_2_link" child="wrist_3_link"
        xyz="${wrist_3_x} ${wrist_3_y} ${wrist_3_z}" rpy="${wrist_3_roll} ${wrist_3_pitch} ${wrist_3_yaw}"
        lower="${wrist_3_lower_limit}" upper="${wrist_3_upper_limit}"
        effort="${wrist_3_effort_limit}" velocity="${wrist_3_velocity_limit}"/>

    <link name="${prefix}ft_frame"/>
    <joint name="${prefix}wrist_3_link-ft_frame" type="fixed">
      <parent link="${prefix}wrist_3_link"/>
      <child link="${prefix}ft_frame"/>
      <origin xyz="0 0 0" rpy="${pi} 0 0"/>
    </joint>
    <!-- ROS-Industrial 'base': base_link to the controller's Base coordinates. -->
    <link name="${prefix}base"/>
    <joint name="${prefix}base_link-base_fixed_joint" type="fixed">
      <origin xyz="0 0 0" rpy="0 0 ${pi}"/>
      <parent link="${prefix}base_link"/>
      <child link="${prefix}base"/>
    </joint>
    <!-- ROS-Industrial 'flange' and the all-zeros 'tool0'. -->
    <link name="${prefix}flange"/>
    <joint name="${prefix}wrist_3-flange" type="fixed">
      <parent link="${prefix}wrist_3_link"/>
      <child link="${prefix}flange"/>
      <origin xyz="0 0 0" rpy="0 ${-pi/2.0} ${-pi/2.0}"/>
    </joint>
    <link name="${prefix}tool0"/>
    <joint name="${prefix}flange-tool0" type="fixed">
      <origin xyz="0 0 0" rpy="${pi/2.0} 0 ${pi/2.0}"/>
      <parent link="${prefix}flange"/>
      <child link="${prefix}tool0"/>
    </joint>
    <!-- Which calibration this model was made from. -->
    <xacro:property name="hash" value="${kinematics_hash}"/>
  </xacro:macro>

  <link name="world"/>
  <xacro:ur_arm prefix="$(arg prefix)" parent="world"
      joint_limits_parameters_file="$(find ur_description)/config/ur5e/joint_limits.yaml"
      kinematics_parameters_file="$(arg kinematics_params)"
      physical_parameters_file="$(find ur_description)/config/ur5e/physical_parameters.yaml"
      visual_parameters_file="$(find ur_description)/config/ur5e/visual_parameters.yaml">
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </xacro:ur_arm>
</robot>
