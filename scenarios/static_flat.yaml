name: static_flat
description: Board flat on the table at rest for 10 minutes (course §10.5, stability over time); gyro integrals drift, fused filters must not.
description_fr: "Centrale à plat sur la table, au repos pendant 10 minutes (cours §10.5, stabilité dans le temps) : les intégrales du gyromètre dérivent, les filtres de fusion ne doivent pas dériver."
duration_s: 600
seed: 1
setup: table
motion:
  - { hold_s: 600 }
outputs:
  truth_every: 10      # 100 Hz truth: 60,000 rows instead of 600,000
  video: false         # nothing moves
