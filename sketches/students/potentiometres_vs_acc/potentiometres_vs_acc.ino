/*
 * potentiometres_vs_acc - sur la platine à cardans (cours §10.2) : l'angle « réel » des potentiomètres (A0 roulis,
 * A1 tangage, convertisseur 10 bits) à côté des angles de l'accéléromètre (choix N°1, sans étalonnage).
 * Conversion des potentiomètres : la droite par les deux points de la platine, -90° / +90° lus à 876 / 158 points
 * (roulis) et 161 / 885 points (tangage) : angle = 90 × (2·points - (p90 + m90)) / (p90 - m90).
 * 10 lignes/s : « ROULIS réel = …° | ROULIS Acc = …° | TANGAGE réel = …° | TANGAGE Acc = …° » (1 décimale).
 *
 * Scénarios : rig_sweep, verification_table, gimbal_lock.
 * Un bon run affiche (potentiomètres : modèle du banc, parabole par 875/520/157 et 153/530/880 points, bruit 0,5 point) :
 *   - à plat : ROULIS réel ≈ -0,75°, TANGAGE réel ≈ +1,74° (décalage des potentiomètres), Acc ≈ 0° / 0°
 *   - roulis -90/-60/-45/+45/+60/+90° : ROULIS réel ≈ -89,8 / -60,4 / -45,4 / +44,4 / +59,7 / +90,3° ;
 *     tangage -90/-45/+45/+90° : TANGAGE réel ≈ -92,0 / -44,3 / +46,0 / +88,8° (±0,3° de bruit et d'arrondi ADC)
 *   - ROULIS Acc, TANGAGE Acc = les angles des cardans (le montage est exactement R = Rz·Rx·Ry, choix N°1 = ses
 *     roulis et tangage) à ±2° près (seed 1, biais non étalonné), ±7° tout seed ; à roulis ±90° le tangage Acc est
 *     indéfini (ax ≈ az ≈ 0) alors que le potentiomètre le donne toujours.
 * Convention : choice1 (Acc) ; les angles « réel » sont ceux des cardans = course.
 */
#include "LSM6DS3.h"
#include "Wire.h"

#define ROULIS_M90 876
#define ROULIS_P90 158
#define TANGAGE_M90 161
#define TANGAGE_P90 885

LSM6DS3 imu(I2C_MODE, 0x6A);

float potEnDegres(int points, int m90, int p90) {
  return 90.0 * (2.0 * points - (p90 + m90)) / (p90 - m90);
}

void setup() {
  Serial.begin(115200);
  if (imu.begin() != 0) Serial.println("Problème de connexion avec la centrale");
}

void loop() {
  float roulisReel = potEnDegres(analogRead(A0), ROULIS_M90, ROULIS_P90);
  float tangageReel = potEnDegres(analogRead(A1), TANGAGE_M90, TANGAGE_P90);

  float ax = imu.readFloatAccelX();
  float ay = imu.readFloatAccelY();
  float az = imu.readFloatAccelZ();
  float roulisAcc = atan2(ay, sqrt(ax * ax + az * az)) * RAD_TO_DEG;
  float tangageAcc = atan2(-ax, az) * RAD_TO_DEG;

  Serial.print("ROULIS réel = "); Serial.print(roulisReel, 1); Serial.print("°");
  Serial.print(" | ROULIS Acc = "); Serial.print(roulisAcc, 1); Serial.print("°");
  Serial.print(" | TANGAGE réel = "); Serial.print(tangageReel, 1); Serial.print("°");
  Serial.print(" | TANGAGE Acc = "); Serial.print(tangageAcc, 1); Serial.println("°");
  delay(100);
}
