/*
 * s11_5_kalman - cours §11.5 (« Je laisse le soin au lecteur de réaliser des tests… ») : le programme du §11.4 + un filtre de
 * Kalman par angle avec la bibliothèque de Kristian Lauszus (TKJ Electronics) : getAngle(angle accéléromètre,
 * vitesse de l'angle du §9.5 en °/s, Δt en s). Le cours ne donne pas de code : tout le Kalman est « A FAIRE (rempli) ».
 * Scénarios : rig_sweep, translation, shake. Valeurs attendues : sketches/README.md.
 */
#define sensi_acc      488
#define sensi_gyr      70000
#define      f_ech 100
#define      f_c 0.5 // A FAIRE (rempli) : fréquence de coupure du filtre complémentaire (Hz), exemple du §11.3.1

#include "LSM6DS3.h"
#include "Wire.h"
#include <MadgwickAHRS.h>
#include <Kalman.h> // A FAIRE (rempli) : bibliothèque de Kristian Lauszus - TKJ Electronics (§11.5)

LSM6DS3 myIMU(I2C_MODE, 0x6A);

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
uint32_t    t0;
uint32_t    t_affichage; // corrigé : instant du dernier affichage (remplace le delay(500), voir plus bas)

float      alpha = f_ech / (f_ech + 2 * PI * f_c); // A FAIRE (rempli) : α = f_ech / (f_ech + 2π.f_c) = 0,97 à 100 Hz
float      roulis_fus, tangage_fus; // A FAIRE (rempli) : angles fusionnés

Madgwick NOM_DU_FILTRE ;
float      roulis_madg, tangage_madg, lacet_madg; // A FAIRE (rempli) : les trois « angle = » du §11.4
Kalman     kalman_roulis, kalman_tangage; // A FAIRE (rempli) : un filtre de Kalman par angle
float      roulis_kal, tangage_kal; // A FAIRE (rempli) : angles filtrés

void setup() {
  Serial.begin(115200);
  if (myIMU.begin() != 0) {
    Serial.println("Problème de connexion avec la centrale");
  } else {
    Serial.println("Centrale prête à fonctionner ! ");
  }
  etalonnage(); // A FAIRE (rempli) : appel de l'étalonnage, une seule fois, au démarrage (centrale immobile et à plat)
  NOM_DU_FILTRE.begin( f_ech ) ; // A FAIRE (rempli) : fréquence = f_ech, celle du calcul périodique
  kalman_roulis.setAngle(0); // A FAIRE (rempli) : angle de départ = à plat, comme pour l'étalonnage
  kalman_tangage.setAngle(0); // A FAIRE (rempli) : idem
  t0 = millis();
}

void loop() {
  ax_brut = myIMU.readRawAccelX();
  ay_brut = myIMU.readRawAccelY();
  az_brut = myIMU.readRawAccelZ();
  gx_brut = myIMU.readRawGyroX();
  gy_brut = myIMU.readRawGyroY();
  gz_brut = myIMU.readRawGyroZ();

  float ax_biblio = myIMU.readFloatAccelX();
  float ay_biblio = myIMU.readFloatAccelY();
  float az_biblio = myIMU.readFloatAccelZ();
  float gx_biblio = myIMU.readFloatGyroX();
  float gy_biblio = myIMU.readFloatGyroY();
  float gz_biblio = myIMU.readFloatGyroZ();

  Ax = float(ax_brut - ax_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : valeur réelle = (valeur brute - offset) x sensibilité (§6.4)
  Ay = float(ay_brut - ay_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : idem
  Az = float(az_brut - az_offset) * sensi_acc / 1000000; // A FAIRE (rempli) : idem
  Gx = float(gx_brut - gx_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : idem
  Gy = float(gy_brut - gy_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : idem
  Gz = float(gz_brut - gz_offset) * sensi_gyr / 1000000; // A FAIRE (rempli) : idem

  //Calculs des angles à partir de l'accéléromètre
  if ( Az > 0 ) roulis_acc = atan2(Ay, sqrt(pow(Ax, 2) + pow(Az, 2))) * RAD_TO_DEG; // A FAIRE (rempli) : choix N°1, atan2(ay, +racine(ax²+az²)) (§8.4)
  else roulis_acc = atan2(Ay, -sqrt(pow(Ax, 2) + pow(Az, 2))) * RAD_TO_DEG; // A FAIRE (rempli) : composante négative quand az <= 0 (§8.4)
  tangage_acc = atan2(-Ax, Az) * RAD_TO_DEG; // A FAIRE (rempli) : choix N°1, atan2(-ax, az) (§8.4)

  float lacet_vitesse = (-Gx * sin(tangage_acc * DEG_TO_RAD) + Gz * cos(tangage_acc * DEG_TO_RAD)) / cos(roulis_acc * DEG_TO_RAD);
  float roulis_vitesse = Gx * cos(tangage_acc * DEG_TO_RAD) + Gz * sin(tangage_acc * DEG_TO_RAD);
  float tangage_vitesse = Gy + (Gx * sin(tangage_acc * DEG_TO_RAD) - Gz * cos(tangage_acc * DEG_TO_RAD)) * tan(roulis_acc * DEG_TO_RAD); // corrigé : +Gx (le cours écrit -Gx ; formule du §9.5.3 : θ' = ωY + (ωX.sinθ - ωZ.cosθ).tanφ)

  uint16_t T_ech = millis() - t0;

  if (T_ech >= (1000 / f_ech))
  {
      lacet_gyr += lacet_vitesse * float(T_ech) / 1000;
      roulis_gyr += roulis_vitesse * float(T_ech) / 1000;
      tangage_gyr += tangage_vitesse * float(T_ech) / 1000;

      if (roulis_gyr < -180) roulis_gyr += 360; // A FAIRE (rempli) : += 360 ; corrigé : < -180 (le cours écrit < 180)
      if (roulis_gyr >= 180) roulis_gyr -= 360; // A FAIRE (rempli) : -= 360
      if (tangage_gyr < -180) tangage_gyr += 360; // A FAIRE (rempli) : += 360 ; corrigé : < -180 (le cours écrit < 180)
      if (tangage_gyr >= 180) tangage_gyr -= 360; // A FAIRE (rempli) : -= 360
      if (lacet_gyr < -180) lacet_gyr += 360; // A FAIRE (rempli) : même modulation pour le LACET (le demi-tour du §10.4 est un lacet)
      if (lacet_gyr >= 180) lacet_gyr -= 360; // A FAIRE (rempli) : idem

      roulis_fus = alpha * roulis_gyr + (1 - alpha) * roulis_acc; // A FAIRE (rempli) : θfusionné = α.θgyromètre + (1 - α).θaccéléromètre (§11.3.2)
      tangage_fus = alpha * tangage_gyr + (1 - alpha) * tangage_acc; // A FAIRE (rempli) : idem pour le tangage

      t0 = millis();
      NOM_DU_FILTRE.updateIMU(Gx, Gy, Gz, Ax, Ay, Az); // A FAIRE (rempli) : gyromètre (°/s) puis accéléromètre ; après t0 = millis() pour que son temps de calcul ne soit pas perdu pour T_ech
      tangage_madg = NOM_DU_FILTRE.getPitch(); // A FAIRE (rempli) : angle = tangage
      roulis_madg = NOM_DU_FILTRE.getRoll(); // A FAIRE (rempli) : angle = roulis
      lacet_madg = NOM_DU_FILTRE.getYaw(); // A FAIRE (rempli) : angle = lacet (0 à 360°)
      roulis_kal = kalman_roulis.getAngle(roulis_acc, roulis_vitesse, float(T_ech) / 1000); // A FAIRE (rempli) : angle accéléromètre + vitesse de roulis (°/s) + dt (s)
      tangage_kal = kalman_tangage.getAngle(tangage_acc, tangage_vitesse, float(T_ech) / 1000); // A FAIRE (rempli) : idem pour le tangage
  }

  if (millis() - t_affichage >= 500) // corrigé : affichage toutes les 500 ms sans bloquer le calcul à f_ech (delay(500) le ralentirait à 2 Hz)
  {
  t_affichage = millis(); // corrigé : (suite)
  Serial.println(" -- Accéléromètre : --");
  Serial.print(" - X_raw = "); Serial.print(ax_brut); Serial.print(" - X_réel = "); Serial.print(ax_biblio,2);
  Serial.print(" g"); Serial.print(" - X_calc = "); Serial.print(Ax,2); Serial.println(" g");
  Serial.print(" - Y_raw = "); Serial.print(ay_brut); Serial.print(" - Y_réel = "); Serial.print(ay_biblio,2);
  Serial.print(" g"); Serial.print(" - Y_calc = "); Serial.print(Ay,2); Serial.println(" g");
  Serial.print(" - Z_raw = "); Serial.print(az_brut); Serial.print(" - Z_réel = "); Serial.print(az_biblio,2);
  Serial.print(" g"); Serial.print(" - Z_calc = "); Serial.print(Az,2); Serial.println(" g");
  Serial.println(" -- Gyromètre : --");
  Serial.print(" - X_raw = "); Serial.print(gx_brut); Serial.print(" - X_réel = "); Serial.print(gx_biblio,2);
  Serial.print(" °/s"); Serial.print(" - X_calc = "); Serial.print(Gx,2); Serial.println(" °/s");
  Serial.print(" - Y_raw = "); Serial.print(gy_brut); Serial.print(" - Y_réel = "); Serial.print(gy_biblio,2);
  Serial.print(" °/s"); Serial.print(" - Y_calc = "); Serial.print(Gy,2); Serial.println(" °/s");
  Serial.print(" - Z_raw = "); Serial.print(gz_brut); Serial.print(" - Z_réel = "); Serial.print(gz_biblio,2);
  Serial.print(" °/s"); Serial.print(" - Z_calc = "); Serial.print(Gz,2); Serial.println(" °/s");
  Serial.print(" | ROULIS Acc = "); Serial.print(roulis_acc, 0); Serial.print("°");
  Serial.print(" | TANGAGE Acc = "); Serial.print(tangage_acc, 0);
  Serial.print("°");
  Serial.print(" | ROULIS Gyr = "); Serial.print(roulis_gyr, 0); Serial.print("°"); // A FAIRE (rempli) : affichage des angles du gyromètre
  Serial.print(" | TANGAGE Gyr = "); Serial.print(tangage_gyr, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.print(" | LACET Gyr = "); Serial.print(lacet_gyr, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.print(" | ROULIS Fus = "); Serial.print(roulis_fus, 0); Serial.print("°"); // A FAIRE (rempli) : affichage des angles fusionnés
  Serial.print(" | TANGAGE Fus = "); Serial.print(tangage_fus, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.print(" | ROULIS Madgwick = "); Serial.print(roulis_madg, 0); Serial.print("°"); // A FAIRE (rempli) : affichage des angles de Madgwick
  Serial.print(" | TANGAGE Madgwick = "); Serial.print(tangage_madg, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.print(" | LACET Madgwick = "); Serial.print(lacet_madg, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.print(" | ROULIS Kalman = "); Serial.print(roulis_kal, 0); Serial.print("°"); // A FAIRE (rempli) : affichage des angles de Kalman
  Serial.print(" | TANGAGE Kalman = "); Serial.print(tangage_kal, 0); Serial.print("°"); // A FAIRE (rempli) : idem
  Serial.println();
  Serial.println();
  }
  // delay(500); // corrigé : retiré, il empêchait le calcul à intervalle régulier (f_ech = 100 Hz)
}

void lecture_valeurs_brutes() // corrigé : appelée par etalonnage() mais absente du programme : les six lectures brutes de la bibliothèque
{
  ax_brut = myIMU.readRawAccelX();
  ay_brut = myIMU.readRawAccelY();
  az_brut = myIMU.readRawAccelZ();
  gx_brut = myIMU.readRawGyroX();
  gy_brut = myIMU.readRawGyroY();
  gz_brut = myIMU.readRawGyroZ();
}
