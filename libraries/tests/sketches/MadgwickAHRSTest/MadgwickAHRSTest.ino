// MadgwickAHRSTest - the course's Madgwick loop: LSM6DS3 in, roll/pitch/yaw out at a fixed 100 Hz.
#include <MadgwickAHRS.h>
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);
Madgwick filter;
Madgwick filter9;  // the 9-axis update, with a made-up magnetometer
unsigned long microsPerReading, microsPrevious;

void setup() {
  Serial.begin(115200);
  myIMU.begin();
  filter.begin(100);
  filter9.begin(100);
  microsPerReading = 1000000 / 100;
  microsPrevious = micros();
}

void loop() {
  unsigned long microsNow = micros();
  if (microsNow - microsPrevious >= microsPerReading) {
    float ax = myIMU.readFloatAccelX();
    float ay = myIMU.readFloatAccelY();
    float az = myIMU.readFloatAccelZ();
    float gx = myIMU.readFloatGyroX();
    float gy = myIMU.readFloatGyroY();
    float gz = myIMU.readFloatGyroZ();
    filter.updateIMU(gx, gy, gz, ax, ay, az);
    filter9.update(gx, gy, gz, ax, ay, az, 0.2f, 0.0f, -0.4f);
    filter9.update(gx, gy, gz, ax, ay, az, 0.0f, 0.0f, 0.0f);  // zero field: the 6-axis update

    Serial.print("Orientation: ");
    Serial.print(filter.getYaw());
    Serial.print(" ");
    Serial.print(filter.getPitch());
    Serial.print(" ");
    Serial.println(filter.getRoll());
    Serial.print(filter9.getRollRadians(), 4);
    Serial.print(" ");
    Serial.print(filter9.getPitchRadians(), 4);
    Serial.print(" ");
    Serial.println(filter9.getYawRadians(), 4);
    microsPrevious = microsPrevious + microsPerReading;
  }
}
