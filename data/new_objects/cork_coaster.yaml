name: cork_coaster
shape: cylinder
size_m: [0.05, 0.005]
mass_kg: 0.009
friction: 0.7
categories: [unseen, rough]
basis: A round cork coaster, 10 cm across and 5 mm thick; 9 g from agglomerated cork's ~0.24 g/cm3 x 39 cm3; cork on silicone ~0.6-0.8.
