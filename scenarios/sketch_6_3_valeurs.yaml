name: sketch_6_3_valeurs
description: The course's second program (§6.3), compiled unchanged and run on the emulated Uno, on the 45° wedge - it prints X_raw, the library's X_réel and its own X_calc; expected X_réel ≈ -0.71 g (-sin 45°) and X_calc the same to the LSB.
description_fr: "Le deuxième programme du cours (§6.3), compilé sans modification et exécuté sur l'Uno émulé, sur la face à 45° de la cale pentée : il affiche X_raw, le X_réel de la bibliothèque et son propre X_calc ; on attend X_réel ≈ −0,71 g (−sin 45°) et le même X_calc au LSB près."
duration_s: 12
seed: 1
setup: { kind: wedge, wedge_deg: 45 }
motion:
  - { hold_s: 12 }
firmware: { sketch: ../sketches/course/s06_3_programme2_calcul, boot_s: 1 }
