name: stress_ball
shape: sphere
size_m: [0.035]
mass_kg: 0.03
friction: 1.0
stiffness_n_per_m: 400
categories: [unseen, soft]
basis: A polyurethane foam stress ball, 70 mm across, about 30 g; foam as the sponge balls (data/sources/fragility.md).
