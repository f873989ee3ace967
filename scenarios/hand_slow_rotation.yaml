name: hand_slow_rotation
description: "Held in the hand and turned slowly (like BROAD's slow rotations): 90 deg/s RMS, 0.12 g RMS, up to 1 Hz - synthetic, seeded"
description_fr: "Centrale tenue à la main et tournée lentement (comme les rotations lentes de BROAD) : 90 °/s RMS, 0,12 g RMS, jusqu'à 1 Hz ; mouvement synthétique, tiré à partir de la graine."
duration_s: 63
seed: 1
setup: hand
motion:
  - { hold_s: 3 }                  # still while the firmware calibrates (500 samples at 250 Hz)
  - { hand: { rate_rms_dps: 90, acc_rms_g: 0.12, bandwidth_hz: 1 }, for_s: 60 }
outputs: { video: { enabled: true, camera: front } }
