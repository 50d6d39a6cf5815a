name: yarn_ball
shape: sphere
size_m: [0.045]
mass_kg: 0.1
friction: 0.8
stiffness_n_per_m: 300
categories: [unseen, soft]
basis: A 100 g ball of worsted wool yarn wound round, about 9 cm across (an estimate); wool on silicone ~0.8 (as knitted cotton, the rolled socks, ~0.7-0.9); a lumped 300 N/m, as the foam sponge of data/sources/fragility.md (an estimate).
