<mujoco>
  <body name="part" pos="0 0 1">
    <joint name="jp" axis="0 1 0"/>
    <include file="include_leaf.xml"/>
  </body>
</mujoco>
