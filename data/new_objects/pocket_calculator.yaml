name: pocket_calculator
shape: box
size_m: [0.155, 0.08, 0.014]
mass_kg: 0.1
friction: 0.45
categories: [unseen, hard]
basis: A scientific pocket calculator lying on its back, about 155 x 80 x 14 mm and 100 g (typical of the common school models; an estimate, not one maker's sheet); ABS case ~0.4-0.5.
