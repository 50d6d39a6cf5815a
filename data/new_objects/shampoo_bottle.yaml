name: shampoo_bottle
shape: cylinder
size_m: [0.028, 0.19]
mass_kg: 0.29
friction: 0.4
categories: [unseen, heavy]
basis: A full 250 ml shampoo bottle (about 260 g of shampoo at ~1.03 g/ml and a 30 g HDPE bottle), 56 mm across, 19 cm tall; HDPE ~0.3-0.5.
