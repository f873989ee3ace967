name: spin_36dps
description: Board flat on the table turned about Z at 36 °/s, 180° in 5 s (course §5.2), 2 s still before and 5 s after.
description_fr: "Centrale à plat sur la table, tournée autour de Z à 36 °/s, soit 180° en 5 s (cours §5.2), immobile 2 s avant et 5 s après."
duration_s: 12
seed: 1
setup: table
firmware: { calibration_samples: 375 }   # 1.5 s at 250 Hz: done before the turn starts
motion:
  - { hold_s: 2 }
  - { rate: { yaw_dps: 36 }, for_s: 5 }
  - { hold_s: 5 }
