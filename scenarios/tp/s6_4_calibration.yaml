name: s6_4_calibration
description: TP §6.4 - the board at rest, flat on the table; the firmware's etalonnage() averages its first 500 samples and rectifies Az to +1 g. The students compute their own device's six offsets from the raw samples (in LSB and in °/s or mg), then check that the calibrated accelerometer reads (0, 0, 1 g). Worksheet - imubench worksheet scenarios/tp/s6_4_calibration.yaml --class FILE --out DIR.
description_fr: "TP §6.4 : la carte au repos, à plat sur la table ; l'etalonnage() du firmware moyenne ses 500 premiers échantillons et ramène Az à +1 g. Les élèves calculent les six décalages de leur propre composant à partir des échantillons bruts (en LSB, puis en °/s ou en mg), puis vérifient que l'accéléromètre étalonné lit (0, 0, 1 g)."
duration_s: 6
seed: 1
setup: table
firmware: { calibration_samples: 500 }
estimators: [accel_tilt]
motion:
  - { hold_s: 6 }
