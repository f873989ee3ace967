name: wedge_75
description: Board resting against the ledge of the 75° wedge face (course §5.1, §10.1); expected f = g (-sin 75°, 0, cos 75°).
description_fr: "Centrale posée contre la butée de la face à 75° de la cale pentée (cours §5.1, §10.1) ; on attend f = g·(−sin 75° ; 0 ; cos 75°)."
duration_s: 20
seed: 1
setup: { kind: wedge, wedge_deg: 75 }
firmware: { calibrate_accel: false, boot_s: 1 }   # on the wedge from the start: gyro-only calibration once it has settled
motion:
  - { hold_s: 20 }
