name: avocado
shape: sphere
size_m: [0.0325]
mass_kg: 0.2
friction: 0.6
stiffness_n_per_m: 5000
crush_force_n: 10.0
categories: [unseen, fragile, irregular, heavy]
basis: A ripe Hass avocado about 85 x 65 mm and 200 g (a medium fruit); the ellipsoid as a sphere of its short diameter; its pebbly skin ~0.5-0.7; it bruises under a 10 N thumb squeeze (data/sources/fragility.md, S40, second-hand), the crush limit here; a lumped 5000 N/m, an estimate between the ripe banana (4000) and the mango (10000 N/m) of the same file.
