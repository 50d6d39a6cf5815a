name: tablet
shape: box
size_m: [0.2486, 0.1795, 0.007]
mass_kg: 0.477
friction: 0.35
categories: [unseen, large, heavy, slippery, hard]
basis: A 10.9-inch tablet lying on its back, 248.6 x 179.5 x 7.0 mm and 477 g (Apple iPad, 10th generation, technical specifications); anodised aluminium ~0.3-0.4.
