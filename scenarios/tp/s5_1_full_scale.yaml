name: s5_1_full_scale
description: TP §5.1 - the board shaken vigorously along X on the table (5 Hz, 3 cm, peaks of 3 g) with the accelerometer set to a full scale the students must find from the extreme values they read (it saturates); no calibration, no hold long enough for a verification table. Worksheet - imubench worksheet scenarios/tp/s5_1_full_scale.yaml --class FILE --out DIR.
description_fr: "TP §5.1 : la carte secouée vigoureusement selon X sur la table (5 Hz, 3 cm, pointes de 3 g), l'accéléromètre réglé sur une pleine échelle que les élèves doivent retrouver à partir des valeurs extrêmes qu'ils lisent (il sature) ; pas d'étalonnage, pas de palier assez long pour un tableau de vérification."
duration_s: 8
seed: 1
setup: table
firmware: { calibration_samples: 0, registers: { CTRL1_XL: 0x60 } }
estimators: [accel_tilt]
motion:
  - { hold_s: 1.5 }
  - { sine: { x_m: 0.03 }, freq_hz: 5, for_s: 5, fade_s: 0.15 }
  - { hold_s: 1.5 }
