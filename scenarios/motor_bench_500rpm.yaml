name: motor_bench_500rpm
description: The board on a motor shaft ramped from 0 to 500 rpm (course §5.2) - the gyro saturates above 32767 x 70 mdps = 2294 dps (382 rpm) at +-2000 dps.
description_fr: "La centrale sur l'arbre d'un moteur dont la vitesse monte de 0 à 500 tr/min (cours §5.2) : à ±2000 °/s, le gyromètre sature au-delà de 32767 × 70 mdps = 2294 °/s (382 tr/min)."
duration_s: 16
seed: 1
setup: motor_bench
physics: { blend_s: 2 }           # each 100 rpm step blends into the next: a smooth ramp
motion:
  - { hold_s: 3 }
  - { rate: { yaw_rpm: 100 }, for_s: 2 }
  - { rate: { yaw_rpm: 200 }, for_s: 2 }
  - { rate: { yaw_rpm: 300 }, for_s: 2 }
  - { rate: { yaw_rpm: 400 }, for_s: 2 }
  - { rate: { yaw_rpm: 500 }, for_s: 3 }
  - { hold_s: 2 }
