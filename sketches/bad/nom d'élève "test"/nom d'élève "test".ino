/*
 * nom d'élève "test" - a valid sketch in a folder whose name has spaces, an apostrophe, double quotes and non-ASCII
 * letters (é, è): the path must survive every tool of the bench (build, emulation, output folder names, reports)
 * without quoting errors or mangling. Strings with the same characters are printed, to check the serial path too.
 *
 * Scenario: static_flat (any).
 * Expected serial output: once "Élève : nom d'élève \"test\"" (i.e. the bytes of: Élève : nom d'élève "test"), then
 * 2 lines/s: "tangage = t° ; roulis = r° (élève « test »)" with, flat, t ≈ 0 and r ≈ 0 (±2°, seed 1); on wedge_45
 * t ≈ 45, r ≈ 0. Choice N°1.
 * Convention: choice1.
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 centrale(I2C_MODE, 0x6A);

void setup() {
  Serial.begin(115200);
  centrale.begin();
  Serial.println("Élève : nom d'élève \"test\"");
}

void loop() {
  float ax = centrale.readFloatAccelX(), ay = centrale.readFloatAccelY(), az = centrale.readFloatAccelZ();
  Serial.print("tangage = ");
  Serial.print(atan2(-ax, az) * RAD_TO_DEG, 0);
  Serial.print("° ; roulis = ");
  Serial.print(atan2(ay, sqrt(ax * ax + az * az)) * RAD_TO_DEG, 0);
  Serial.println("° (élève « test »)");
  delay(500);
}
