name: slim_remote
shape: box
size_m: [0.136, 0.035, 0.00925]
mass_kg: 0.063
friction: 0.35
categories: [unseen, hard, slippery]
basis: A slim aluminium TV remote lying on its back, 136 x 35 x 9.25 mm and 63 g (Apple Siri Remote, 2nd generation, technical specifications); anodised aluminium ~0.3-0.4 (as the tablet).
