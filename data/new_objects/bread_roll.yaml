name: bread_roll
shape: sphere
size_m: [0.04]
mass_kg: 0.05
friction: 0.7
stiffness_n_per_m: 350
categories: [unseen, soft]
basis: A soft white bread roll, about 8 cm across and 50 g, modelled as a ball; its crust ~0.6-0.8; its crumb gives as the practice bread (350 N/m, data/sources/fragility.md S31-S32, AACC 74-09 firmness).
