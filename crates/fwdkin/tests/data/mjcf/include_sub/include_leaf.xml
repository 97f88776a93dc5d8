<mujoco>
  <body name="leaf_in_sub_dir" pos="0 0.5 0"/>
</mujoco>
