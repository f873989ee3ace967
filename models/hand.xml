<!-- The board held in a hand (issue: sim vs real): a free body, the hand with the board in its palm, that can take any
     orientation and position (no gimbal: recorded hand motion passes roll +-90 deg, where a three-hinge mount locks).
     The body's frame is the chip's: origin at the sensing point, axes X_IMU, Y_IMU, Z_IMU, so the free joint's position is
     the chip's position and its orientation the board's. The pose servo (sim/pose.h) drives it along a pose reference by
     computed torque; nothing touches anything (the floor is visual). -->
<mujoco model="hand">
  <include file="materials.xml"/>
  <option>
    <flag contact="disable"/>
  </option>
  <asset>
    <material name="skin" rgba="0.87 0.70 0.58 1"/>
  </asset>
  <worldbody>
    <light name="key" pos="0.3 -0.4 2.0" dir="-0.3 0.4 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-0.4 0.3 1.8" dir="0.4 -0.3 -0.6" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 0.01" material="table"/>
    <camera name="front" mode="targetbody" target="hand" pos="0.25 -0.25 1.18"/>
    <camera name="top" mode="targetbody" target="hand" pos="0.001 0 1.6"/>
    <!-- Where the video draws the world axes X0, Y0, Z0 (size: the world axes' length, the body axes'); no physics. -->
    <site name="axes0" pos="0.08 -0.08 0.95" size="0.04 0.07" rgba="0 0 0 0"/>
    <body name="hand" pos="0 0 1">
      <freejoint name="hand"/>
      <!-- A palm-sized block under the board (0.35 kg), and the board on it with its chip at this body's origin. -->
      <geom name="palm" class="part" type="box" size="0.045 0.04 0.012" pos="0 0 -0.0152" mass="0.35" material="skin"/>
      <body name="board" pos="0 0 -0.00203">
        <include file="board.xml"/>
      </body>
    </body>
  </worldbody>
  <include file="sensors.xml"/>
</mujoco>
