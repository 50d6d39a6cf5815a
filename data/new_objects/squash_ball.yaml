name: squash_ball
shape: sphere
size_m: [0.02]
mass_kg: 0.024
friction: 0.9
stiffness_n_per_m: 3000
categories: [unseen, small, soft]
basis: A squash ball, 39.5-40.5 mm across and 23-25 g (the World Squash Federation's ball rules, as quoted by every maker); buffed matte rubber ~0.8-1.0; a hollow rubber ball that a fingertip dents, a lumped 3000 N/m, an estimate (firmer than the foam and bean-bag balls, softer than a tennis ball's felted core).
