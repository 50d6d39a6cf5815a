name: walnut
shape: sphere
size_m: [0.016]
mass_kg: 0.012
friction: 0.6
categories: [unseen, small, hard]
basis: A walnut in its shell, about 32 mm, 10-14 g; its ridged shell ~0.5-0.7.
