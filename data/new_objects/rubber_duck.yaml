name: rubber_duck
shape: sphere
size_m: [0.0425]
mass_kg: 0.04
friction: 0.6
stiffness_n_per_m: 400
categories: [unseen, soft]
basis: A hollow vinyl bath duck, about 85 mm in each direction, as a ball of that size; about 40 g (an estimate); soft PVC ~0.6 and its hollow body's give as the foam balls' 400 N/m (an estimate).
