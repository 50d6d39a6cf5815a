name: sugar_cube
shape: box
size_m: [0.016, 0.016, 0.011]
mass_kg: 0.003
friction: 0.6
categories: [unseen, small, rough]
basis: A sugar cube, about 16 x 16 x 11 mm, about 3 g (an estimate from sucrose's 1.59 g/cm3 packed at about 0.7); its crystals ~0.5-0.7 (an estimate).
