name: wedge_45
description: Board resting against the ledge of the 45° wedge face (course §5.1, §10.1); expected f = g (-sin 45°, 0, cos 45°).
description_fr: "Centrale posée contre la butée de la face à 45° de la cale pentée (cours §5.1, §10.1) ; on attend f = g·(−sin 45° ; 0 ; cos 45°)."
duration_s: 20
seed: 1
setup: { kind: wedge, wedge_deg: 45 }
firmware: { calibrate_accel: false, boot_s: 1 }   # on the wedge from the start: gyro-only calibration once it has settled
motion:
  - { hold_s: 20 }
