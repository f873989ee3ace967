/*
 * s09_4_integration_gyro - cours §9.4.1 : le programme précédent (§8.5.1) + l'intégration des vitesses angulaires à intervalle régulier
 * (f_ech = 100 Hz, période mesurée avec millis()) : ROULIS, TANGAGE et LACET du gyromètre, sans tenir compte de
 * l'inclinaison (φ += ωX.Δt, θ += ωY.Δt, ψ += ωZ.Δt). Affichage toutes les 500 ms.
 * Scénarios : spin_36dps (LACET Gyr ≈ 180° après le demi-tour), rig_sweep, static_flat. Valeurs attendues : sketches/README.md.
 */
#define sensi_acc      488
#define sensi_gyr      70000
#define      f_ech 100

#include "LSM6DS3.h"
#include "Wire.h"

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

void setup() {
  Serial.begin(115200);
  if (myIMU.begin() != 0) {
    Serial.println("Problème de connexion avec la centrale");
  } else {
    Serial.println("Centrale prête à fonctionner ! ");
  }
  etalonnage(); // A FAIRE (rempli) : appel de l'étalonnage, une seule fois, au démarrage (centrale immobile et à plat)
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

  uint16_t T_ech = millis() - t0;

  if ( T_ech >= ( 1000 / f_ech ) )
  {
      roulis_gyr += Gx * float(T_ech) / 1000;
      tangage_gyr += Gy * float(T_ech) / 1000;
      lacet_gyr   += Gz * float(T_ech) / 1000;

      t0 = millis();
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
