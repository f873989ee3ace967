/*
 * never_prints - robustness: a sketch that works (reads the IMU at about 100 Hz over I2C, integrates the gyro) but
 * never writes one byte on the serial port (Serial.begin() is called, nothing is printed).
 * Expected serial output: empty (0 bytes). The I2C traffic goes on all run long (6 reads every 10 ms).
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 imu(I2C_MODE, 0x6A);
float lacet;

void setup() {
  Serial.begin(115200);
  imu.begin();
}

void loop() {
  float gz = imu.readFloatGyroZ();
  float ax = imu.readFloatAccelX();
  float ay = imu.readFloatAccelY();
  float az = imu.readFloatAccelZ();
  float gx = imu.readFloatGyroX();
  float gy = imu.readFloatGyroY();
  lacet += gz * 0.01;
  (void)ax; (void)ay; (void)az; (void)gx; (void)gy;
  delay(10);
}
