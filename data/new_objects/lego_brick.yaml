name: lego_brick
shape: box
size_m: [0.0318, 0.0158, 0.0114]
mass_kg: 0.0023
friction: 0.4
categories: [unseen, small, hard]
basis: A LEGO 2 x 4 brick lying on its base, 31.8 x 15.8 mm and 11.4 mm tall with its studs (9.6 mm body, 1.8 mm studs; the 8 mm module), about 2.3 g; ABS ~0.3-0.5; the studs as part of a solid box.
