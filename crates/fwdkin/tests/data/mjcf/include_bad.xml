<mujoco model="include_bad">
  <worldbody>
    <include file="include_bad_part.xml"/>
  </worldbody>
</mujoco>
