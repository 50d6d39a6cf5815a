name: lemon
shape: sphere
size_m: [0.03]
mass_kg: 0.108
friction: 0.7
stiffness_n_per_m: 8000
categories: [unseen, irregular]
basis: A lemon about 60 mm (2-3/8 in) across, 108 g (USDA FoodData Central, SR Legacy "Lemons, raw, with peel", 1 fruit of 2-3/8 in diameter); the ellipsoid as a sphere of its short diameter; citrus peel ~0.6-0.8 (as the catalog's orange) and the lemon's 8000 N/m of data/sources/fragility.md; it does not break under a hand's squeeze (the same file).
