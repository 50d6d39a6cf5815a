name: deodorant_spray
shape: cylinder
size_m: [0.0225, 0.15]
mass_kg: 0.14
friction: 0.35
categories: [unseen, slippery, hard]
basis: A 150 ml deodorant aerosol, 45 mm across and 15 cm tall with its cap, about 100 g of contents and a 35-40 g aluminium can; painted aluminium ~0.3-0.4.
