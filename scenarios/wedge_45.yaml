name: wedge_45
description: Board resting against the ledge of the 45° wedge face (course §5.1, §10.1); expected f = g (-sin 45°, 0, cos 45°).
duration_s: 5
seed: 1
setup: { kind: wedge, wedge_deg: 45 }
firmware: { calibrate_accel: false }   # the board is on the wedge from the start: calibrate the gyro only
motion:
  - { hold_s: 5 }
