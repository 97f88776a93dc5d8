<mujoco>
  <body name="leaf_in_main_dir" pos="0.5 0 0"/>
</mujoco>
