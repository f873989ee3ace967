/*
 * wrong_address - robustness: the course's programme (§6.3) with the IMU declared at 0x6B while the Grove board
 * answers at 0x6A (SA0 low). begin() finds nobody (no ACK, WHO_AM_I unreadable) and returns an error, so the course's
 * "Problème de connexion avec la centrale" branch runs; the loop goes on as in the course (it does not stop) and
 * reads zeros.
 * Expected serial output: "Problème de connexion avec la centrale" once, then every 500 ms the block
 * " -- Accéléromètre : --" ... with X_raw = 0 ... X_réel = 0.00 g (the library returns 0 on a bus error) and
 * likewise for the gyro. With `chip.address: 0x6B` in the scenario it works instead ("Centrale prête à fonctionner !").
 */
#define sensi_acc      488
#define sensi_gyr      70000

#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6B);

int16_t ax_brut, ay_brut, az_brut, gx_brut, gy_brut, gz_brut;

void setup() {
  Serial.begin(115200);
  if (myIMU.begin() != 0) {
    Serial.println("Problème de connexion avec la centrale");
  } else {
    Serial.println("Centrale prête à fonctionner ! ");
  }
}

void loop() {
  ax_brut = myIMU.readRawAccelX();
  ay_brut = myIMU.readRawAccelY();
  az_brut = myIMU.readRawAccelZ();
  gx_brut = myIMU.readRawGyroX();
  gy_brut = myIMU.readRawGyroY();
  gz_brut = myIMU.readRawGyroZ();

  Serial.println(" -- Accéléromètre : --");
  Serial.print(" - X_raw = "); Serial.print(ax_brut); Serial.print(" - X_réel = "); Serial.print(myIMU.readFloatAccelX(), 2); Serial.println(" g");
  Serial.print(" - Y_raw = "); Serial.print(ay_brut); Serial.print(" - Y_réel = "); Serial.print(myIMU.readFloatAccelY(), 2); Serial.println(" g");
  Serial.print(" - Z_raw = "); Serial.print(az_brut); Serial.print(" - Z_réel = "); Serial.print(myIMU.readFloatAccelZ(), 2); Serial.println(" g");
  Serial.println(" -- Gyromètre : --");
  Serial.print(" - X_raw = "); Serial.print(gx_brut); Serial.print(" - X_réel = "); Serial.print(myIMU.readFloatGyroX(), 2); Serial.println(" °/s");
  Serial.print(" - Y_raw = "); Serial.print(gy_brut); Serial.print(" - Y_réel = "); Serial.print(myIMU.readFloatGyroY(), 2); Serial.println(" °/s");
  Serial.print(" - Z_raw = "); Serial.print(gz_brut); Serial.print(" - Z_réel = "); Serial.print(myIMU.readFloatGyroZ(), 2); Serial.println(" °/s");
  Serial.println();
  delay(500);
}
