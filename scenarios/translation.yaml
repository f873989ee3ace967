name: translation
description: Moved back and forth along X on the table without tilting (course §10.6), 15 cm at 0.5 Hz (0.15 g) - the accelerometer's angles are fooled.
description_fr: "Centrale déplacée en va-et-vient selon X sur la table, sans inclinaison (cours §10.6), 15 cm à 0,5 Hz (0,15 g) : les angles calculés avec l'accéléromètre sont faussés."
duration_s: 15
seed: 1
setup: table
motion:
  - { hold_s: 3 }
  - { sine: { x_m: 0.15 }, freq_hz: 0.5, for_s: 10 }
  - { hold_s: 2 }
