<mujoco>
  <body name="b">
    <joint name="j" axis="0 0 x"/>
  </body>
</mujoco>
