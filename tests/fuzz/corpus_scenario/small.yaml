name: t
description: d
duration_s: 1
setup: { kind: rig, locked: [roll] }
chip: { errors: { ideal: true } }
firmware: { registers: { CTRL3_C: 0b00000110 } }
estimators: { madgwick: { beta: 0.2 } }
motion:
  - { sine: { pitch_deg: 5 }, freq_hz: 2, for_s: 1 }
