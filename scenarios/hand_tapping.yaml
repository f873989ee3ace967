name: hand_tapping
description: "Moved in the hand and tapped about once a second (like BROAD's tapping): 8 g taps of 10 ms along Z, 180 deg/s RMS"
description_fr: "Centrale déplacée à la main et tapotée environ une fois par seconde (comme l'essai « tapping » de BROAD) : chocs de 8 g pendant 10 ms selon Z, 180 °/s RMS."
duration_s: 63
seed: 1
setup: hand
physics: { timestep_s: 0.0005 }
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 180, acc_rms_g: 0.3, bandwidth_hz: 1.5, taps_per_s: 1, tap_g: 8 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
