name: lip_balm
shape: cylinder
size_m: [0.0075, 0.068]
mass_kg: 0.008
friction: 0.45
categories: [unseen, small]
basis: A lip balm stick standing on its cap, 15 mm across, 68 mm tall, 4 g of balm (0.15 oz, the usual label) in a tube of about 4 g; plastic ~0.4-0.5.
