<?xml version="1.0"?>
<!-- Every xacro feature fwdkin reads, one small use each; expected/features.urdf
     is Python xacro's output for it. -->
<robot name="features" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="scale" default="2"/>
  <xacro:property name="later_user" value="${later * 2}"/>
  <xacro:property name="later" value="0.25"/>
  <xacro:property name="s" value="$(arg scale)"/>
  <xacro:property name="text" value="'quoted text'"/>
  <xacro:property name="maybe" default="1.5"/>
  <xacro:property name="maybe" default="9"/>
  <xacro:property name="gone" value="1"/>
  <xacro:property name="gone" remove="true"/>
  <xacro:macro name="setter" params="v">
    <xacro:property name="from_macro" value="${v * 3}" scope="parent"/>
    <xacro:property name="global_one" value="${v + 1}" scope="global"/>
    <xacro:property name="local_only" value="${v}"/>
  </xacro:macro>
  <xacro:setter v="2"/>
  <xacro:property name="abs_val" value="${python.abs(-3)}"/>
  <link name="base">
    <numbers a="${1.0}" b="${3/2}" c="${7//2}" d="${2**0.5}" e="${1e-5}" f="${1e16}" g="${-0.0}"
             h="${10 % 3}" i="${-7 % 3}" j="${round(2.675, 2)}" k="${int(3.9)}" l="${float(2)}"/>
    <logic a="${True}" b="${1 &lt; 2 &lt; 3}" c="${not 0}" d="${0 or 'x'}" e="${'' and 1}" f="${None}"
           g="${'a' in 'abc'}" h="${3 if s > 1 else 4}" i="${[1, 2.5, 'x']}"/>
    <strings a="${'%s'.upper() if False else 'ab'.upper()}" b="${'a_b_c'.split('_')[1]}" c="${len('four')}"
             d="${str(0.1 + 0.2)}" e="${'x' * 3}" f="${text}" g="$${not evaluated}" h="${'-'.join(['a', 'b'])}"/>
    <props a="${later_user}" b="${s * 1.5}" c="${maybe}" d="${from_macro}" e="${global_one}"
           f="${math.floor(2.5)}" g="${math.ceil(2.1)}" h="${max([3, 1, 2])}" i="${python.sorted([3, 1, 2])}"
           j="${pi}" k="${radians(90)}" l="${degrees(pi / 4)}" m="${abs_val}"/>
  </link>
  <xacro:macro name="wheel" params="side reflect:=1 *origin **extras">
    <link name="${side}_wheel">
      <xacro:insert_block name="extras"/>
    </link>
    <joint name="${side}_wheel_joint" type="continuous">
      <parent link="base"/>
      <child link="${side}_wheel"/>
      <xacro:insert_block name="origin"/>
      <axis xyz="0 ${reflect} 0"/>
    </joint>
  </xacro:macro>
  <xacro:wheel side="left">
    <origin xyz="0 0.2 0"/>
    <extras><inertial><mass value="${0.5 * s}"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></extras>
  </xacro:wheel>
  <xacro:call macro="wheel" side="right" reflect="-1">
    <origin xyz="0 -0.2 0"/>
    <extras/>
  </xacro:call>
  <xacro:unless value="${s == 2}">
    <link name="never"/>
  </xacro:unless>
  <xacro:if value="1">
    <link name="always"/>
    <joint name="always_joint" type="fixed"><parent link="base"/><child link="always"/></joint>
  </xacro:if>
</robot>
