name: loop_jitter
description: The rig sketch's 250 Hz loop on millis() (course §9.4.1, §10.3) when each pass takes 4.5 ms (Serial prints) - the real period is 5 ms; what assumes 4 ms drifts.
duration_s: 12
seed: 1
setup: table
firmware: { loop_hz: 250, clock: millis, loop_cost_us: 4500, calibration_samples: 300 }
motion:
  - { hold_s: 2 }
  - { rate: { yaw_dps: 90 }, for_s: 8 }
  - { hold_s: 2 }
