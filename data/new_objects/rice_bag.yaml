name: rice_bag
shape: box
size_m: [0.17, 0.11, 0.045]
mass_kg: 0.5
friction: 0.5
stiffness_n_per_m: 3000
categories: [unseen, heavy, soft]
basis: A 500 g bag of rice lying flat, about 17 x 11 x 4.5 cm (white rice's bulk density ~0.8 g/cm3 fills ~620 cm3, with the bag's slack; an estimate); plastic film ~0.5; the grains shift under a squeeze (3 kN/m, est).
