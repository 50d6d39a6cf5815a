name: shot_glass
shape: cylinder
size_m: [0.0225, 0.06]
mass_kg: 0.09
friction: 0.4
categories: [unseen, hard, slippery]
basis: A thick-bottomed shot glass standing, about 45 mm across and 60 mm tall, 90 g (soda-lime glass ~2.5 g/cm3 in a 4 mm wall and a 15 mm base; an estimate); smooth glass ~0.4 (as the tumbler).
