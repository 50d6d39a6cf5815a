name: jigsaw_box
shape: box
size_m: [0.35, 0.25, 0.05]
mass_kg: 0.5
friction: 0.5
stiffness_n_per_m: 1500
categories: [unseen, large]
basis: A boxed 500-piece jigsaw puzzle lying on its lid, about 35 x 25 x 5 cm and 500 g with its pieces (a usual box of the size; estimate); printed board ~0.5; the lid's panels give as the cereal box's (1.5 kN/m, est).
