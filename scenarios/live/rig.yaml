# The live lab's default (imubench live): the three-gimbal rig, the course's estimators, the chip drawn from seed 1.
# Its motion is what you give live; the one here is only for `imubench run` (two seconds at rest).
name: live_rig
description: The three-gimbal rig in the live lab - turn its yaw, roll and pitch with the mouse, the sliders or the keys and watch the estimators follow (course §8.5.1, §9.4.2, §10).
description_fr: "Le support à trois cardans en direct : tournez LACET, ROULIS et TANGAGE à la souris, aux curseurs ou au clavier et regardez les estimateurs suivre (cours §8.5.1, §9.4.2, §10)."
duration_s: 2
seed: 1
setup: rig
motion:
  - { hold_s: 2 }
