<mujoco model="arm">
  <worldbody>
    <body name="upper" pos="0 0 1">
      <joint name="shoulder" axis="0 0 0"/>
      <body name="fore" pos="0.5 0 0">
        <joint name="elbow" type="twist"/>
        <site name="tip" pos="0.4 nan 0"/>
      </body>
    </body>
    <body name="upper" pos="0 1 0">
      <joint name="shoulder" range="1 -1" limited="true"/>
      <geom type="mesh" mesh="missing"/>
    </body>
  </worldbody>
</mujoco>
