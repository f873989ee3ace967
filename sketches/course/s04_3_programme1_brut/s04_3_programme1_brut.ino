/*
 * s04_3_programme1_brut - cours §4.3, « premier programme » : valeurs brutes et valeurs calculées par la bibliothèque.
 * Seule correction : les six lectures « brutes » utilisent readRaw…() (le cours écrit readFloat…(), ce qui range des g
 * tronqués dans des int16_t ; voir la variante s04_3_programme1_brut_tel_quel).
 * Scénario : static_flat, wedge_45, spin_36dps. Voir sketches/README.md pour les valeurs attendues.
 */
#include "LSM6DS3.h"
#include "Wire.h"

LSM6DS3 myIMU(I2C_MODE, 0x6A);

int16_t ax_brut, ay_brut, az_brut, gx_brut, gy_brut, gz_brut;

void setup() {
    Serial.begin(115200);
    if (myIMU.begin() != 0) {
        Serial.println("Problème de connexion avec la centrale");
    } else {
        Serial.println("Centrale prête à fonctionner ! ");
    }
}

void loop() {
    ax_brut = myIMU.readRawAccelX(); // corrigé : readRawAccelX() (le cours écrit readFloatAccelX())
    ay_brut = myIMU.readRawAccelY(); // corrigé : readRawAccelY() (le cours écrit readFloatAccelY())
    az_brut = myIMU.readRawAccelZ(); // corrigé : readRawAccelZ() (le cours écrit readFloatAccelZ())
    gx_brut = myIMU.readRawGyroX(); // corrigé : readRawGyroX() (le cours écrit readFloatGyroX())
    gy_brut = myIMU.readRawGyroY(); // corrigé : readRawGyroY() (le cours écrit readFloatGyroY())
    gz_brut = myIMU.readRawGyroZ(); // corrigé : readRawGyroZ() (le cours écrit readFloatGyroZ())

    float ax_biblio = myIMU.readFloatAccelX();
    float ay_biblio = myIMU.readFloatAccelY();
    float az_biblio = myIMU.readFloatAccelZ();
    float gx_biblio = myIMU.readFloatGyroX();
    float gy_biblio = myIMU.readFloatGyroY();
    float gz_biblio = myIMU.readFloatGyroZ();

    Serial.println(" -- Accélémètre : --");
    Serial.print("X_raw="); Serial.print(ax_brut); Serial.print("-X_réel="); Serial.print(ax_biblio,2); Serial.println("g");
    Serial.print("Y_raw="); Serial.print(ay_brut); Serial.print("-Y_réel="); Serial.print(ay_biblio,2); Serial.println("g");
    Serial.print("Z_raw="); Serial.print(az_brut); Serial.print("-Z_réel="); Serial.print(az_biblio,2); Serial.println("g");
    Serial.println(" -- Gyromètre : --");
    Serial.print("X_raw="); Serial.print(gx_brut); Serial.print("-X_réel="); Serial.print(gx_biblio,2); Serial.println(" °/S");
    Serial.print("Y_raw="); Serial.print(gy_brut); Serial.print("-Y_réel="); Serial.print(gy_biblio,2); Serial.println(" °/S");
    Serial.print("Z_raw="); Serial.print(gz_brut); Serial.print("-Z_réel="); Serial.print(gz_biblio,2); Serial.println(" °/S");
    Serial.println();
    delay(500);
}
