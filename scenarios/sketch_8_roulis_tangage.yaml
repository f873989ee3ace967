name: sketch_8_roulis_tangage
description: The course's ROULIS / TANGAGE program (§8.5.1) on the rig through the verification positions (±45°, ±90° about X, then about Y) - its printed accelerometer angles scored against the truth in the course's choice 1; at ±90° of roll its TANGAGE is undefined (§8.4).
description_fr: "Le programme ROULIS / TANGAGE du cours (§8.5.1) sur le support à cardans, à travers les positions du tableau de vérification (±45°, ±90° autour de X, puis autour de Y) : les angles qu'il calcule avec l'accéléromètre sont comparés aux angles réels, dans le choix n°1 du cours ; à ROULIS ±90°, son TANGAGE n'est pas défini (§8.4)."
duration_s: 30
seed: 1
setup: rig
motion:
  - { hold_s: 5 }                  # still while the sketch calibrates (1000 samples)
  - { move: { roll_deg: 45 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { roll_deg: -45 }, for_s: 2 }
  - { hold_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 1.5 }
  - { move: { pitch_deg: 45 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { pitch_deg: -45 }, for_s: 2 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 0 }, for_s: 1.5 }
  - { hold_s: 2 }
firmware: { sketch: ../sketches/course/s08_5_roulis_tangage }
outputs: { serial: { angles: { roll: ROULIS Acc, pitch: TANGAGE Acc, convention: choice1 } } }
