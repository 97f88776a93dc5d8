<mujoco model="orientations">
  <!-- Hand-written for fwdkin: every orientation form on bodies, sites, cameras and frames,
       in radians with an extrinsic eulerseq, non-unit quaternions and axes. -->
  <compiler angle="radian" eulerseq="XZY" boundmass="0.01" boundinertia="0.001"/>
  <worldbody>
    <body name="q" pos="0.1 0 0" quat="2 0.3 -0.4 1">
      <joint name="jq" axis="1 2 3" pos="0.01 0.02 0.03"/>
      <site name="q_euler" pos="0 0.1 0" euler="0.3 -1.2 2.0"/>
      <camera name="q_zaxis" pos="0 0 0.1" zaxis="0 0 -1"/>
      <body name="aa" pos="0 0.2 0" axisangle="0 2 0 -2.5">
        <joint name="jaa" type="slide" axis="0 1 1"/>
        <site name="aa_z" zaxis="1 -2 0.5"/>
        <frame euler="1 2 3" pos="0.1 0.1 0.1">
          <frame xyaxes="0 0 1 1 1 0">
            <body name="xy" pos="0.3 0 0" xyaxes="1 1 0 -1 2 0.5">
              <joint name="jxy1" axis="0 0 1" pos="0.1 0 0" range="-1 1"/>
              <joint name="jxy2" axis="1 0 0" pos="0 0.1 0" ref="0.3"/>
              <joint name="jxy3" type="slide" axis="0 1 0"/>
              <site name="xy_site" pos="0.05 0.05 0.05" axisangle="1 1 1 0.7"/>
            </body>
          </frame>
        </frame>
      </body>
    </body>
  </worldbody>
</mujoco>
