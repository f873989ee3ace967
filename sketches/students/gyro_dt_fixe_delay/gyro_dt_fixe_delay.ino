/*
 * gyro_dt_fixe_delay - l'erreur classique du §10.3 : un pas d'intégration FIXE (dt = 0,01 s) « cadencé » par delay(10).
 * La vraie période est delay(10) + le temps du passage (3 lectures I2C à 100 kHz ≈ 3 × 0,45 ms, plus les calculs en
 * flottant et l'affichage d'une ligne sur 10) ≈ 11,5 à 12 ms : l'angle intégré sous-estime la rotation d'autant.
 * Étalonnage du gyromètre seul (300 lectures). Sortie 10 lignes/s environ : « lacet = … ».
 *
 * Scénarios : spin_36dps, loop_jitter (la leçon : comparer avec gyro_dt_fixe_micros et gyro_lacet_millis).
 * Un run fidèle au matériel affiche sur spin_36dps : lacet ≈ 180° × 10 ms / (période réelle), c'est-à-dire ≈ 150°
 * à 160° (et non 180°). Ce chiffre dépend du coût réel du passage : c'est ce que l'émulation (PIL) doit reproduire ;
 * un banc qui afficherait 180° ne modéliserait pas le temps d'exécution. roulis, tangage : non affichés.
 * Convention : course (lacet seul).
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 imu(I2C_MODE, 0x6A);

const float dt = 0.01;   // 100 Hz... en théorie
float ox, oy, oz;
float roulis, tangage, lacet;
int n = 0;

void setup() {
  Serial.begin(115200);
  imu.begin();
  for (int i = 0; i < 300; i++) {
    ox += imu.readFloatGyroX();
    oy += imu.readFloatGyroY();
    oz += imu.readFloatGyroZ();
  }
  ox /= 300; oy /= 300; oz /= 300;
}

void loop() {
  roulis += (imu.readFloatGyroX() - ox) * dt;
  tangage += (imu.readFloatGyroY() - oy) * dt;
  lacet += (imu.readFloatGyroZ() - oz) * dt;

  n++;
  if (n == 10) {
    n = 0;
    Serial.print("lacet = ");
    Serial.println(lacet);
  }
  delay(10);
}
