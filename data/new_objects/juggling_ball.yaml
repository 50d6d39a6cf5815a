name: juggling_ball
shape: sphere
size_m: [0.0325]
mass_kg: 0.12
friction: 0.9
stiffness_n_per_m: 1000
categories: [unseen, soft, heavy]
basis: A bean-bag juggling ball, 65 mm across and 110-130 g (the usual beginner's ball), filled with plastic pellets in a leather or vinyl skin (~0.8-1.0); it gives under a fingertip, a lumped 1000 N/m, an estimate between the foam balls and the catalog's rigid ones.
