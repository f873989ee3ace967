name: static_flat
description: Board flat on the table at rest, course §5.1 and §10.5 (what every estimator does when nothing moves).
duration_s: 60
seed: 1
setup: table
motion:
  - { hold_s: 60 }
