name: rolled_socks
shape: box
size_m: [0.09, 0.065, 0.055]
mass_kg: 0.06
friction: 0.8
stiffness_n_per_m: 300
categories: [unseen, soft]
basis: A pair of adult cotton socks rolled into a ball, about 9 x 6.5 x 5.5 cm and 60 g; knitted cotton on silicone ~0.7-0.9; it gives as the plush toy's stuffing (data/new_objects/plush_toy.yaml).
