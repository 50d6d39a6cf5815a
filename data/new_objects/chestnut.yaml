name: chestnut
shape: sphere
size_m: [0.015]
mass_kg: 0.012
friction: 0.45
categories: [unseen, small, hard]
basis: A sweet chestnut in its shell, about 30 mm across and 12 g (a large nut; an estimate from ~0.9 g/cm3 over the 14 cm3 of a 30 mm ball), as a ball; its polished shell ~0.4-0.5.
