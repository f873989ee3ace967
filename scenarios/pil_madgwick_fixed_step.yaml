name: pil_madgwick_fixed_step
description: "Lesson (course §11.4): Madgwick's begin(f) must be the loop's real rate. The sketch asks for 250 Hz as the rig's does, but on the Uno its pass costs about 8.3 ms, so the loop runs at about 121 Hz; built with the Arduino library's fixed step (begin(250), updateIMU without dt), Madgwick integrates 4 ms per pass, i.e. 121/250 = 0.48 of every rotation: the 90° turn reads about 43°, and the tilt lags by up to 37°. The complementary and Kalman filters, given the measured dt, are right. The fix: the dt of each pass (pil_rig_sweep), or a rate the pass sustains."
description_fr: "Leçon (cours §11.4) : la fréquence f de begin(f) de Madgwick doit être celle de la boucle réelle. Le programme demande 250 Hz comme celui du support, mais sur l'Uno un passage dure environ 8,3 ms : la boucle tourne à environ 121 Hz. Compilé avec le pas fixe de la bibliothèque Arduino (begin(250), updateIMU sans dt), Madgwick intègre 4 ms par passage, soit 121/250 = 0,48 de chaque rotation : le quart de tour se lit environ 43° et l'inclinaison est en retard de 37° au plus. Les filtres complémentaire et de Kalman, qui reçoivent le dt mesuré, sont justes. Le remède : le dt de chaque passage (pil_rig_sweep), ou une fréquence que le passage peut tenir."
duration_s: 20
seed: 1
setup: rig
motion:
  - { hold_s: 4 }                          # still while the sketch calibrates (300 samples at ~121 Hz: 2.5 s)
  - { move: { yaw_deg: 90 }, for_s: 2 }     # level: a turn only the gyro sees (no accelerometer correction)
  - { hold_s: 1 }
  - { move: { roll_deg: 60 }, for_s: 2 }
  - { move: { roll_deg: -60 }, for_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { move: { pitch_deg: 60 }, for_s: 2 }
  - { move: { pitch_deg: 0 }, for_s: 2 }
  - { hold_s: 2 }
firmware: { mode: pil, loop_hz: 250, calibration_samples: 300, serial_every: 25, madgwick_fixed_step: true }
