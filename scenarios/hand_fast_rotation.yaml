name: hand_fast_rotation
description: "Turned fast in the hand (like BROAD's fast rotations): 350 deg/s RMS, 0.4 g RMS, up to 2 Hz"
description_fr: "Centrale tournée vite à la main (comme les rotations rapides de BROAD) : 350 °/s RMS, 0,4 g RMS, jusqu'à 2 Hz."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 350, acc_rms_g: 0.4, bandwidth_hz: 2 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
