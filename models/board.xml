<!-- The Grove IMU 6DOF board (20 x 40 mm, 1.6 mm PCB) with the LSM6DS3 at its centre. Included inside the body that carries it.
     Body frame: origin at the centre of the PCB's bottom face, axes = the chip's X_IMU, Y_IMU, Z_IMU (X along the long side).
     The site "imu" is the chip's sensing point; the accelerometer, gyro and framequat sensors sit on it. -->
<mujoco>
  <geom name="pcb" class="board" type="box" size="0.020 0.010 0.0008" pos="0 0 0.0008"/>
  <geom name="chip" class="board" type="box" size="0.00125 0.0015 0.00043" pos="0 0 0.00203" material="chip" contype="0" conaffinity="0"/>
  <geom name="grove_connector" class="board" type="box" size="0.0025 0.004 0.003" pos="-0.015 0 0.0046" material="connector" density="1200" contype="0" conaffinity="0"/>
  <site name="imu" pos="0 0 0.00203" size="0.002" rgba="1 0.2 0.2 1"/>
</mujoco>
