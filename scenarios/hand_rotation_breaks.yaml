name: hand_rotation_breaks
description: "Turned in the hand with a 3 s rest every 12 s (like BROAD's rotations with breaks): 200 deg/s RMS, 0.25 g RMS"
description_fr: "Centrale tournée à la main avec un repos de 3 s toutes les 12 s (comme les rotations avec pauses de BROAD) : 200 °/s RMS, 0,25 g RMS."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 200, acc_rms_g: 0.25, bandwidth_hz: 1.5, rest_every_s: 12, rest_s: 3 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
