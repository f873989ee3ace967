name: sketch_9_integration
description: The course's gyro integration (§9.4.1) on the table turned 180° at 36 °/s - its LACET Gyr, integrated on millis(), reaches ≈ 180° after the turn, then drifts by what its calibration left of the gyro offset.
description_fr: "L'intégration du gyromètre du cours (§9.4.1) sur la table tournée de 180° à 36 °/s : son LACET Gyr, intégré avec millis(), atteint environ 180° après la rotation, puis dérive de ce que l'étalonnage a laissé de l'offset du gyromètre."
duration_s: 20
seed: 1
setup: table
motion:
  - { hold_s: 4 }                  # still while the sketch calibrates (1000 samples)
  - { rate: { yaw_dps: 36 }, for_s: 5 }
  - { hold_s: 11 }
firmware: { sketch: ../sketches/course/s09_4_integration_gyro }
outputs: { serial: { angles: { roll: ROULIS Gyr, pitch: TANGAGE Gyr, yaw: LACET Gyr, convention: course } } }
