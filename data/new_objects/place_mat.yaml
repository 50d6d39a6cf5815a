name: place_mat
shape: box
size_m: [0.45, 0.3, 0.005]
mass_kg: 0.16
friction: 0.7
categories: [unseen, large, rough]
basis: A cork place mat, about 45 x 30 cm (a usual size) and 5 mm thick, about 160 g (an estimate from cork board's ~0.24 g/cm3); cork ~0.6-0.8 (as this folder's cork coaster, an estimate).
