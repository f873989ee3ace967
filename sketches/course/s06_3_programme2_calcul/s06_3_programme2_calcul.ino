/*
 * s06_3_programme2_calcul - cours §6.3, « deuxième programme » : valeurs brutes, valeurs de la bibliothèque (X_réel) et valeurs calculées
 * avec la sensibilité (X_calc = brute x 488 µg/LSB ; gyro x 70000 µdps/LSB). Recopié tel quel, rien à remplir.
 * Scénarios : static_flat, wedge_45, spin_36dps, shake. Valeurs attendues : sketches/README.md.
 */
#define sensi_acc      488
#define sensi_gyr      70000

#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);

int16_t ax_brut, ay_brut, az_brut, gx_brut, gy_brut, gz_brut;
float Ax,Ay,Az,Gx,Gy,Gz;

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

  float ax_biblio = myIMU.readFloatAccelX();
  float ay_biblio = myIMU.readFloatAccelY();
  float az_biblio = myIMU.readFloatAccelZ();
  float gx_biblio = myIMU.readFloatGyroX();
  float gy_biblio = myIMU.readFloatGyroY();
  float gz_biblio = myIMU.readFloatGyroZ();

  Ax = float(ax_brut) * sensi_acc / 1000000;
  Ay = float(ay_brut) * sensi_acc / 1000000;
  Az = float(az_brut) * sensi_acc / 1000000;
  Gx = float(gx_brut) * sensi_gyr / 1000000;
  Gy = float(gy_brut) * sensi_gyr / 1000000;
  Gz = float(gz_brut) * sensi_gyr / 1000000;

  Serial.println(" -- Accéléromètre : --");
  Serial.print(" - X_raw = "); Serial.print(ax_brut); Serial.print(" - X_réel = "); Serial.print(ax_biblio,2);
  Serial.print(" g"); Serial.print(" - X_calc = "); Serial.print(Ax,2); Serial.println(" g");
  Serial.print(" - Y_raw = "); Serial.print(ay_brut); Serial.print(" - Y_réel = "); Serial.print(ay_biblio,2);
  Serial.print(" g"); Serial.print(" - Y_calc = "); Serial.print(Ay,2); Serial.println(" g");
  Serial.print(" - Z_raw = "); Serial.print(az_brut); Serial.print(" - Z_réel = "); Serial.print(az_biblio,2);
  Serial.print(" g"); Serial.print(" - Z_calc = "); Serial.print(Az,2); Serial.println(" g");
  Serial.println(" -- Gyromètre : --");
  Serial.print(" - X_raw = "); Serial.print(gx_brut); Serial.print(" - X_réel = "); Serial.print(gx_biblio,2);
  Serial.print(" °/s"); Serial.print(" - X_calc = "); Serial.print(Gx,2); Serial.println(" °/s");
  Serial.print(" - Y_raw = "); Serial.print(gy_brut); Serial.print(" - Y_réel = "); Serial.print(gy_biblio,2);
  Serial.print(" °/s"); Serial.print(" - Y_calc = "); Serial.print(Gy,2); Serial.println(" °/s");
  Serial.print(" - Z_raw = "); Serial.print(gz_brut); Serial.print(" - Z_réel = "); Serial.print(gz_biblio,2);
  Serial.print(" °/s"); Serial.print(" - Z_calc = "); Serial.print(Gz,2); Serial.println(" °/s");
  Serial.println();
  Serial.println();
  delay(500);
}
