name: puzzle_cube
shape: box
size_m: [0.057, 0.057, 0.057]
mass_kg: 0.09
friction: 0.5
categories: [unseen, hard]
basis: A 3x3 twisty puzzle cube, 57 mm on a side, 80-100 g; ABS tiles ~0.4-0.6.
