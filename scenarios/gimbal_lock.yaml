name: gimbal_lock
description: On the rig, roll driven to 90 deg and through it to 110 deg while pitch and yaw move (course §13) - Euler-angle integration breaks, quaternions do not.
description_fr: "Sur le support à cardans, ROULIS amené à 90° puis au-delà, jusqu'à 110°, pendant que TANGAGE et LACET bougent (cours §13) : l'intégration des angles d'Euler diverge, celle des quaternions non."
duration_s: 16
seed: 1
setup: rig
motion:
  - { hold_s: 3 }
  - { move: { roll_deg: 90, pitch_deg: 20 }, for_s: 3 }
  - { move: { roll_deg: 110, yaw_deg: 30, pitch_deg: -20 }, for_s: 2 }
  - { move: { roll_deg: 80, pitch_deg: 10 }, for_s: 2 }
  - { move: { roll_deg: 0, pitch_deg: 0, yaw_deg: 0 }, for_s: 3 }
  - { hold_s: 3 }
