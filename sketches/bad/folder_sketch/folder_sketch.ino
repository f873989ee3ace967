/*
 * folder_sketch - a sketch as the IDE keeps a multi-file project: this main tab (folder_sketch.ino), a second tab
 * affichage.ino (the IDE appends the other .ino tabs to the main one, in alphabetical order, before compiling them as
 * ONE translation unit - so affichage.ino may use this tab's globals and vice versa), a header conversion.h and its
 * conversion.cpp (compiled separately, like a library file, and linked).
 * The accelerometer's roll/pitch (choice N°1) computed in conversion.cpp, printed by affichage.ino.
 *
 * Scenarios: wedge_45, static_flat, verification_table.
 * Expected serial output, 5 lines/s: "[folder_sketch] roll=r pitch=p" (1 decimal):
 *   static_flat -> roll ≈ 0, pitch ≈ 0; wedge_45 (f = g(-sin45°, 0, cos45°)) -> roll ≈ 0, pitch ≈ 45;
 *   ±2° on seed 1 (no accelerometer calibration).
 * Convention: choice1.
 */
#include "LSM6DS3.h"
#include "Wire.h"
#include "conversion.h"

LSM6DS3 imu(I2C_MODE, 0x6A);
Angles derniers;   // read by affichage.ino

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) Serial.println("IMU absente");
}

void loop() {
  derniers = anglesChoix1(imu.readFloatAccelX(), imu.readFloatAccelY(), imu.readFloatAccelZ());
  afficherAngles();
  delay(200);
}
