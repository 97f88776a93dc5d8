<mujoco model="cycle">
  <include file="cycle_b.xml"/>
</mujoco>
