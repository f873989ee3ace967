/*
 * kalman_roulis_tangage - un filtre de Kalman (bibliothèque TKJ Electronics « Kalman.h », cours §11.5) par angle :
 * mesure = angle de l'accéléromètre (choix N°1 : roulis = atan2(ay, racine(ax²+az²)), tangage = atan2(-ax, az)),
 * vitesse = gyromètre (ωX pour le roulis, ωY pour le tangage, en °/s), Δt mesuré avec micros() à chaque calcul.
 * 200 Hz (échéance += 5000 µs). setAngle() avec les premiers angles mesurés. Gyromètre étalonné (400 lectures) ;
 * le Kalman estime lui-même le biais résiduel. Affichage 10 lignes/s :
 * « | ROULIS Acc = …° | TANGAGE Acc = …° | ROULIS Kalman = …° | TANGAGE Kalman = …° ».
 *
 * Scénarios : rig_sweep, verification_table, translation, shake, wedge_45.
 * Un bon run affiche :
 *   - wedge_45 : ROULIS ≈ 0°, TANGAGE ≈ 45° dès le départ (setAngle), Acc et Kalman confondus (±2°, seed 1)
 *   - verification_table : les paliers ±45/±60/±90° (roulis) et ±45/±90° (tangage) ; à roulis ±90° le tangage de
 *     l'accéléromètre n'est plus défini (ax ≈ az ≈ 0) et le Kalman le suit
 *   - translation : TANGAGE Acc oscille de ±8,6° (0,15 g) et TANGAGE Kalman presque autant, ≈ ±8,3° : avec les
 *     réglages par défaut (Q_angle 0,001, Q_bias 0,003, R 0,03) le filtre fait confiance à l'accéléromètre à 0,5 Hz
 *     (modèle 1D du filtre à 200 Hz) ; shake (3 g à 5 Hz) : TANGAGE Acc ±72° (atan 3), TANGAGE Kalman ≈ ±11°
 *   - rig_sweep : les deux angles suivent les cardans (roulis ±60°, tangage ±60°) ; sur les mouvements combinés le
 *     tangage Kalman s'écarte un peu (ωY n'est la vitesse de tangage que si le roulis est nul, §9.5)
 * Convention : choice1.
 */
#include "LSM6DS3.h"
#include "Wire.h"
#include "Kalman.h"

LSM6DS3 imu(I2C_MODE, 0x6A);
Kalman kalmanRoulis;
Kalman kalmanTangage;

float gx0, gy0;
float roulisAcc, tangageAcc, roulisK, tangageK;
unsigned long tPrec, echeance;
int nAff = 0;

void anglesAcc() {
  float ax = imu.readFloatAccelX();
  float ay = imu.readFloatAccelY();
  float az = imu.readFloatAccelZ();
  roulisAcc = atan2(ay, sqrt(ax * ax + az * az)) * RAD_TO_DEG;
  tangageAcc = atan2(-ax, az) * RAD_TO_DEG;
}

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) Serial.println("Problème de connexion avec la centrale");
  for (int i = 0; i < 400; i++) {
    gx0 += imu.readFloatGyroX();
    gy0 += imu.readFloatGyroY();
  }
  gx0 /= 400;
  gy0 /= 400;
  anglesAcc();
  kalmanRoulis.setAngle(roulisAcc);
  kalmanTangage.setAngle(tangageAcc);
  tPrec = micros();
  echeance = tPrec;
}

void loop() {
  if ((long)(micros() - echeance) < 0) return;
  echeance += 5000;

  anglesAcc();
  float vRoulis = imu.readFloatGyroX() - gx0;
  float vTangage = imu.readFloatGyroY() - gy0;
  unsigned long t = micros();
  float dt = (t - tPrec) * 1e-6;
  tPrec = t;

  roulisK = kalmanRoulis.getAngle(roulisAcc, vRoulis, dt);
  tangageK = kalmanTangage.getAngle(tangageAcc, vTangage, dt);

  if (++nAff >= 20) {
    nAff = 0;
    Serial.print("| ROULIS Acc = "); Serial.print(roulisAcc, 1); Serial.print("°");
    Serial.print(" | TANGAGE Acc = "); Serial.print(tangageAcc, 1); Serial.print("°");
    Serial.print(" | ROULIS Kalman = "); Serial.print(roulisK, 1); Serial.print("°");
    Serial.print(" | TANGAGE Kalman = "); Serial.print(tangageK, 1); Serial.println("°");
  }
}
