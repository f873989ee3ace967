name: hand_slow_translation
description: "Moved slowly in the hand, little rotation (like BROAD's slow translations): 40 deg/s RMS, 0.2 g RMS, up to 1 Hz"
description_fr: "Centrale déplacée lentement à la main, en tournant peu (comme les translations lentes de BROAD) : 40 °/s RMS, 0,2 g RMS, jusqu'à 1 Hz."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 40, acc_rms_g: 0.2, bandwidth_hz: 1 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
