name: s8_5_1_verification
description: TP §8.5.1 - the course's verification table on the rig (rotations of ±45/±60/±90° about X and ±45/±90° about Y, each held 3 s) - Ax, Ay, Az as the driver converts them (no calibration, so each device shows its own zero-g offsets) and the ROULIS and TANGAGE the students compute from them with choice 1. Worksheet - imubench worksheet scenarios/tp/s8_5_1_verification.yaml --class FILE --out DIR.
description_fr: "TP §8.5.1 : le tableau de vérification du cours sur le support à cardans (rotations de ±45°, ±60° et ±90° autour de X, de ±45° et ±90° autour de Y, chacune tenue 3 s) : Ax, Ay, Az tels que le pilote les convertit (sans étalonnage : chaque composant montre ses propres décalages de zéro) et le ROULIS et le TANGAGE que les élèves en déduisent avec le choix n°1."
duration_s: 59
seed: 1
setup: rig
firmware: { calibration_samples: 0 }
estimators: [accel_tilt]
motion:
  - { hold_s: 3 }
  - { move: { roll_deg: 90 }, for_s: 2 }
  - { hold_s: 3 }
  - { move: { roll_deg: 60 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { roll_deg: 45 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { roll_deg: -45 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { roll_deg: -60 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { roll_deg: -90 }, for_s: 1 }
  - { hold_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { move: { pitch_deg: 90 }, for_s: 2 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 45 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { pitch_deg: -45 }, for_s: 2 }
  - { hold_s: 3 }
  - { move: { pitch_deg: -90 }, for_s: 1.5 }
  - { hold_s: 3 }
  - { move: { pitch_deg: 0 }, for_s: 2 }
  - { hold_s: 3 }
