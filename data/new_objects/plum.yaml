name: plum
shape: sphere
size_m: [0.0265]
mass_kg: 0.066
friction: 0.6
stiffness_n_per_m: 6000
categories: [unseen, soft]
basis: A plum, about 53 mm across (2-1/8 in) and 66 g (USDA FoodData Central, "Plums, raw", 1 fruit, 2-1/8 in dia), as a ball; waxy skin ~0.5-0.7 (fruit skin, est); a lumped 6000 N/m, the estimate this folder's peach takes.
