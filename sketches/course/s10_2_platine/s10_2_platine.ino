/*
 * s10_2_platine - cours §10.2 : la platine « gyroscope à 3 cardans » (roulis sur A0, tangage sur A1, potentiomètres Grove).
 * Le cours décrit le programme de la platine sans en donner le listing : celui-ci est écrit d'après sa description
 * (tout ce qui n'est pas repris des §6.4, §8.5.1, §9.5.4 et §10.4 est « A FAIRE (rempli) ») :
 *  - l'angle « réel » lu sur les potentiomètres (droite par les deux points -90° / +90° de la platine : 876 / 158 points
 *    pour le roulis, 161 / 885 pour le tangage, map() entier),
 *  - l'angle calculé avec l'accéléromètre (choix N°1, §8.5.1) et avec le gyromètre (§9.5.4 + modulation §10.4),
 *  - l'écran LCD Grove RGB : ligne 1 « R réel acc gyr », ligne 2 « T réel acc gyr » (ordre du §10.2),
 *  - le moniteur série : une ligne toutes les 100 ms avec les 6 angles (et le lacet du gyromètre),
 *  - bouton D4 (vers la masse, INPUT_PULLUP) : relancer l'étalonnage (platine à plat et immobile).
 * Scénarios : rig_sweep, verification_table, gimbal_lock. Valeurs attendues : sketches/README.md.
 */
#define sensi_acc      488
#define sensi_gyr      70000
#define      f_ech 100

#include "LSM6DS3.h"
#include "Wire.h"
#include "rgb_lcd.h" // A FAIRE (rempli) : écran LCD Grove RGB

LSM6DS3 myIMU(I2C_MODE, 0x6A);
rgb_lcd lcd; // A FAIRE (rempli)

int16_t ax_brut, ay_brut, az_brut, gx_brut, gy_brut, gz_brut;
float Ax,Ay,Az,Gx,Gy,Gz;

//Variables pour la lecture des offsets
int32_t ax_offset, ay_offset, az_offset;
int32_t gx_offset, gy_offset, gz_offset;

void etalonnage()
{
    //Variable locale pour définir le nombre d'itération du calcul
    int nombre_echantillons = 1000;
    //Réinitialisation des offsets
    ax_offset = 0;
    ay_offset = 0;
    az_offset = 0;
    gx_offset = 0;
    gy_offset = 0;
    gz_offset = 0;
    //Boucle de sommation de chaque valeur pour le calcul de la moyenne
    for (int i = 1; i <= nombre_echantillons; i++) {
        lecture_valeurs_brutes();
        ax_offset += ax_brut;
        ay_offset += ay_brut;
        az_offset += az_brut;
        gx_offset += gx_brut;
        gy_offset += gy_brut;
        gz_offset += gz_brut;
    }
    //Calcul de la moyenne des valeurs mesurées pendant les itérations
    ax_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    ay_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    az_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    gx_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    gy_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    gz_offset /= nombre_echantillons; // corrigé : nombre_iterations n'est pas déclaré (c'est nombre_echantillons)
    //Rectification de l'offset sur Z pour qu'il donne 1g en statique (fonction de la sensibilité)
    az_offset -= 1000000 / sensi_acc; // A FAIRE (rempli) : 1 g = 1000000 µg / 488 µg/LSB = 2049 LSB
}

float roulis_acc, tangage_acc;
float      roulis_gyr, tangage_gyr, lacet_gyr;
float      roulis_reel, tangage_reel; // A FAIRE (rempli) : angles « réels » des potentiomètres
uint32_t    t0;
uint32_t    t_affichage, t_lcd; // A FAIRE (rempli) : rythmes d'affichage série (100 ms) et LCD (500 ms)

void setup() {
  Serial.begin(115200);
  pinMode(4, INPUT_PULLUP); // A FAIRE (rempli) : bouton d'étalonnage D4 vers la masse
  lcd.begin(16, 2); // A FAIRE (rempli)
  lcd.setRGB(0, 80, 160); // A FAIRE (rempli)
  if (myIMU.begin() != 0) {
    Serial.println("Problème de connexion avec la centrale");
  } else {
    Serial.println("Centrale prête à fonctionner ! ");
  }
  lcd.print("Etalonnage..."); // A FAIRE (rempli)
  etalonnage(); // A FAIRE (rempli) : appel de l'étalonnage au démarrage (§6.4)
  lcd.clear(); // A FAIRE (rempli)
  t0 = millis();
}

void loop() {
  if (digitalRead(4) == LOW) { // A FAIRE (rempli) : D4 appuyé -> nouvel étalonnage, angles du gyromètre remis à zéro
    etalonnage(); // A FAIRE (rempli) : nouvel étalonnage
    roulis_gyr = 0; tangage_gyr = 0; lacet_gyr = 0; // A FAIRE (rempli) : angles du gyromètre remis à zéro
    t0 = millis();
  }

  lecture_valeurs_brutes();

  Ax = float(ax_brut - ax_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)
  Ay = float(ay_brut - ay_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)
  Az = float(az_brut - az_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)
  Gx = float(gx_brut - gx_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)
  Gy = float(gy_brut - gy_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)
  Gz = float(gz_brut - gz_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : valeur réelle = (brute - offset) x sensibilité (§6.4)

  //Angles « réels » des potentiomètres : droite par les points -90° et +90° de la platine
  roulis_reel = map(analogRead(A0), 876, 158, -90, 90); // A FAIRE (rempli)
  tangage_reel = map(analogRead(A1), 161, 885, -90, 90); // A FAIRE (rempli)

  //Calculs des angles à partir de l'accéléromètre
  if ( Az > 0 ) roulis_acc = atan2(Ay, sqrt(pow(Ax, 2) + pow(Az, 2))) * RAD_TO_DEG; // A FAIRE (rempli) : choix N°1 comme au §8.5.1
  else roulis_acc = atan2(Ay, -sqrt(pow(Ax, 2) + pow(Az, 2))) * RAD_TO_DEG; // A FAIRE (rempli) : choix N°1 comme au §8.5.1
  tangage_acc = atan2(-Ax, Az) * RAD_TO_DEG; // A FAIRE (rempli) : choix N°1 comme au §8.5.1

  float lacet_vitesse = (-Gx * sin(tangage_acc * DEG_TO_RAD) + Gz * cos(tangage_acc * DEG_TO_RAD)) / cos(roulis_acc * DEG_TO_RAD);
  float roulis_vitesse = Gx * cos(tangage_acc * DEG_TO_RAD) + Gz * sin(tangage_acc * DEG_TO_RAD);
  float tangage_vitesse = Gy + (Gx * sin(tangage_acc * DEG_TO_RAD) - Gz * cos(tangage_acc * DEG_TO_RAD)) * tan(roulis_acc * DEG_TO_RAD); // corrigé : +Gx (formule du §9.5.3)

  uint16_t T_ech = millis() - t0;

  if (T_ech >= (1000 / f_ech))
  {
      lacet_gyr += lacet_vitesse * float(T_ech) / 1000;
      roulis_gyr += roulis_vitesse * float(T_ech) / 1000;
      tangage_gyr += tangage_vitesse * float(T_ech) / 1000;

      if (roulis_gyr < -180) roulis_gyr += 360; // corrigé : < -180 (le cours écrit < 180)
      if (roulis_gyr >= 180) roulis_gyr -= 360; // A FAIRE (rempli) : modulation du §10.4
      if (tangage_gyr < -180) tangage_gyr += 360; // corrigé : < -180 (le cours écrit < 180)
      if (tangage_gyr >= 180) tangage_gyr -= 360; // A FAIRE (rempli) : modulation du §10.4
      if (lacet_gyr < -180) lacet_gyr += 360; // A FAIRE (rempli) : modulation du §10.4
      if (lacet_gyr >= 180) lacet_gyr -= 360; // A FAIRE (rempli) : modulation du §10.4

      t0 = millis();
  }

  if (millis() - t_affichage >= 100) // A FAIRE (rempli) : sortie série de toutes les valeurs, toutes les 100 ms
  {
    t_affichage = millis(); // A FAIRE (rempli) : rythme d'affichage
    Serial.print("ROULIS réel = "); Serial.print(roulis_reel, 0); Serial.print("°"); // A FAIRE (rempli) : affichage
    Serial.print(" | ROULIS Acc = "); Serial.print(roulis_acc, 0); Serial.print("°");
    Serial.print(" | ROULIS Gyr = "); Serial.print(roulis_gyr, 0); Serial.print("°"); // A FAIRE (rempli) : affichage
    Serial.print(" | TANGAGE réel = "); Serial.print(tangage_reel, 0); Serial.print("°"); // A FAIRE (rempli) : affichage
    Serial.print(" | TANGAGE Acc = "); Serial.print(tangage_acc, 0); Serial.print("°"); // A FAIRE (rempli) : affichage
    Serial.print(" | TANGAGE Gyr = "); Serial.print(tangage_gyr, 0); Serial.print("°"); // A FAIRE (rempli) : affichage
    Serial.print(" | LACET Gyr = "); Serial.print(lacet_gyr, 0); Serial.println("°"); // A FAIRE (rempli) : affichage
  }

  if (millis() - t_lcd >= 500) // A FAIRE (rempli) : les 6 angles sur le LCD, deux fois par seconde
  {
    t_lcd = millis(); // A FAIRE (rempli) : rythme d'affichage
    char ligne[17]; // A FAIRE (rempli) : affichage LCD
    sprintf(ligne, "R%5d%5d%5d", int(roulis_reel), int(round(roulis_acc)), int(round(roulis_gyr))); // A FAIRE (rempli) : affichage LCD
    lcd.setCursor(0, 0); // A FAIRE (rempli) : affichage LCD
    lcd.print(ligne); // A FAIRE (rempli) : affichage LCD
    sprintf(ligne, "T%5d%5d%5d", int(tangage_reel), int(round(tangage_acc)), int(round(tangage_gyr))); // A FAIRE (rempli) : affichage LCD
    lcd.setCursor(0, 1); // A FAIRE (rempli) : affichage LCD
    lcd.print(ligne); // A FAIRE (rempli) : affichage LCD
  }
}

void lecture_valeurs_brutes() // corrigé : appelée par etalonnage() mais absente du programme
{
  ax_brut = myIMU.readRawAccelX();
  ay_brut = myIMU.readRawAccelY();
  az_brut = myIMU.readRawAccelZ();
  gx_brut = myIMU.readRawGyroX();
  gy_brut = myIMU.readRawGyroY();
  gz_brut = myIMU.readRawGyroZ();
}
