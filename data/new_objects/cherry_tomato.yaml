name: cherry_tomato
shape: sphere
size_m: [0.016]
mass_kg: 0.017
friction: 0.5
stiffness_n_per_m: 3000
categories: [unseen, small, soft]
basis: A cherry tomato, 17 g (USDA FoodData Central, SR Legacy "Tomatoes, red, ripe, raw", 1 cherry), so about 32 mm across at a density near water's; its smooth waxy skin ~0.5 (fruit skin 0.3-0.8, data/sources/hand_and_benchmarks.md, est); a lumped 3000 N/m, an estimate a little under the ripe banana's 4000 N/m of data/sources/fragility.md; no source found for the squeeze that bursts it, so no crush limit.
