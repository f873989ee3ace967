name: s9_4_integration
description: TP §9.4 - the board flat on the table turned 180° about Z at 36 °/s (5 s); the gyro calibrated on its first 250 samples at rest (1 s), the accelerometer not. The students find their device's gyro offsets, the mean rate during the turn and the angle turned by summing G·Δt (§9.2). Worksheet - imubench worksheet scenarios/tp/s9_4_integration.yaml --class FILE --out DIR.
description_fr: "TP §9.4 : la carte à plat sur la table, tournée de 180° autour de Z à 36 °/s (5 s) ; le gyromètre étalonné sur ses 250 premiers échantillons au repos (1 s), l'accéléromètre non. Les élèves trouvent les décalages du gyromètre de leur composant, la vitesse moyenne pendant le demi-tour et l'angle parcouru en sommant G·Δt (§9.2)."
duration_s: 8.8
seed: 1
setup: table
firmware: { calibration_samples: 250, calibrate_accel: false }
estimators: [gyro_naive]
motion:
  - { hold_s: 1.9 }                # still while the firmware calibrates (1 s); under 2 s: no verification table
  - { rate: { yaw_dps: 36 }, for_s: 5 }
  - { hold_s: 1.9 }
