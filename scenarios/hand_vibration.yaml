name: hand_vibration
description: "Moved in the hand with a phone's vibration motor on the board (like BROAD's vibration): 200 Hz, 1.5 g, 180 deg/s RMS"
description_fr: "Centrale déplacée à la main avec le vibreur d'un téléphone fixé sur la carte (comme l'essai « vibration » de BROAD) : 200 Hz, 1,5 g, 180 °/s RMS."
duration_s: 63
seed: 1
setup: hand
physics: { timestep_s: 0.0002 }
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 180, acc_rms_g: 0.3, bandwidth_hz: 1.5, vibration_hz: 200, vibration_g: 1.5 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
