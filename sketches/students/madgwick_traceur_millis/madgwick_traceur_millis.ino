/*
 * madgwick_traceur_millis - filtre de Madgwick à 50 Hz cadencé par millis() (échéance += 20 ms, begin(F_ECH) avec la
 * même constante F_ECH), sortie pour le traceur série « roll:…,pitch:…,yaw:… » 10 fois par seconde, le lacet
 * ramené dans ]-180°, 180°] (getYaw() - 180). Étalonnage : offsets du gyromètre (250 lectures) ET de l'accéléromètre
 * sur X et Y (la carte doit être à plat au démarrage ; Z n'est pas corrigé, Madgwick normalise l'accélération).
 *
 * Scénarios : rig_sweep, verification_table, spin_36dps, translation, shake (pas les coins : l'étalonnage suppose
 * la carte à plat).
 * Un bon run affiche :
 *   - verification_table : roll ≈ ±45 / ±60 / ±90 puis pitch ≈ ±45 / ±90 sur les paliers de 3 s (le
 *     mouvement est suivi par le gyromètre, l'accéléromètre corrige la dérive ; à pitch ±90 roll et yaw zyx sont indéfinis)
 *   - spin_36dps : yaw de 0 à ≈ ±180 (le demi-tour tombe sur la discontinuité : comparer modulo 360), ±2° (seed 1)
 *   - static_flat : roll ≈ pitch ≈ 0 (±0,5°), yaw dérive lentement
 *   - translation : 0,15 g le long de X sans rotation : l'accéléromètre seul verrait ±8,6° (atan 0,15) ; Madgwick,
 *     dont la correction est limitée à 2β = 11,5 °/s, fait osciller pitch de ≈ ±5,7° à 0,5 Hz (modèle 1D : ±5,7°)
 * Convention : zyx (Madgwick sans le +180 de getYaw).
 */
#include "LSM6DS3.h"
#include "Wire.h"
#include "MadgwickAHRS.h"

#define F_ECH 50

LSM6DS3 capteur(I2C_MODE, 0x6A);
Madgwick filtre;

float ogx, ogy, ogz, oax, oay;
unsigned long echeance;
int compte = 0;

void setup() {
  Serial.begin(115200);
  capteur.begin();
  for (int i = 0; i < 250; i++) {
    ogx += capteur.readFloatGyroX();
    ogy += capteur.readFloatGyroY();
    ogz += capteur.readFloatGyroZ();
    oax += capteur.readFloatAccelX();
    oay += capteur.readFloatAccelY();
  }
  ogx /= 250; ogy /= 250; ogz /= 250; oax /= 250; oay /= 250;
  filtre.begin(F_ECH);
  echeance = millis();
}

void loop() {
  if (millis() - echeance < 1000 / F_ECH) return;
  echeance += 1000 / F_ECH;

  filtre.updateIMU(capteur.readFloatGyroX() - ogx, capteur.readFloatGyroY() - ogy, capteur.readFloatGyroZ() - ogz,
                   capteur.readFloatAccelX() - oax, capteur.readFloatAccelY() - oay, capteur.readFloatAccelZ());

  if (++compte == F_ECH / 10) {
    compte = 0;
    Serial.print("roll:"); Serial.print(filtre.getRoll());
    Serial.print(",pitch:"); Serial.print(filtre.getPitch());
    Serial.print(",yaw:"); Serial.println(filtre.getYaw() - 180);
  }
}
