name: wooden_block
shape: box
size_m: [0.1, 0.05, 0.025]
mass_kg: 0.063
friction: 0.5
categories: [unseen, hard]
basis: A block of sanded pine, 10 x 5 x 2.5 cm (125 cm3 at ~0.5 g/cm3, 63 g); dry wood ~0.4-0.6.
