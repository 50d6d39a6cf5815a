name: clementine
shape: sphere
size_m: [0.028]
mass_kg: 0.08
friction: 0.7
stiffness_n_per_m: 8000
categories: [unseen, soft]
basis: A clementine, about 56 mm across and 80 g (a typical fruit; estimate from citrus's ~0.9 g/cm3 over a 92 cm3 ball), as a ball; its peel ~0.6-0.8; it gives as the practice lemon (8 kN/m, derived from the orange, data/sources/fragility.md S17, S40) and does not break under a hand's squeeze (as the orange, S40).
