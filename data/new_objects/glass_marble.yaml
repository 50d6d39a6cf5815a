name: glass_marble
shape: sphere
size_m: [0.008]
mass_kg: 0.0054
friction: 0.4
categories: [unseen, small, slippery, hard]
basis: A 16 mm (5/8 in) glass marble, the common size; 5.4 g from soda-lime glass's 2.5 g/cm3; smooth glass on silicone ~0.4.
