# The live lab on the table (imubench live scenarios/live/table.yaml): slide it along X and Y and turn it about Z.
name: live_table
description: The table in the live lab - slide it along X and Y and turn it about its vertical axis (course §9.4, §11).
description_fr: "La table en direct : faites-la glisser selon X et Y et tournez-la autour de la verticale (cours §9.4, §11)."
duration_s: 2
seed: 1
setup: table
motion:
  - { hold_s: 2 }
