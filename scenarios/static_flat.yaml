name: static_flat
description: Board flat on the table at rest for 10 minutes (course §10.5, stability over time); gyro integrals drift, fused filters must not.
duration_s: 600
seed: 1
setup: table
motion:
  - { hold_s: 600 }
outputs:
  truth_every: 10      # 100 Hz truth: 60,000 rows instead of 600,000
  video: false         # nothing moves
