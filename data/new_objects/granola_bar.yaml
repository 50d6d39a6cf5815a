name: granola_bar
shape: box
size_m: [0.105, 0.035, 0.016]
mass_kg: 0.04
friction: 0.45
stiffness_n_per_m: 5000
categories: [unseen, small]
basis: A 40 g cereal bar in its wrapper, about 105 x 35 x 16 mm (a typical single bar; estimate); plastic film ~0.4-0.5; the packed bar gives a little (5 kN/m, est).
