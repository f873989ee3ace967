name: loop_jitter
description: The rig sketch's 250 Hz loop on millis() (course §9.4.1, §10.3) when each pass takes 4.5 ms (Serial prints) - the real period is 5 ms; what assumes 4 ms drifts.
description_fr: "La boucle à 250 Hz du programme du support, cadencée par millis() (cours §9.4.1, §10.3), quand chaque passage dure 4,5 ms (affichages sur le port série) : la période réelle est de 5 ms, et tout calcul qui suppose 4 ms dérive."
duration_s: 12
seed: 1
setup: table
firmware: { loop_hz: 250, clock: millis, loop_cost_us: 4500, calibration_samples: 300 }
motion:
  - { hold_s: 2 }
  - { rate: { yaw_dps: 90 }, for_s: 8 }
  - { hold_s: 2 }
