/*
 * gyro_lacet_millis - intégration du gyromètre avec un Δt mesuré par millis() à chaque passage (cours §9.3, §9.4.1) :
 *   angle += vitesse × Δt, Δt = (millis() - t_precedent) / 1000, sans temps perdu (t_precedent = l'instant lu).
 * Étalonnage du gyromètre seul au démarrage (500 lectures ≈ 0,8 s, centrale immobile ; inclinaison quelconque).
 * Sortie pour le traceur série, 10 lignes/s : « roulis:…,tangage:…,lacet:… » (degrés, non modulés).
 *
 * Scénarios : spin_36dps (demi-tour de 180° en 5 s), half_turn (270°), static_flat (dérive), loop_jitter.
 * Un bon run affiche :
 *   - spin_36dps : lacet passe de 0 à ≈ +180 (rotation positive autour de Z) pendant les 5 s du virage (36 °/s),
 *     puis reste à ≈ 180 ; roulis ≈ tangage ≈ 0. Tolérance : ±2° sur le seed 1 (erreur d'échelle Z de ce composant
 *     -0,16 % : 179,7°), ±6° tout seed (3 σ de l'erreur d'échelle de 1 %) ; le Δt mesuré rend la somme exacte.
 *   - half_turn : lacet ≈ +270 (pas de modulation ici)
 *   - static_flat : les trois angles dérivent du résidu d'étalonnage (moyenne de 500 lectures : ≈ 0,005 °/s, soit
 *     ≈ 3° en 10 min) - pas de troncature, l'offset est moyenné en flottant.
 * Convention : course (intégration axe par axe : exacte pour une rotation autour d'un seul axe).
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 imu(I2C_MODE, 0x6A);

float offset_x, offset_y, offset_z;
float roulis, tangage, lacet;
unsigned long t_precedent, t_affichage;

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) Serial.println("Erreur IMU");
  etalonner_gyro(500);
  t_precedent = millis();
}

void loop() {
  float gx = imu.readFloatGyroX() - offset_x;
  float gy = imu.readFloatGyroY() - offset_y;
  float gz = imu.readFloatGyroZ() - offset_z;

  unsigned long maintenant = millis();
  float dt = (maintenant - t_precedent) / 1000.0;
  t_precedent = maintenant;

  roulis += gx * dt;
  tangage += gy * dt;
  lacet += gz * dt;

  if (maintenant - t_affichage >= 100) {
    t_affichage = maintenant;
    Serial.print("roulis:"); Serial.print(roulis, 2);
    Serial.print(",tangage:"); Serial.print(tangage, 2);
    Serial.print(",lacet:"); Serial.println(lacet, 2);
  }
}

void etalonner_gyro(int n) {
  for (int i = 0; i < n; i++) {
    offset_x += imu.readFloatGyroX();
    offset_y += imu.readFloatGyroY();
    offset_z += imu.readFloatGyroZ();
  }
  offset_x /= n;
  offset_y /= n;
  offset_z /= n;
}
