name: verification_table
description: The course's verification table (§8.5.1) on the rig - rotations of +-45/+-60/+-90 deg about X and +-45/+-90 deg about Y, each held 3 s.
description_fr: "Le tableau de vérification du cours (§8.5.1) sur le support à cardans : rotations de ±45°, ±60° et ±90° autour de X, de ±45° et ±90° autour de Y, chacune tenue 3 s."
duration_s: 59
seed: 1
setup: rig
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates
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
