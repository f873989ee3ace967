/*
 * lcd_roulis_tangage - roulis et tangage de l'accéléromètre (choix N°1) sur l'écran LCD Grove RGB, couleur selon
 * l'inclinaison : vert si les deux angles sont à moins de 10°, orange jusqu'à 30°, rouge au-delà. Même chose sur le
 * moniteur série (« roulis:…,tangage:… », 5 lignes/s). Moyenne de 8 lectures par affichage. Pas d'étalonnage.
 *
 * LCD 16x2 (ligne 1 / ligne 2), rafraîchi toutes les 200 ms, le ° est le caractère 0xDF de la ROM du HD44780 :
 *   nom complété à 8 colonnes (0-7), valeur dtostrf(angle, 6, 1) en colonnes 8-13, ° (0xDF) en 14, espace en 15 :
 *   "Roulis     0.0° "  /  "Tangage   45.0° "
 *
 * Scénarios : static_flat, wedge_45 / wedge_60 / wedge_75 / wedge_90, verification_table (en PIL : écran décodé).
 * Un bon run affiche :
 *   - static_flat : roulis ≈ 0, tangage ≈ 0, fond VERT (0, 255, 0)
 *   - wedge_45 : roulis ≈ 0, tangage ≈ 45 (f = g(-sin45°, 0, cos45°), tangage = atan2(-ax, az)), fond ROUGE (255, 0, 0)
 *   - un coin de 20° (non fourni) serait ORANGE (255, 120, 0)
 *   - verification_table : vert à plat, rouge sur les paliers ±45/±60/±90
 *   Tolérance ±2° (seed 1), ±7° tout seed (biais d'accéléromètre non étalonné).
 * Convention : choice1.
 */
#include <Wire.h>
#include "LSM6DS3.h"
#include "rgb_lcd.h"

LSM6DS3 imu(I2C_MODE, 0x6A);
rgb_lcd lcd;

void setup() {
  Serial.begin(115200);
  lcd.begin(16, 2);
  lcd.setRGB(0, 0, 255);
  lcd.print("IMU...");
  if (imu.begin() != 0) {
    lcd.setCursor(0, 1);
    lcd.print("ERREUR IMU");
    Serial.println("Problème de connexion avec la centrale");
    while (1);
  }
  lcd.clear();
}

void loop() {
  float ax = 0, ay = 0, az = 0;
  for (int i = 0; i < 8; i++) {
    ax += imu.readFloatAccelX();
    ay += imu.readFloatAccelY();
    az += imu.readFloatAccelZ();
  }
  float roulis = degrees(atan2(ay, sqrt(ax * ax + az * az)));
  float tangage = degrees(atan2(-ax, az));

  float pire = max(abs(roulis), abs(tangage));
  if (pire < 10) lcd.setRGB(0, 255, 0);
  else if (pire < 30) lcd.setRGB(255, 120, 0);
  else lcd.setRGB(255, 0, 0);

  afficher(0, "Roulis", roulis);
  afficher(1, "Tangage", tangage);

  Serial.print("roulis:"); Serial.print(roulis, 1);
  Serial.print(",tangage:"); Serial.println(tangage, 1);
  delay(200);
}

void afficher(int ligne, const char *nom, float angle) {
  char texte[8];
  dtostrf(angle, 6, 1, texte);
  lcd.setCursor(0, ligne);
  lcd.print(nom);
  for (int i = strlen(nom); i < 8; i++) lcd.print(' ');
  lcd.print(texte);
  lcd.write((uint8_t)0xDF);
  lcd.print(' ');
}
