name: grapefruit
shape: sphere
size_m: [0.05]
mass_kg: 0.246
friction: 0.6
stiffness_n_per_m: 10000
categories: [unseen, large]
basis: A medium grapefruit, about 4 in (10 cm) across and 246 g (USDA FoodData Central's 'medium, approx 4 in dia' portion); its peel ~0.5-0.7; peel and pulp give as the orange (data/objects.yaml).
