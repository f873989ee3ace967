/*
 * acc_choix1_atan2 - roulis et tangage avec l'accéléromètre seul, choix N°1 du cours (§8.1, §8.4) :
 *   roulis = atan2(ay, racine(ax² + az²))   (roulis dans [-90°, 90°] : la racine est prise positive)
 *   tangage = atan2(-ax, az)                 (tangage dans ]-180°, 180°])
 * Pas d'étalonnage de l'accéléromètre : le sketch lit l'inclinaison dès le démarrage, il convient donc aux coins.
 *
 * Scénarios : wedge_45 / wedge_60 / wedge_75 / wedge_90, verification_table, static_flat, translation.
 * Ce qu'un bon run doit afficher (10 lignes/s, « | ROULIS Acc = r° | TANGAGE Acc = t° », 1 décimale) :
 *   - static_flat : f = g(0, 0, 1)                 -> ROULIS ≈ 0°,  TANGAGE ≈ 0°
 *   - wedge_45    : f = g(-sin45°, 0, cos45°)      -> ROULIS ≈ 0°,  TANGAGE = atan2(sin45, cos45) ≈ 45°
 *   - wedge_60 / 75 / 90                           -> TANGAGE ≈ 60° / 75° / 90°, ROULIS ≈ 0°
 *   - verification_table : roulis seul ±45/±60/±90° -> ROULIS ≈ ±45/±60/±90°, TANGAGE ≈ 0° (à ±90° de roulis,
 *     ax ≈ az ≈ 0 : le tangage n'est plus défini et peut valoir n'importe quoi) ; tangage seul ±45/±90° -> TANGAGE ≈ ±45/±90°
 *   Tolérance : ±2° sur le seed 1 (le biais tiré pour ce composant : accel_tilt 0,25-1,12° sur les coins), ±7° pour
 *   un seed quelconque (3 σ du biais de 40 mg, non étalonné ici) ; bruit ≈ 0,1°.
 * Convention : choice1 (= convention du cours pour roulis/tangage).
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 imu(I2C_MODE, 0x6A);

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) {
    Serial.println("Problème de connexion avec la centrale");
    while (1);
  }
  Serial.println("Centrale OK - choix 1 (roulis puis tangage)");
}

void loop() {
  float ax = imu.readFloatAccelX();
  float ay = imu.readFloatAccelY();
  float az = imu.readFloatAccelZ();

  float roulis = atan2(ay, sqrt(ax * ax + az * az)) * RAD_TO_DEG;
  float tangage = atan2(-ax, az) * RAD_TO_DEG;

  Serial.print("| ROULIS Acc = "); Serial.print(roulis, 1); Serial.print("°");
  Serial.print(" | TANGAGE Acc = "); Serial.print(tangage, 1); Serial.println("°");
  delay(100);
}
