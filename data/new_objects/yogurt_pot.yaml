name: yogurt_pot
shape: cylinder
size_m: [0.034, 0.06]
mass_kg: 0.13
friction: 0.45
categories: [unseen, slippery]
basis: A 125 g pot of yogurt with its lid (about 5 g of polystyrene), 68 mm across and 60 mm tall; the tapered pot as a cylinder of its rim; polystyrene ~0.4-0.5.
