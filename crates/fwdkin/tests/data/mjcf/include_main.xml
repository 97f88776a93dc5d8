<mujoco model="include_main">
  <!-- Hand-written for fwdkin: <include> of defaults and of a body subtree. -->
  <compiler angle="radian" boundmass="0.01" boundinertia="0.001"/>
  <include file="include_defaults.xml"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <joint name="j0" class="arm"/>
      <include file="include_arm.xml"/>
    </body>
  </worldbody>
</mujoco>
