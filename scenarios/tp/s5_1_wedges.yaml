name: s5_1_wedges
description: TP §5.1 - the accelerometer at rest on the wedge's angles, the rig's pitch ring set flat, then at 45°, 60°, 75° and 90° (the wedge's faces and the vertical), each held 3 s; no calibration yet (§6.4 comes later), so each device shows its own zero-g offsets. Worksheet - imubench worksheet scenarios/tp/s5_1_wedges.yaml --class FILE --out DIR.
description_fr: "TP §5.1 : l'accéléromètre au repos aux angles de la cale, l'anneau de TANGAGE du support d'abord à plat, puis à 45°, 60°, 75° et 90° (les faces de la cale et la verticale), chaque position tenue 3 s ; pas encore d'étalonnage (il vient au §6.4) : chaque composant montre ses propres décalages de zéro."
duration_s: 22.5
seed: 1
setup: rig
firmware: { calibration_samples: 0 }
estimators: [accel_tilt]
motion:
  - { hold_s: 3 }
  - { move: { pitch_deg: 45 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 60 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 75 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 90 }, for_s: 1 }
  - { hold_s: 3 }
