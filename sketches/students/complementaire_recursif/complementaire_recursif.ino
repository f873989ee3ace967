/*
 * complementaire_recursif - le filtre complémentaire sous sa forme récursive (cours §11.3, avec mémoire) :
 *   angle = α·(angle + ω·Δt) + (1 - α)·angle_accéléromètre,   α = f_ech / (f_ech + 2π·f_c) = 0,97 (100 Hz, 0,5 Hz)
 * à 100 Hz (micros(), échéance += 10 000 µs, Δt = 0,01 s fixe et exact). Angles de l'accéléromètre : choix N°1 ;
 * vitesses : celles du §9.5.3 (vitesses de roulis et de tangage tenant compte de l'inclinaison, calculées avec les
 * angles filtrés). Gyromètre étalonné (300 lectures), accéléromètre non. 10 lignes/s :
 * « | ROULIS Fus = …° | TANGAGE Fus = …° | ROULIS Acc = …° | TANGAGE Acc = …° ».
 *
 * Scénarios : static_flat, translation, rig_sweep, wedge_45, shake.
 * Un bon run affiche :
 *   - static_flat : Fus ≈ Acc ≈ 0° pendant 10 min (pas de dérive : l'accéléromètre la corrige avec τ = 0,32 s)
 *   - wedge_45 : TANGAGE Fus ≈ 45° (en ≈ 1 s, τ = 1/(2π·0,5) = 0,32 s), ROULIS Fus ≈ 0° (±2°, seed 1)
 *   - translation (0,15 g à 0,5 Hz) : TANGAGE Acc ±8,6°, TANGAGE Fus ≈ ±6° : à 0,5 Hz = f_c le filtre n'atténue que de
 *     1/√2 (passe-bas du 1er ordre) - il faut f_c plus bas pour rejeter ce mouvement
 *   - shake (3 g à 5 Hz) : TANGAGE Acc ±72°, TANGAGE Fus ≈ ±8° (passe-bas f_c/f ≈ 1/10 ; modèle 1D discret : ±8,6°)
 *   - rig_sweep : les angles des cardans à ±2° (mouvements combinés compris, grâce aux vitesses du §9.5.3)
 * Convention : course (choix N°1 pour la mesure, vitesses d'Euler du paramétrage lacet-roulis-tangage).
 */
#include "LSM6DS3.h"
#include "Wire.h"

#define F_ECH 100.0
#define F_C 0.5

LSM6DS3 imu(I2C_MODE, 0x6A);

const float ALPHA = F_ECH / (F_ECH + 2 * PI * F_C);
const float DT = 1.0 / F_ECH;
float gx0, gy0, gz0;
float roulis, tangage;
unsigned long echeance;
byte n;

void setup() {
  Serial.begin(115200);
  imu.begin();
  for (int i = 0; i < 300; i++) {
    gx0 += imu.readFloatGyroX();
    gy0 += imu.readFloatGyroY();
    gz0 += imu.readFloatGyroZ();
  }
  gx0 /= 300; gy0 /= 300; gz0 /= 300;
  echeance = micros();
}

void loop() {
  if ((long)(micros() - echeance) < 0) return;
  echeance += (unsigned long)(1000000 / F_ECH);

  float ax = imu.readFloatAccelX(), ay = imu.readFloatAccelY(), az = imu.readFloatAccelZ();
  float wx = imu.readFloatGyroX() - gx0, wy = imu.readFloatGyroY() - gy0, wz = imu.readFloatGyroZ() - gz0;

  float roulisAcc = degrees(atan2(ay, sqrt(ax * ax + az * az)));
  float tangageAcc = degrees(atan2(-ax, az));

  float phi = radians(roulis), theta = radians(tangage);
  float vRoulis = wx * cos(theta) + wz * sin(theta);
  float vTangage = wy + (wx * sin(theta) - wz * cos(theta)) * tan(phi);

  roulis = ALPHA * (roulis + vRoulis * DT) + (1 - ALPHA) * roulisAcc;
  tangage = ALPHA * (tangage + vTangage * DT) + (1 - ALPHA) * tangageAcc;

  if (++n >= 10) {
    n = 0;
    Serial.print("| ROULIS Fus = "); Serial.print(roulis, 1); Serial.print("°");
    Serial.print(" | TANGAGE Fus = "); Serial.print(tangage, 1); Serial.print("°");
    Serial.print(" | ROULIS Acc = "); Serial.print(roulisAcc, 1); Serial.print("°");
    Serial.print(" | TANGAGE Acc = "); Serial.print(tangageAcc, 1); Serial.println("°");
  }
}
