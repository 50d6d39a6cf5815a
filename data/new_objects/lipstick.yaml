name: lipstick
shape: cylinder
size_m: [0.01, 0.075]
mass_kg: 0.025
friction: 0.35
categories: [unseen, small, slippery]
basis: A lipstick in its case with the cap on, standing, about 20 mm across and 75 mm tall and 25 g (a usual metal-and-plastic case; estimate); smooth lacquered case ~0.3-0.4.
