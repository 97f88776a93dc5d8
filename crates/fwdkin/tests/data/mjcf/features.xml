<mujoco model="features">
  <!-- Hand-written for fwdkin: every orientation form, degrees, eulerseq,
       nested defaults with class/childclass precedence, frames, joint
       anchors, ref, several joints per body, unnamed elements, sites and cameras. -->
  <compiler angle="degree" eulerseq="zyx" boundmass="0.01" boundinertia="0.001"/>
  <default>
    <joint axis="1 0 0" range="-90 90"/>
    <site pos="0 0 0.05"/>
    <default class="a">
      <joint axis="0 1 0"/>
      <site euler="0 0 30"/>
      <default class="b">
        <joint axis="0 0 1" type="slide" range="-0.5 0.5"/>
      </default>
    </default>
    <default class="c">
      <joint pos="0.1 0 0" limited="false"/>
    </default>
  </default>
  <worldbody>
    <site name="origin_site"/>
    <body name="base" pos="0.1 0.2 0.3" euler="10 20 30">
      <joint name="j_main"/>
      <site name="s_main" size="0.01"/>
      <body name="b1" pos="0 0 0.4" axisangle="1 1 0 35" childclass="a">
        <joint name="j_a"/>
        <joint name="j_a_ref" ref="15" pos="0.02 0.03 0"/>
        <site name="s_a"/>
        <camera name="cam" pos="0.1 0 0" xyaxes="0 1 0 -1 0.2 0"/>
        <frame pos="0.2 0 0" quat="0.9 0.1 0.2 0.3" childclass="b">
          <body name="b2" zaxis="1 1 1">
            <joint name="j_b"/>
            <joint name="j_c" class="c" type="hinge"/>
            <site name="s_b" class="a"/>
            <body pos="0 0.1 0" xyaxes="1 0 0 0 0 1">
              <joint class="c" axis="0 1 1" ref="-20"/>
              <site/>
              <body name="tip" pos="0.05 0 0" zaxis="0 0 -1">
                <site name="tip"/>
              </body>
            </body>
          </body>
        </frame>
      </body>
    </body>
    <body name="second" pos="1 0 0" quat="0 0 0 1">
      <joint name="slider" type="slide" axis="1 1 0" pos="3 3 3" ref="0.2"/>
    </body>
  </worldbody>
</mujoco>
