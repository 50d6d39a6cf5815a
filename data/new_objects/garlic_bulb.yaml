name: garlic_bulb
shape: sphere
size_m: [0.0275]
mass_kg: 0.045
friction: 0.45
stiffness_n_per_m: 8000
categories: [unseen, irregular]
basis: A bulb of garlic, about 55 mm across and 45 g (a usual supermarket bulb; estimate), as a ball; papery skin ~0.4-0.5; the cloves under the skin give a little, a lumped 8000 N/m as the lemon's (data/sources/fragility.md; an estimate for garlic).
