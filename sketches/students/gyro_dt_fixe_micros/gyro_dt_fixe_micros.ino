/*
 * gyro_dt_fixe_micros - intégration du gyromètre à pas FIXE (dt = 0,01 s, 100 Hz) cadencée par micros() :
 * le calcul n'a lieu que lorsque 10 000 µs se sont écoulées, et l'échéance avance de 10 000 µs exactement
 * (t_prochain += PERIODE_US) : pas de dérive de l'horloge, le pas fixe correspond au temps réel tant que le passage
 * (3 lectures I2C ≈ 1,5 ms) tient dans la période.
 * Étalonnage du gyromètre seul (300 lectures ≈ 0,5 s). Lacet modulé dans ]-180°, 180°] (cours §10.4).
 * Sortie 10 lignes/s : « ROULIS Gyr = …° | TANGAGE Gyr = …° | LACET Gyr = …° ».
 *
 * Scénarios : spin_36dps, half_turn, loop_jitter, motor_bench_500rpm.
 * Un bon run affiche :
 *   - spin_36dps : LACET Gyr de 0° à ≈ 180° (36 °/s × 5 s) ; à 180° la modulation peut afficher -180° : comparer modulo
 *     360°. ±2° (seed 1), ±6° tout seed. ROULIS ≈ TANGAGE ≈ 0°.
 *   - half_turn : 45 °/s × 6 s = 270° -> LACET Gyr finit à ≈ -90° (270 - 360)
 *   - motor_bench_500rpm : au-delà de 382 tr/min le gyromètre sature à 32767 × 70 mdps = 2294 °/s : le lacet tourne
 *     trop lentement (et change de 2294 × 0,1 s ≈ 229° entre deux lignes : les valeurs affichées semblent aléatoires).
 * Convention : course.
 */
#include "LSM6DS3.h"
#include "Wire.h"

#define PERIODE_US 10000UL
const float DT = PERIODE_US / 1000000.0;

LSM6DS3 imu(I2C_MODE, 0x6A);

float ox, oy, oz;
float roulis_gyr, tangage_gyr, lacet_gyr;
unsigned long t_prochain;
byte compteur = 0;

void setup() {
  Serial.begin(115200);
  imu.begin();
  for (int i = 0; i < 300; i++) {
    ox += imu.readFloatGyroX();
    oy += imu.readFloatGyroY();
    oz += imu.readFloatGyroZ();
  }
  ox /= 300; oy /= 300; oz /= 300;
  t_prochain = micros() + PERIODE_US;
}

void loop() {
  if ((long)(micros() - t_prochain) < 0) return;  // pas encore l'heure
  t_prochain += PERIODE_US;

  roulis_gyr += (imu.readFloatGyroX() - ox) * DT;
  tangage_gyr += (imu.readFloatGyroY() - oy) * DT;
  lacet_gyr += (imu.readFloatGyroZ() - oz) * DT;
  if (lacet_gyr > 180) lacet_gyr -= 360;
  if (lacet_gyr <= -180) lacet_gyr += 360;

  if (++compteur >= 10) {
    compteur = 0;
    Serial.print("ROULIS Gyr = "); Serial.print(roulis_gyr, 1); Serial.print("° | ");
    Serial.print("TANGAGE Gyr = "); Serial.print(tangage_gyr, 1); Serial.print("° | ");
    Serial.print("LACET Gyr = "); Serial.print(lacet_gyr, 1); Serial.println("°");
  }
}
