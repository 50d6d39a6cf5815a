name: toilet_roll
shape: cylinder
size_m: [0.05, 0.1]
mass_kg: 0.11
friction: 0.6
stiffness_n_per_m: 2000
categories: [unseen, large, soft]
basis: A full roll of two-ply toilet paper standing on its end, about 10 cm across and 10 cm tall, 100-120 g; paper ~0.5-0.7; a solid cylinder with its real mass (the catalog's rule for hollow things); its wound paper gives under a fingertip (a lumped 2000 N/m, between the catalog's soft boxes and its rigid ones).
