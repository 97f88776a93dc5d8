<mujoco>
  <worldbody>
    <include file="cycle_a.xml"/>
  </worldbody>
</mujoco>
