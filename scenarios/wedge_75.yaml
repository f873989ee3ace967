name: wedge_75
description: Board resting against the ledge of the 75° wedge face (course §5.1, §10.1); expected f = g (-sin 75°, 0, cos 75°).
duration_s: 5
seed: 1
setup: { kind: wedge, wedge_deg: 75 }
firmware: { calibrate_accel: false }   # the board is on the wedge from the start: calibrate the gyro only
motion:
  - { hold_s: 5 }
