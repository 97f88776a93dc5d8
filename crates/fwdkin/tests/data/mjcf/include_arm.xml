<mujoco>
  <body name="forearm" pos="0.3 0 0" quat="0.7071068 0 0.7071068 0">
    <joint name="j1" class="arm" pos="0 0 -0.1"/>
    <site name="wrist" pos="0 0 0.2"/>
  </body>
</mujoco>
