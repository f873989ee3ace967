name: pil_serial_slowdown
description: Processor in the loop, the sketch printing its lines on every pass at 115200 baud - the loop's period and jitter come from the prints filling the UART buffer (no loop_cost_us).
description_fr: "Processeur dans la boucle, le programme affichant ses lignes à chaque passage à 115200 bauds : la période de la boucle et sa gigue viennent des affichages qui remplissent le tampon de l'UART (sans loop_cost_us)."
duration_s: 12
seed: 1
setup: rig
motion:
  - { hold_s: 3 }
  - { move: { roll_deg: 45 }, for_s: 2 }
  - { move: { roll_deg: -45 }, for_s: 3 }
  - { move: { roll_deg: 0 }, for_s: 2 }
  - { hold_s: 2 }
firmware: { mode: pil, serial_every: 1 }
