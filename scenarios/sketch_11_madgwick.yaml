name: sketch_11_madgwick
description: "The course's Madgwick program (§11.4) on the table turned 180° - begin(100) while its loop updates the filter more slowly (its reads and prints cost more than 10 ms), so Madgwick's LACET turns less than the gyro sum's - the lesson that begin() must match the loop."
description_fr: "Le programme Madgwick du cours (§11.4) sur la table tournée de 180° : begin(100) alors que sa boucle met à jour le filtre moins souvent (ses lectures et ses affichages prennent plus de 10 ms), si bien que le LACET de Madgwick tourne moins que la somme du gyromètre. La leçon : begin() doit correspondre à la boucle."
duration_s: 16
seed: 1
setup: table
motion:
  - { hold_s: 4 }
  - { rate: { yaw_dps: 36 }, for_s: 5 }
  - { hold_s: 7 }
firmware: { sketch: ../sketches/course/s11_4_madgwick }
outputs: { serial: { angles: { roll: ROULIS Madgwick, pitch: TANGAGE Madgwick, yaw: LACET Madgwick, convention: madgwick } } }
