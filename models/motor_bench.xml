<!-- Motor bench (course §5.2): the board screwed flat on a disc on a vertical motor shaft, chip on the axis, 0-500 rpm.
     The shaft joint is called yaw (rotation about Z0); the motor's speed loop is the servo in velocity mode. -->
<mujoco model="motor_bench">
  <include file="materials.xml"/>
  <worldbody>
    <light name="key" pos="0.3 -0.4 0.8" dir="-0.3 0.4 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-0.4 0.3 0.6" dir="0.4 -0.3 -0.6" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="table" type="plane" size="0.5 0.5 0.01" material="table"/>
    <camera name="front" pos="0.15 -0.15 0.19" xyaxes="0.71 0.71 0 -0.45 0.45 0.77"/>
    <camera name="top" pos="0 0 0.40" xyaxes="1 0 0 0 1 0"/>
    <!-- Where the video draws the world axes X0, Y0, Z0 (size: the world axes' length, the body axes'); no physics. -->
    <site name="axes0" pos="-0.034 -0.034 0.0062" size="0.03 0.032" rgba="0 0 0 0"/>
    <body name="motor" pos="0 0 0">
      <geom class="part" type="box" size="0.040 0.040 0.003" pos="0 0 0.003" material="pla_black"/>
      <geom class="part" type="cylinder" size="0.021 0.025" pos="0 0 0.031" material="metal"/>
      <body name="shaft" pos="0 0 0.056">
        <joint name="yaw" type="hinge" axis="0 0 1" damping="1e-5" armature="2e-6"/>
        <geom class="part" type="cylinder" size="0.0025 0.006" pos="0 0 0.006" material="metal"/>
        <geom name="disc" class="part" type="cylinder" size="0.030 0.002" pos="0 0 0.012" material="pla_blue"/>
        <body name="board" pos="0 0 0.014">
          <include file="board.xml"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general name="yaw_servo" class="servo" joint="yaw" gainprm="0.2" biasprm="0 -0.2 -0.005"/>
  </actuator>
  <include file="sensors.xml"/>
</mujoco>
