<mujoco model="ur5e">
  <!-- MuJoCo Menagerie universal_robots_ur5e/ur5e.xml (BSD-3-Clause), mesh geoms replaced by spheres, mesh assets removed, inertials dropped. -->
  <compiler angle="radian" meshdir="assets" autolimits="true"/>

  <default>
    <joint axis="0 1 0" range="-6.28319 6.28319"/>
    <position ctrlrange="-6.2831 6.2831"/>

    <default class="visual">
      <geom type="sphere" size="0.03" contype="0" conaffinity="0" group="2"/>
    </default>
    <default class="collision">
      <geom type="capsule" group="3"/>
      <default class="eef_collision">
        <geom type="cylinder"/>
      </default>
    </default>
    <default class="size3">
      <joint armature="0.1" damping="200"/>
      <position kp="3500" forcerange="-150 150"/>
      <default class="size3_limited">
        <joint range="-3.1415 3.1415"/>
        <position ctrlrange="-3.1415 3.1415"/>
      </default>
    </default>
    <default class="size1">
      <joint armature="0.1" damping="15"/>
      <position kp="3000" forcerange="-28 28"/>
    </default>
  </default>

  <asset>
    <material name="black" specular="0.5" shininess="0.25" rgba="0.033 0.033 0.033 1"/>
    <material name="urblue" specular="0.5" shininess="0.25" rgba="0.49 0.678 0.8 1"/>
  </asset>

  <worldbody>
    <light name="spotlight" mode="targetbodycom" target="wrist_2_link" pos="0 -1 2"/>
    <body name="base" quat="1 0 0 1">
      <geom material="black" class="visual"/>
      <body name="shoulder_link" pos="0 0 0.163">
        <joint name="shoulder_pan_joint" class="size3" axis="0 0 1"/>
        <geom material="urblue" class="visual"/>
        <geom class="collision" size="0.06 0.06" pos="0 0 -0.04"/>
        <body name="upper_arm_link" pos="0 0.138 0" quat="1 0 1 0">
          <joint name="shoulder_lift_joint" class="size3"/>
          <geom class="collision" pos="0 -0.04 0" quat="1 1 0 0" size="0.06 0.06"/>
          <geom class="collision" size="0.05 0.2" pos="0 0 0.2"/>
          <body name="forearm_link" pos="0 -0.131 0.425">
            <joint name="elbow_joint" class="size3_limited"/>
            <geom class="collision" pos="0 0.08 0" quat="1 1 0 0" size="0.055 0.06"/>
            <body name="wrist_1_link" pos="0 0 0.392" quat="1 0 1 0">
              <joint name="wrist_1_joint" class="size1"/>
              <geom class="collision" pos="0 0.05 0" quat="1 1 0 0" size="0.04 0.07"/>
              <body name="wrist_2_link" pos="0 0.127 0">
                <joint name="wrist_2_joint" axis="0 0 1" class="size1"/>
                <geom class="collision" size="0.04 0.06" pos="0 0 0.04"/>
                <body name="wrist_3_link" pos="0 0 0.1">
                  <joint name="wrist_3_joint" class="size1"/>
                  <geom class="eef_collision" pos="0 0.08 0" quat="1 1 0 0" size="0.04 0.02"/>
                  <site name="attachment_site" pos="0 0.1 0" quat="-1 1 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <keyframe>
    <key name="home" qpos="-1.5708 -1.5708 1.5708 -1.5708 -1.5708 0"/>
  </keyframe>
</mujoco>
