<!-- Noise-free MuJoCo sensors at the chip. Order matters: sim/world.cc reads them by name. -->
<mujoco>
  <sensor>
    <accelerometer name="imu_acc" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
  </sensor>
</mujoco>
