name: plush_toy
shape: box
size_m: [0.15, 0.1, 0.08]
mass_kg: 0.08
friction: 0.9
stiffness_n_per_m: 300
categories: [unseen, soft, large]
basis: A small plush toy lying down, 15 x 10 x 8 cm, about 80 g; fabric on silicone ~0.8-1.0; its stuffing gives as the sponge balls (data/sources/fragility.md).
