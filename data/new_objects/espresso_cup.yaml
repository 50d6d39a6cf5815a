name: espresso_cup
shape: cylinder
size_m: [0.031, 0.058]
mass_kg: 0.12
friction: 0.45
categories: [unseen, small, hard]
basis: A thick-walled porcelain espresso cup (demitasse, handle not modelled), 62 mm across and 58 mm tall; such cups weigh about 100-150 g (an estimate from porcelain's ~2.4 g/cm3 over a 5 mm wall); glaze ~0.4-0.5 (as the mug).
