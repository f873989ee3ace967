<!-- The board lying flat on the table (course §5): a hand-held carriage slides it along X0 and Y0 and turns it about the
     vertical, for the spin (§5.2), shake (§5.1) and translation (§10.6) experiments. The carriage is driven by servos on the
     joints x, y (slides, metres) and yaw (hinge, degrees); the board is flat, so body = world when all joints are zero. -->
<mujoco model="table">
  <include file="materials.xml"/>
  <worldbody>
    <light name="key" pos="0.3 -0.4 0.8" dir="-0.3 0.4 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-0.4 0.3 0.6" dir="0.4 -0.3 -0.6" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="table" type="plane" size="0.6 0.6 0.01" material="table"/>
    <camera name="front" pos="0.11 -0.11 0.09" xyaxes="0.71 0.71 0 -0.36 0.36 0.86"/>
    <camera name="top" pos="0 0 0.35" xyaxes="1 0 0 0 1 0"/>
    <!-- Where the video draws the world axes X0, Y0, Z0 (size: the world axes' length, the body axes'); no physics. -->
    <site name="axes0" pos="-0.01 -0.045 0.0005" size="0.018 0.032" rgba="0 0 0 0"/>
    <body name="carriage_x" pos="0 0 0">
      <inertial pos="0 0 0" mass="0.005" diaginertia="1e-7 1e-7 1e-7"/>
      <joint name="x" type="slide" axis="1 0 0" damping="0.5" armature="0.05"/>
      <body name="carriage_y" pos="0 0 0">
        <inertial pos="0 0 0" mass="0.005" diaginertia="1e-7 1e-7 1e-7"/>
        <joint name="y" type="slide" axis="0 1 0" damping="0.5" armature="0.05"/>
        <body name="carriage" pos="0 0 0">
          <joint name="yaw" type="hinge" axis="0 0 1" damping="0.001" frictionloss="0.0005" armature="1e-5"/>
          <!-- A thin felt pad under the board (visual) and the board itself on top of it. -->
          <geom name="pad" class="part" type="box" size="0.024 0.014 0.0005" pos="0 0 0.0005" material="pla_black"/>
          <body name="board" pos="0 0 0.001">
            <include file="board.xml"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="x_servo" class="servo" joint="x" gainprm="400" biasprm="0 -400 -10"/>
    <general name="y_servo" class="servo" joint="y" gainprm="400" biasprm="0 -400 -10"/>
    <general name="yaw_servo" class="servo" joint="yaw" gainprm="0.5" biasprm="0 -0.5 -0.01"/>
  </actuator>
  <include file="sensors.xml"/>
</mujoco>
