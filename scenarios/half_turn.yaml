name: half_turn
description: Flat on the table, turned 270 deg about Z, beyond the half turn (course §10.4) - the gyro angle must wrap at +-180 deg.
description_fr: "Centrale à plat sur la table, tournée de 270° autour de Z, au-delà du demi-tour (cours §10.4) : l'angle du gyromètre doit être ramené dans l'intervalle ±180°."
duration_s: 13
seed: 1
setup: table
firmware: { calibration_samples: 375 }   # 1.5 s at 250 Hz
motion:
  - { hold_s: 2 }
  - { rate: { yaw_dps: 45 }, for_s: 6 }
  - { hold_s: 5 }
