/*
 * s16_registres - cours §16 (annexe « lecture des valeurs avec les registres ») : Wire seul, sans la bibliothèque
 * LSM6DS3 : LECTURE_REGISTRES() / ECRITURE_REGISTRE() (§16.1), reglage_LM6DS3() (§16.2, ±16 g et ±2000 °/s, BLE),
 * lecture_valeurs_brutes() (§16.3, adresses 28h et 22h remplies) et une boucle d'affichage.
 * Correction : CTRL3_C = 0b00000110 (IF_INC + BLE, valeur de l'annexe §17) au lieu de 0b00000010 : sans IF_INC la lecture de
 * 6 octets relit le même registre (variante tel quel : s16_registres_tel_quel).
 * Scénarios : static_flat, wedge_45, spin_36dps, verification_table. Valeurs attendues : sketches/README.md.
 */
#define sensi_acc      488   // A FAIRE (rempli) : µg/LSB à ±16 g (réglage CTRL1_XL du §16.2)
#define sensi_gyr      70000 // A FAIRE (rempli) : µdps/LSB à ±2000 °/s (réglage CTRL2_G du §16.2)

#include <Wire.h> //Intégration de la bibliothèque "wire" pour la gestion de l'I2C

void setup()
{
    Serial.begin(115200); // A FAIRE (rempli) : moniteur série à 115200 bauds, comme dans les programmes précédents
    Wire.begin();           //lancement de la fonction communication
    reglage_LM6DS3(); // A FAIRE (rempli) : « qu'il convient d'appeler dans la routine setup() » (§16.2)
}

void LECTURE_REGISTRES( uint8_t Add_module, uint8_t Add_Registre, uint8_t Nregistres,
uint8_t * pTableau )
{
    //Initialisation de la connexion avec le module (Adresse : du module)
    Wire.beginTransmission(Add_module);
    //Définition de l'adresse du PREMIER registre
    Wire.write(Add_Registre);
    //Arrêt de l'envoie d'informations sur l'I2C
    Wire.endTransmission();
    //Requette de lecture des n octets
    Wire.requestFrom(Add_module, Nregistres);
    //initialisation d'une variable de comptage
    uint8_t index=0;
    //Boucle Tant que des octets sont disponibles, enregistrer la valeur de chaque octet dans le tableau et incrémenter l'index // corrigé : commentaire coupé en deux lignes par la mise en page du document (la 2e ligne n'était plus un commentaire)
    while ( Wire.available() ) pTableau[index++] = Wire.read();
}

void ECRITURE_REGISTRE( uint8_t Add_module, uint8_t Add_Registre, uint8_t Valeur )
{
    //Initialisation de la connexion avec le module (Adresse : du module)
    Wire.beginTransmission(Add_module);
    //Définition de l'adresse du registre
    Wire.write(Add_Registre);
    //Ecriture de la valeur
    Wire.write(Valeur);
    //Arrêt de l'envoie d'informations sur l'I2C
    Wire.endTransmission();
}

void reglage_LM6DS3()
{
    /* -- REGISTRE : FUNC_CFG_ACCESS (01h) : Désactive (/active) les fonctions embarquées */
    ECRITURE_REGISTRE( 0x6A , 0x01 , 0b00000000 );

    /* -- REGISTRE : ORIENT_CFG_G (0Bh) Angular rate sensor sign and orientation register */
    ECRITURE_REGISTRE( 0x6A , 0x0B , 0b00000000 );

    /* -- REGISTRE : CTRL1_XL (10h) Linear acceleration sensor control register 1 */
    ECRITURE_REGISTRE( 0x6A , 0x10 , 0b01100100 ); /* ±16g et autres réglages par défaut */

    /* -- REGISTRE : CTRL2_G (11h) Angular rate sensor control register 2 */
    ECRITURE_REGISTRE( 0x6A , 0x11 , 0b01101100 ); /* ±2000°/s et autres réglages par
défaut */

    /* -- REGISTRE : CTRL3_C (12h) Control register 3 */
    ECRITURE_REGISTRE( 0x6A , 0x12 , 0b00000110 ); /* activation du BLE MSB @ Lower adress */ // corrigé : 0b00000110 = IF_INC + BLE (annexe §17 « REGLAGE = 0b 0000 0110 ») ; le listing écrit 0b00000010 (sans IF_INC)

    /* -- REGISTRE : CTRL4_C (13h) Control register 4 */
    ECRITURE_REGISTRE( 0x6A , 0x13 , 0b10000000 );

    /* -- REGISTRE : CTRL5_C (14h) Control register 5 */
    ECRITURE_REGISTRE( 0x6A , 0x14 , 0b00000000 );

    /* -- REGISTRE : CTRL6_C (15h) Control register 6 */
    ECRITURE_REGISTRE( 0x6A , 0x15 , 0b00000000 );

    /* -- REGISTRE : CTRL7_G (16h) Angular rate sensor control register 7 */
    ECRITURE_REGISTRE( 0x6A , 0x16 , 0b00000000 );

    /* -- REGISTRE : CTRL8_XL (17h) Linear acceleration sensor control register 8 */
    ECRITURE_REGISTRE( 0x6A , 0x17 , 0b00000000 );

    /* -- REGISTRE : CTRL9_XL (18h) Linear acceleration sensor control register 9 (r/w) */
    ECRITURE_REGISTRE( 0x6A , 0x18 , 0b00111000 );

    /* -- REGISTRE : CTRL10_C (19h) Control register 10 (r/w) */
    ECRITURE_REGISTRE( 0x6A , 0x19 , 0b00111000 );
}

//Variables pour la lecture des valeurs brutes d'accéléromètre
    int16_t      ax_brut, ay_brut, az_brut;
//Variables pour la lecture des valeurs brutes des vitesses angulaires (gyromètre)
    int16_t      gx_brut, gy_brut, gz_brut;

void lecture_valeurs_brutes()
{
    //Variable locale pour déclarer un pointeur vers un tableau dynamique de 6 valeurs
    uint8_t pTampon[6];

    LECTURE_REGISTRES( 0x6A , 0x28 , 6 , pTampon ); // A FAIRE (rempli) : OUTX_L_XL (28h), premier des 6 registres de l'accéléromètre
    ax_brut=(pTampon[0] << 8 | pTampon[1] );
    ay_brut=(pTampon[2] << 8 | pTampon[3] );
    az_brut=(pTampon[4] << 8 | pTampon[5] );

    LECTURE_REGISTRES( 0x6A , 0x22 , 6 , pTampon ); // A FAIRE (rempli) : OUTX_L_G (22h), premier des 6 registres du gyromètre
    gx_brut=( pTampon[0] << 8 | pTampon[1] );
    gy_brut=( pTampon[2] << 8 | pTampon[3] );
    gz_brut=( pTampon[4] << 8 | pTampon[5] );
}

void loop() // A FAIRE (rempli) : boucle d'acquisition et d'affichage (le cours ne la donne pas), sur le modèle du §6.3
{
  lecture_valeurs_brutes(); // A FAIRE (rempli) : les 12 registres, accéléromètre puis gyromètre

  Serial.println(" -- Accéléromètre : --"); // A FAIRE (rempli) : affichage comme au §6.3
  Serial.print(" - X_raw = "); Serial.print(ax_brut); Serial.print(" - X_calc = "); Serial.print(float(ax_brut) * sensi_acc / 1000000, 2); Serial.println(" g"); // A FAIRE (rempli) : affichage
  Serial.print(" - Y_raw = "); Serial.print(ay_brut); Serial.print(" - Y_calc = "); Serial.print(float(ay_brut) * sensi_acc / 1000000, 2); Serial.println(" g"); // A FAIRE (rempli) : affichage
  Serial.print(" - Z_raw = "); Serial.print(az_brut); Serial.print(" - Z_calc = "); Serial.print(float(az_brut) * sensi_acc / 1000000, 2); Serial.println(" g"); // A FAIRE (rempli) : affichage
  Serial.println(" -- Gyromètre : --"); // A FAIRE (rempli) : affichage
  Serial.print(" - X_raw = "); Serial.print(gx_brut); Serial.print(" - X_calc = "); Serial.print(float(gx_brut) * sensi_gyr / 1000000, 2); Serial.println(" °/s"); // A FAIRE (rempli) : affichage
  Serial.print(" - Y_raw = "); Serial.print(gy_brut); Serial.print(" - Y_calc = "); Serial.print(float(gy_brut) * sensi_gyr / 1000000, 2); Serial.println(" °/s"); // A FAIRE (rempli) : affichage
  Serial.print(" - Z_raw = "); Serial.print(gz_brut); Serial.print(" - Z_calc = "); Serial.print(float(gz_brut) * sensi_gyr / 1000000, 2); Serial.println(" °/s"); // A FAIRE (rempli) : affichage
  Serial.println(); // A FAIRE (rempli) : ligne vide entre deux mesures
  delay(500); // A FAIRE (rempli) : une mesure toutes les 500 ms, comme au §6.3
}
