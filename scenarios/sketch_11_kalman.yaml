name: sketch_11_kalman
description: The course's Kalman program (§11.5, with the Kalman library) on the rig - roll then pitch to ±45° and back; its printed Kalman angles scored against the truth.
description_fr: "Le programme Kalman du cours (§11.5, avec la bibliothèque Kalman) sur le support à cardans : ROULIS puis TANGAGE jusqu'à ±45° et retour ; les angles de Kalman qu'il affiche sont comparés aux angles réels du support."
duration_s: 24
seed: 1
setup: rig
motion:
  - { hold_s: 5 }
  - { move: { roll_deg: 45 }, for_s: 2 }
  - { hold_s: 2 }
  - { move: { roll_deg: -45 }, for_s: 3 }
  - { hold_s: 2 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { move: { pitch_deg: 45 }, for_s: 2 }
  - { hold_s: 2 }
  - { move: { pitch_deg: 0 }, for_s: 2 }
  - { hold_s: 2 }
firmware: { sketch: ../sketches/course/s11_5_kalman }
outputs: { serial: { angles: { roll: ROULIS Kalman, pitch: TANGAGE Kalman, convention: course } } }
