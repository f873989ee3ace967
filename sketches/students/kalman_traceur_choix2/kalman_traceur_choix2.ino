/*
 * kalman_traceur_choix2 - Kalman filter per axis (TKJ "Kalman.h") on the course's choice N°2 accelerometer angles
 * (roll = atan2(ay, az), pitch = atan2(-ax, sqrt(ay² + az²)), pitch limited to ±90° so the roll may use the full
 * ±180°), gyro X for roll and gyro Y for pitch, dt from micros(), loop as fast as it goes (no scheduler: dt is
 * measured, which is what the Kalman filter needs). When the accelerometer roll jumps across ±180° the filter is reset
 * to it instead of sweeping through 0. Plotter output at about 20 Hz:
 * "kalRoll:…,kalPitch:…,accRoll:…,accPitch:…". Gyro offsets: 300 samples at start.
 *
 * Scenarios: verification_table, rig_sweep, shake, translation, gimbal_lock.
 * A correct run prints:
 *   - static_flat: all four ≈ 0 (kal* smoother than acc*)
 *   - verification_table: roll steps ±45/±60/±90, pitch steps ±45/±90 (at pitch ±90 ay ≈ az ≈ 0: the choice-2 roll is
 *     undefined and accRoll jumps; kalRoll follows with its lag)
 *   - shake (3 g peaks along X at 5 Hz): accPitch swings by ±72° (atan 3), kalPitch by ≈ ±11° (1D model of the
 *     default tuning at this loop's ≈ 3-4 ms); translation (0.15 g at 0.5 Hz): accPitch ±8.6°, kalPitch ≈ ±8° (the
 *     default tuning trusts the accelerometer at 0.5 Hz)
 *   - gimbal_lock (rig roll 110°, pitch -20°: f = g(-0.117, 0.940, -0.321)): choice 2's roll atan2(ay, az) goes on
 *     past 90° to ≈ 109° and its pitch reads ≈ 6.7° (choice 2 decomposes the same attitude as Ry·Rx, not Rx·Ry)
 * Convention: choice2.
 */
#include <Wire.h>
#include <LSM6DS3.h>
#include <Kalman.h>

LSM6DS3 imu(I2C_MODE, 0x6A);
Kalman kalX, kalY;
float biasX = 0, biasY = 0;
unsigned long lastMicros, lastPrint;

void readAccAngles(float &roll, float &pitch) {
  float ax = imu.readFloatAccelX(), ay = imu.readFloatAccelY(), az = imu.readFloatAccelZ();
  roll = atan2(ay, az) * RAD_TO_DEG;
  pitch = atan2(-ax, sqrt(ay * ay + az * az)) * RAD_TO_DEG;
}

void setup() {
  Serial.begin(115200);
  imu.begin();
  for (int i = 0; i < 300; i++) {
    biasX += imu.readFloatGyroX();
    biasY += imu.readFloatGyroY();
  }
  biasX /= 300;
  biasY /= 300;
  float r, p;
  readAccAngles(r, p);
  kalX.setAngle(r);
  kalY.setAngle(p);
  lastMicros = micros();
}

void loop() {
  float accRoll, accPitch;
  readAccAngles(accRoll, accPitch);
  float rateX = imu.readFloatGyroX() - biasX;
  float rateY = imu.readFloatGyroY() - biasY;
  unsigned long now = micros();
  float dt = (now - lastMicros) / 1000000.0;
  lastMicros = now;

  static float kalRoll = 0, kalPitch = 0;
  if ((accRoll < -90 && kalRoll > 90) || (accRoll > 90 && kalRoll < -90)) {
    kalX.setAngle(accRoll);
    kalRoll = accRoll;
  } else {
    kalRoll = kalX.getAngle(accRoll, rateX, dt);
  }
  kalPitch = kalY.getAngle(accPitch, rateY, dt);

  if (millis() - lastPrint >= 50) {
    lastPrint = millis();
    Serial.print("kalRoll:"); Serial.print(kalRoll);
    Serial.print(",kalPitch:"); Serial.print(kalPitch);
    Serial.print(",accRoll:"); Serial.print(accRoll);
    Serial.print(",accPitch:"); Serial.println(accPitch);
  }
}
