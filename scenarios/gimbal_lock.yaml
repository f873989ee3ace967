name: gimbal_lock
description: On the rig, roll driven to 90 deg and through it to 110 deg while pitch and yaw move (course §13) - Euler-angle integration breaks, quaternions do not.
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
