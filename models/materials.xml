<!-- Shared look and physics defaults for every imubench model (included by rig.xml, wedge.xml, table.xml, motor_bench.xml). -->
<mujoco>
  <compiler angle="degree" autolimits="true"/>
  <!-- 1 ms steps, standard gravity, MuJoCo's semi-implicit Euler. Euler integrates joint damping implicitly, and the
       motion driver turns each servo's velocity gain into joint damping while it drives the joint, so the servos are
       stable at every timestep a scenario accepts (tests/test_physics.cc runs 0.1 to 5 ms). The implicit integrator gave
       the same truth within 0.03 deg on rig_sweep at 1.7 times the cost per step (the derivatives of the rig's
       Coriolis terms). -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.80665"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.78 0.74 0.66" rgb2="0.72 0.68 0.60" width="256" height="256"/>
    <material name="table" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="pla_black" rgba="0.12 0.12 0.13 1"/>
    <material name="pla_green" rgba="0.20 0.70 0.25 1"/>
    <material name="pla_blue" rgba="0.15 0.45 0.90 1"/>
    <material name="pla_grey" rgba="0.55 0.55 0.58 1"/>
    <material name="pcb" rgba="0.10 0.55 0.25 1"/>
    <material name="chip" rgba="0.08 0.08 0.08 1"/>
    <material name="connector" rgba="0.92 0.92 0.90 1"/>
    <material name="metal" rgba="0.70 0.70 0.72 1" reflectance="0.2"/>
  </asset>
  <default>
    <!-- Printed parts: PLA, 1240 kg/m3. Visual only unless a model enables contact. -->
    <default class="part">
      <geom contype="0" conaffinity="0" density="1240" material="pla_grey"/>
    </default>
    <!-- The Grove IMU 6DOF board: FR4 PCB (1850 kg/m3). Collides with everything. -->
    <default class="board">
      <geom contype="1" conaffinity="1" density="1850" material="pcb" friction="0.5 0.005 0.0001"/>
    </default>
    <!-- Joint servos: force = kp (q_ref - q) + kv (qdot_ref - qdot). The motion driver reads kp = gainprm[0] and
         kv = -biasprm[2] from here and switches a joint between position, velocity and free modes at run time. -->
    <default class="servo">
      <general gaintype="fixed" biastype="affine" gainprm="20" biasprm="0 -20 -0.4"/>
    </default>
  </default>
</mujoco>
