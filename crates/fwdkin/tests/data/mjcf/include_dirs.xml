<mujoco model="include_dirs">
  <!-- Hand-written for fwdkin: an include inside an included file resolves against the
       main file's directory (MuJoCo picks include_leaf.xml here, not include_sub/include_leaf.xml). -->
  <compiler boundmass="0.01" boundinertia="0.001"/>
  <worldbody>
    <include file="include_sub/part.xml"/>
  </worldbody>
</mujoco>
