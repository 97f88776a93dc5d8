<mujoco model="m">
  <worldbody>
    <body name="b">
      <joint name="j" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="1.7976931348623157e308 0 0 -0.1 0 0" size="0.05"/>
    </body>
  </worldbody>
</mujoco>
