name: temperature_ramp
description: Board at rest while the die warms from 25 to 45 deg C over 2 minutes - the bias drift (0.05 dps/degC, 0.5 mg/degC typ.) moves the gyro integrals.
description_fr: "Centrale au repos pendant que la puce chauffe de 25 à 45 °C en 2 minutes : la dérive des offsets avec la température (0,05 °/s/°C et 0,5 mg/°C typiques) fait dériver les intégrales du gyromètre."
duration_s: 120
seed: 1
setup: table
temperature: { start_c: 25, end_c: 45 }
motion:
  - { hold_s: 120 }
outputs:
  truth_every: 10
  video: false
