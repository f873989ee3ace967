name: pil_rig_sweep
description: The rig sweep with the example sketch's own binary on an emulated Uno (processor in the loop) - the sketch runs at its own 100 Hz, which its pass (about 7.5 ms) sustains, and every filter, Madgwick included, steps the measured dt, so it agrees with host mode's rig_sweep.
description_fr: "Le balayage du support à cardans avec le binaire du programme d'exemple lui-même, sur un Uno émulé (processeur dans la boucle) : le programme tourne à ses propres 100 Hz, que son passage (environ 7,5 ms) permet de tenir, et chaque filtre, Madgwick compris, avance du dt mesuré ; les résultats concordent donc avec ceux de rig_sweep en mode hôte."
duration_s: 28
seed: 1
setup: rig
motion:
  - { hold_s: 3 }
  - { move: { roll_deg: 60 }, for_s: 2 }
  - { move: { roll_deg: -60 }, for_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { move: { pitch_deg: 60 }, for_s: 2 }
  - { move: { pitch_deg: -60 }, for_s: 3 }
  - { move: { pitch_deg: 0 }, for_s: 2 }
  - { move: { roll_deg: 45, pitch_deg: -30, yaw_deg: 30 }, for_s: 2.5 }
  - { move: { roll_deg: -30, pitch_deg: 50, yaw_deg: -20 }, for_s: 3 }
  - { sine: { roll_deg: 15, pitch_deg: 10 }, freq_hz: 0.5, for_s: 2 }
  - { move: { roll_deg: 0, pitch_deg: 0, yaw_deg: 0 }, for_s: 2.5 }
  - { hold_s: 1 }
firmware: { mode: pil }
