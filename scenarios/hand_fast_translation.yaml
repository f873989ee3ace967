name: hand_fast_translation
description: "Shaken fast in the hand (like BROAD's fast translations): 1.3 g RMS (peaks of 4-5 g), 150 deg/s RMS, up to 2 Hz"
description_fr: "Centrale secouée vite à la main (comme les translations rapides de BROAD) : 1,3 g RMS (pics de 4 à 5 g), 150 °/s RMS, jusqu'à 2 Hz."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 150, acc_rms_g: 1.3, bandwidth_hz: 2 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
