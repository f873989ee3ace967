name: rig_sweep
description: On the three-gimbal rig, roll and pitch moved through ±60° one after the other and then together, with some yaw (course §10.2).
description_fr: "Sur le support à trois cardans, ROULIS et TANGAGE amenés à ±60° l'un après l'autre puis ensemble, avec un peu de LACET (cours §10.2)."
duration_s: 28
seed: 1
setup: rig
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { move: { roll_deg: 60 }, for_s: 2 }
  - { move: { roll_deg: -60 }, for_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { move: { pitch_deg: 60 }, for_s: 2 }
  - { move: { pitch_deg: -60 }, for_s: 3 }
  - { move: { pitch_deg: 0 }, for_s: 2 }
  - { move: { roll_deg: 45, pitch_deg: -30, yaw_deg: 30 }, for_s: 2.5 }
  - { move: { roll_deg: -30, pitch_deg: 50, yaw_deg: -20 }, for_s: 3 }
  - { sine: { roll_deg: 15, pitch_deg: 10 }, freq_hz: 0.5, for_s: 2 }
  - { move: { roll_deg: 0, pitch_deg: 0, yaw_deg: 0 }, for_s: 2.5 }
  - { hold_s: 1 }
