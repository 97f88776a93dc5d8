<mujoco model="humanoid_ball">
  <!-- Hand-written for fwdkin: a free root and ball joints (MuJoCo qpos: free = x y z qw qx qy qz, ball = qw qx qy qz). -->
  <compiler boundmass="0.01" boundinertia="0.001"/>
  <worldbody>
    <body name="torso" pos="0 0 1.2">
      <freejoint name="root"/>
      <site name="chest" pos="0 0 0.2"/>
      <body name="upper_arm" pos="0 0.2 0.2">
        <joint name="shoulder" type="ball" pos="0 -0.02 0"/>
        <body name="lower_arm" pos="0 0.3 0" euler="0 0 20">
          <joint name="elbow" axis="0 0 1" range="-120 0"/>
          <site name="hand" pos="0 0.25 0"/>
        </body>
      </body>
      <body name="thigh" pos="0 -0.1 -0.3">
        <joint name="hip" type="ball"/>
        <body name="shin" pos="0 0 -0.4">
          <joint name="knee" axis="0 1 0" range="0 150"/>
          <site name="foot" pos="0 0 -0.4"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
