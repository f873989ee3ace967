name: shake
description: Vigorous shaking along X on the table (course §5.1), 5 Hz, 3 cm, peaks of 3 g - nothing clips at the library's +-16 g; with CTRL1_XL 0x60 (+-2 g) it does.
description_fr: "Secousses vigoureuses selon X sur la table (cours §5.1), 5 Hz, 3 cm, pics de 3 g : rien ne sature à ±16 g, la pleine échelle réglée par la bibliothèque ; avec CTRL1_XL = 0x60 (±2 g), l'accéléromètre sature."
duration_s: 10
seed: 1
setup: table
motion:
  - { hold_s: 3 }
  - { sine: { x_m: 0.03 }, freq_hz: 5, for_s: 5, fade_s: 0.15 }   # 3/4 period in and out: peaks within 8 % of 3 g
  - { hold_s: 2 }
