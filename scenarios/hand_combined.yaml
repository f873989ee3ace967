name: hand_combined
description: "Fast rotation and translation together with a 3 s rest every 20 s (like BROAD's long mixed trials): 300 deg/s, 1 g RMS"
description_fr: "Rotation et translation rapides à la fois, avec un repos de 3 s toutes les 20 s (comme les longs essais mixtes de BROAD) : 300 °/s et 1 g RMS."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 300, acc_rms_g: 1.0, bandwidth_hz: 2, rest_every_s: 20, rest_s: 3 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
