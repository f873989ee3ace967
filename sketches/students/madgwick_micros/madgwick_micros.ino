/*
 * madgwick_micros - Madgwick filter (Arduino MadgwickAHRS, course §11.4) run at exactly the rate given to begin():
 * filter.begin(100) and a micros() scheduler that calls updateIMU() every 10,000 µs (the deadline advances by exactly
 * one period, so the filter's fixed step 1/100 s matches real time; one pass = 6 I2C reads ≈ 2.7 ms + the update
 * ≈ 1.4 ms < 10 ms). Gyro offsets calibrated at start (400 samples, board still, any tilt); accelerometer not
 * calibrated. Prints 10 lines/s: "Roll: r Pitch: p Yaw: y" (degrees, getRoll/getPitch/getYaw).
 *
 * Scenarios: wedge_45 / 60 / 75, spin_36dps, rig_sweep, static_flat.
 * A correct run prints:
 *   - wedge_45 (f = g(-sin45°, 0, cos45°)): the filter starts level and converges at 2β = 0.2 rad/s = 11.5 °/s, so
 *     Pitch climbs from 0 to ≈ 45 within ≈ 4 s of the first update, then Roll ≈ 0, Pitch ≈ 45, Yaw ≈ 180 (getYaw adds
 *     180°; the correction is a pure tilt, yaw stays 0 + 180). Tolerance ±2° (seed 1, uncalibrated accel bias).
 *   - wedge_60 / wedge_75: Pitch ≈ 60 / 75 after ≈ 5 / 7 s.
 *   - spin_36dps: Yaw from 180 to 360 (≡ 0: the +180 puts the end of the half turn on the wrap, compare modulo 360),
 *     ±2° on seed 1; Roll ≈ Pitch ≈ 0.
 *   - rig_sweep: single-axis moves read as the rig's joints (zyx equals the course convention for one axis); the
 *     combined moves differ from the course's R = Rz·Rx·Ry by the convention only (use convention: madgwick).
 *   - static_flat: Roll, Pitch ≈ 0 for 10 min (the accelerometer holds the tilt); Yaw drifts with the residual gyro
 *     offset (≈ 0.005 °/s: a few degrees in 10 min).
 * Convention: madgwick.
 */
#include <Wire.h>
#include <LSM6DS3.h>
#include <MadgwickAHRS.h>

const unsigned long PERIOD_US = 10000;   // 100 Hz, the value given to begin()

LSM6DS3 imu(I2C_MODE, 0x6A);
Madgwick filter;
float gyroOffset[3];
unsigned long nextUpdate;
uint8_t printCount = 0;

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) {
    Serial.println("IMU error");
    while (true) {}
  }
  calibrateGyro(400);
  filter.begin(1000000.0 / PERIOD_US);
  nextUpdate = micros();
}

void loop() {
  unsigned long now = micros();
  if ((long)(now - nextUpdate) < 0) return;
  nextUpdate += PERIOD_US;

  float gx = imu.readFloatGyroX() - gyroOffset[0];
  float gy = imu.readFloatGyroY() - gyroOffset[1];
  float gz = imu.readFloatGyroZ() - gyroOffset[2];
  float ax = imu.readFloatAccelX();
  float ay = imu.readFloatAccelY();
  float az = imu.readFloatAccelZ();
  filter.updateIMU(gx, gy, gz, ax, ay, az);

  if (++printCount >= 10) {
    printCount = 0;
    Serial.print("Roll: ");
    Serial.print(filter.getRoll(), 1);
    Serial.print(" Pitch: ");
    Serial.print(filter.getPitch(), 1);
    Serial.print(" Yaw: ");
    Serial.println(filter.getYaw(), 1);
  }
}

void calibrateGyro(int samples) {
  for (int i = 0; i < samples; i++) {
    gyroOffset[0] += imu.readFloatGyroX();
    gyroOffset[1] += imu.readFloatGyroY();
    gyroOffset[2] += imu.readFloatGyroZ();
  }
  for (int k = 0; k < 3; k++) gyroOffset[k] /= samples;
}
