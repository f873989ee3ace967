<!-- The seed's three-gimbal rig (course §10.2): a base turning about the vertical (yaw, no sensor), an outer ring about X0
     (roll, potentiometer, locking knob), an inner ring about Y1 (pitch, potentiometer), the IMU plate fixed in the inner ring
     with the chip at the common centre of rotation. Joint chain yaw -> roll -> pitch, all zero when the board is flat and aligned
     with the world, so R = Rz(yaw) Rx(roll) Ry(pitch): the joint angles ARE the seed-convention Euler angles.
     Sizes: ~16 cm across, 11 cm centre height; rings are 8 mm PLA tubes (about 27 g and 21 g). -->
<mujoco model="rig">
  <include file="materials.xml"/>
  <!-- Nothing on the rig touches anything: the rings are jointed, its printed parts are visual only and the board sits
       11 cm above the table. Contact detection would only cost time (a third of each step), so it is off. -->
  <option>
    <flag contact="disable"/>
  </option>
  <worldbody>
    <light name="key" pos="0.3 -0.4 0.8" dir="-0.3 0.4 -0.8" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="-0.4 0.3 0.6" dir="0.4 -0.3 -0.6" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <geom name="table" type="plane" size="0.5 0.5 0.01" material="table"/>
    <camera name="front" pos="0.32 -0.30 0.26" xyaxes="0.68 0.73 0 -0.30 0.28 0.91"/>
    <camera name="top" pos="0 0 0.45" xyaxes="1 0 0 0 1 0"/>
    <!-- Where the video draws the world axes X0, Y0, Z0 (size: the world axes' length, the body axes'); no physics. -->
    <site name="axes0" pos="0 -0.085 0.0005" size="0.04 0.05" rgba="0 0 0 0"/>
    <!-- Fixed foot on the table. -->
    <body name="foot" pos="0 0 0">
      <geom class="part" type="cylinder" size="0.045 0.004" pos="0 0 0.004" material="pla_black"/>
      <!-- Yaw base: turns about the vertical Z0. -->
      <body name="yaw_base" pos="0 0 0.008">
        <joint name="yaw" type="hinge" axis="0 0 1" damping="0.004" frictionloss="0.002" armature="2e-5"/>
        <geom class="part" type="cylinder" size="0.035 0.004" pos="0 0 0.004" material="pla_black"/>
        <geom class="part" type="box" size="0.006 0.008 0.050" pos=" 0.084 0 0.052" material="pla_black"/>
        <geom class="part" type="box" size="0.006 0.008 0.050" pos="-0.084 0 0.052" material="pla_black"/>
        <geom class="part" type="box" size="0.090 0.008 0.004" pos="0 0 0.008" material="pla_black"/>
        <!-- Outer ring: turns about X0 (roll). Its pivots sit on the fork at x = +-0.078, height 0.102 above the base. -->
        <body name="roll_ring" pos="0 0 0.102">
          <joint name="roll" type="hinge" axis="1 0 0" damping="0.002" frictionloss="0.001" armature="1e-5"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0700 0.0000 0 0.0606 0.0350 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0606 0.0350 0 0.0350 0.0606 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0350 0.0606 0 0.0000 0.0700 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0000 0.0700 0 -0.0350 0.0606 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0350 0.0606 0 -0.0606 0.0350 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0606 0.0350 0 -0.0700 0.0000 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0700 0.0000 0 -0.0606 -0.0350 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0606 -0.0350 0 -0.0350 -0.0606 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0350 -0.0606 0 -0.0000 -0.0700 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="-0.0000 -0.0700 0 0.0350 -0.0606 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0350 -0.0606 0 0.0606 -0.0350 0"/>
          <geom class="part" material="pla_green" type="capsule" size="0.004" fromto="0.0606 -0.0350 0 0.0700 -0.0000 0"/>
          <geom class="part" type="capsule" size="0.004" fromto=" 0.070 0 0  0.080 0 0" material="metal"/>
          <geom class="part" type="capsule" size="0.004" fromto="-0.070 0 0 -0.080 0 0" material="metal"/>
          <geom name="roll_knob" class="part" type="cylinder" size="0.012 0.005" pos="0.095 0 0" zaxis="1 0 0" material="pla_blue"/>
          <geom name="pot_pitch_board" class="part" type="box" size="0.010 0.002 0.012" pos="0 0.082 0" material="pcb"/>
          <!-- Inner ring: turns about Y1 (pitch), carried by the outer ring at y = +-0.055. -->
          <body name="pitch_ring" pos="0 0 0">
            <joint name="pitch" type="hinge" axis="0 1 0" damping="0.002" frictionloss="0.001" armature="1e-5"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0550 0.0000 0 0.0476 0.0275 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0476 0.0275 0 0.0275 0.0476 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0275 0.0476 0 0.0000 0.0550 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0000 0.0550 0 -0.0275 0.0476 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0275 0.0476 0 -0.0476 0.0275 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0476 0.0275 0 -0.0550 0.0000 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0550 0.0000 0 -0.0476 -0.0275 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0476 -0.0275 0 -0.0275 -0.0476 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0275 -0.0476 0 -0.0000 -0.0550 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="-0.0000 -0.0550 0 0.0275 -0.0476 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0275 -0.0476 0 0.0476 -0.0275 0"/>
          <geom class="part" material="pla_blue" type="capsule" size="0.004" fromto="0.0476 -0.0275 0 0.0550 -0.0000 0"/>
            <geom class="part" type="capsule" size="0.003" fromto="0  0.055 0 0  0.066 0" material="metal"/>
            <geom class="part" type="capsule" size="0.003" fromto="0 -0.055 0 0 -0.066 0" material="metal"/>
            <!-- IMU plate across the inner ring; the board's chip is at the centre of rotation. -->
            <geom name="plate" class="part" type="box" size="0.055 0.012 0.0015" pos="0 0 -0.0037" material="pla_blue"/>
            <body name="board" pos="0 0 -0.00203">
              <include file="board.xml"/>
            </body>
          </body>
        </body>
      </body>
      <geom name="pot_roll_board" class="part" type="box" size="0.002 0.010 0.012" pos="-0.094 0 0.110" material="pcb"/>
    </body>
  </worldbody>
  <equality>
    <!-- The knob: when active, roll is held at polycoef[0] (set by the driver to the angle at which it is locked). -->
    <joint name="roll_lock" joint1="roll" polycoef="0 0 0 0 0" active="false" solref="0.002 1"/>
  </equality>
  <actuator>
    <general name="yaw_servo" class="servo" joint="yaw" gainprm="3" biasprm="0 -3 -0.08"/>
    <general name="roll_servo" class="servo" joint="roll" gainprm="2" biasprm="0 -2 -0.05"/>
    <general name="pitch_servo" class="servo" joint="pitch" gainprm="1" biasprm="0 -1 -0.025"/>
  </actuator>
  <include file="sensors.xml"/>
</mujoco>
