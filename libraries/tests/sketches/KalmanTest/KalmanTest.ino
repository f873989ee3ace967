// KalmanTest - the course's Kalman roll/pitch: accelerometer angles + gyro rates, dt from micros().
#include <Kalman.h>
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);
Kalman kalmanX;
Kalman kalmanY;
uint32_t timer;

void setup() {
  Serial.begin(115200);
  myIMU.begin();
  float ax = myIMU.readFloatAccelX(), ay = myIMU.readFloatAccelY(), az = myIMU.readFloatAccelZ();
  float roll = atan2(ay, az) * RAD_TO_DEG;
  float pitch = atan(-ax / sqrt(ay * ay + az * az)) * RAD_TO_DEG;
  kalmanX.setAngle(roll);
  kalmanY.setAngle(pitch);
  kalmanX.setQangle(0.001f);
  kalmanX.setQbias(0.003f);
  kalmanX.setRmeasure(0.03f);
  Serial.print(kalmanX.getQangle(), 4);
  Serial.print(' ');
  Serial.print(kalmanX.getQbias(), 4);
  Serial.print(' ');
  Serial.println(kalmanX.getRmeasure(), 4);
  timer = micros();
}

void loop() {
  float ax = myIMU.readFloatAccelX(), ay = myIMU.readFloatAccelY(), az = myIMU.readFloatAccelZ();
  float gx = myIMU.readFloatGyroX(), gy = myIMU.readFloatGyroY();
  float dt = (float)(micros() - timer) / 1000000;
  timer = micros();
  float roll = atan2(ay, az) * RAD_TO_DEG;
  float pitch = atan(-ax / sqrt(ay * ay + az * az)) * RAD_TO_DEG;
  float kalAngleX = kalmanX.getAngle(roll, gx, dt);
  float kalAngleY = kalmanY.getAngle(pitch, gy, dt);
  Serial.print("ROULIS:");
  Serial.print(kalAngleX);
  Serial.print(",TANGAGE:");
  Serial.print(kalAngleY);
  Serial.print(",RATE:");
  Serial.println(kalmanX.getRate());
  delay(4);
}
