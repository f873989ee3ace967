/*
 * lcd_madgwick_couleur - Madgwick roll and pitch on the Grove LCD RGB, the backlight fading from green (level) to red
 * (tilted by 90° or more): tilt = acos(cos(roll)·cos(pitch)) (the angle between the board's Z and the vertical),
 * red = 255·tilt/90, green = 255 - red, blue 0. Madgwick at 100 Hz (begin(100), micros() deadline += 10 ms), gyro
 * offsets calibrated (300 samples, any tilt); the LCD is rewritten every 250 ms (its I2C writes take ≈ 8 ms, which the
 * scheduler absorbs: they run between two updates). Serial: "Roll: r Pitch: p Yaw: y" every 250 ms.
 *
 * LCD: label left-aligned in columns 0-5, dtostrf(value, 7, 1) in columns 6-12, 3 spaces:
 *   "Roll      0.0   " / "Pitch    45.0   "
 *
 * Scenarios: wedge_45 / wedge_60 / wedge_90, rig_sweep, verification_table, static_flat.
 * A correct run shows:
 *   - static_flat: Roll ≈ 0, Pitch ≈ 0, backlight (0, 255, 0)
 *   - wedge_45: Pitch converges to ≈ 45 within ≈ 4 s (2β = 11.5 °/s from level), Roll ≈ 0, tilt 45° -> backlight
 *     ≈ (127, 128, 0); wedge_60 -> ≈ (170, 85, 0); wedge_90 -> (255, 0, 0)
 *   - Yaw on the serial line: ≈ 180 at rest (getYaw's +180)
 *   Tolerance ±2° on the angles (seed 1), ±3 on each colour byte per degree of angle error.
 * Convention: madgwick.
 */
#include "Wire.h"
#include "LSM6DS3.h"
#include "MadgwickAHRS.h"
#include "rgb_lcd.h"

LSM6DS3 imu(I2C_MODE, 0x6A);
Madgwick madgwick;
rgb_lcd lcd;

float bx, by, bz;
unsigned long next_us, last_lcd;

void setup() {
  Serial.begin(115200);
  lcd.begin(16, 2);
  imu.begin();
  lcd.print("Calibrating...");
  for (int i = 0; i < 300; i++) {
    bx += imu.readFloatGyroX();
    by += imu.readFloatGyroY();
    bz += imu.readFloatGyroZ();
  }
  bx /= 300; by /= 300; bz /= 300;
  lcd.clear();
  madgwick.begin(100);
  next_us = micros();
}

void loop() {
  if ((long)(micros() - next_us) >= 0) {
    next_us += 10000;
    madgwick.updateIMU(imu.readFloatGyroX() - bx, imu.readFloatGyroY() - by, imu.readFloatGyroZ() - bz,
                       imu.readFloatAccelX(), imu.readFloatAccelY(), imu.readFloatAccelZ());
  }
  if (millis() - last_lcd >= 250) {
    last_lcd = millis();
    float roll = madgwick.getRoll();
    float pitch = madgwick.getPitch();
    showLine(0, "Roll", roll);
    showLine(1, "Pitch", pitch);
    float tilt = degrees(acos(cos(radians(roll)) * cos(radians(pitch))));
    int red = constrain((int)(255 * tilt / 90), 0, 255);
    lcd.setRGB(red, 255 - red, 0);
    Serial.print("Roll: "); Serial.print(roll, 1);
    Serial.print(" Pitch: "); Serial.print(pitch, 1);
    Serial.print(" Yaw: "); Serial.println(madgwick.getYaw(), 1);
  }
}

void showLine(uint8_t row, const char *label, float value) {
  char buf[17];
  char num[8];
  dtostrf(value, 7, 1, num);
  snprintf(buf, sizeof(buf), "%-6s%s   ", label, num);
  lcd.setCursor(0, row);
  lcd.print(buf);
}
