/*
 * acc_traceur_choix2 - angles de l'accéléromètre, choix N°2 du cours (tangage puis roulis, §8.2 et annexe §18.2),
 * affichés pour le traceur série de l'IDE (« roulis:…,tangage:… », 9600 bauds, 20 lignes par seconde) :
 *   roulis = atan2(ay, az)                        (]-180°, 180°])
 *   tangage = atan2(-ax, racine(ay² + az²))       ([-90°, 90°] ; signe moins de l'annexe §18.2.5 - le §8.2 l'oublie)
 * Pas d'étalonnage. Moyenne glissante sur 4 lectures pour lisser la courbe.
 *
 * Scénarios : wedge_45 / wedge_60 / wedge_75, verification_table, translation, shake.
 * Un bon run affiche :
 *   - static_flat : roulis ≈ 0, tangage ≈ 0
 *   - wedge_45 : f = g(-sin45°, 0, cos45°) -> roulis = atan2(0, cos45) ≈ 0, tangage = atan2(sin45, cos45) ≈ 45
 *   - wedge_60 / wedge_75 -> tangage ≈ 60 / 75, roulis ≈ 0
 *   - wedge_90 : ay ≈ az ≈ 0 -> roulis = atan2(bruit, bruit) n'est pas défini (valeurs au hasard), tangage ≈ 90
 *   - verification_table : roulis seul ±45/±60/±90 -> roulis ≈ ±45/±60/±90, tangage ≈ 0 ;
 *     tangage seul ±45 -> tangage ≈ ±45 ; tangage ±90 -> tangage ≈ ±90 et roulis indéfini
 *   - translation : 0,15 g le long de X sans inclinaison -> tangage oscille de ±8,6° (atan(0,15)) à 0,5 Hz
 *   Tolérance : ±2° (seed 1, biais non étalonné), ±7° tout seed ; la moyenne de 4 lectures retarde d'environ 10 ms.
 * Convention : choice2.
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 imu(I2C_MODE, 0x6A);

float moyenne(float (*lire)()) {
  float s = 0;
  for (int i = 0; i < 4; i++) s += lire();
  return s / 4;
}

float lireAx() { return imu.readFloatAccelX(); }
float lireAy() { return imu.readFloatAccelY(); }
float lireAz() { return imu.readFloatAccelZ(); }

void setup() {
  Serial.begin(9600);
  imu.begin();
}

void loop() {
  float ax = moyenne(lireAx);
  float ay = moyenne(lireAy);
  float az = moyenne(lireAz);

  float roulis = atan2(ay, az) * 180 / PI;
  float tangage = atan2(-ax, sqrt(ay * ay + az * az)) * 180 / PI;

  Serial.print("roulis:");
  Serial.print(roulis);
  Serial.print(",tangage:");
  Serial.println(tangage);
  delay(50);
}
