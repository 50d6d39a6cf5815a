name: tissue_box
shape: box
size_m: [0.22, 0.115, 0.09]
mass_kg: 0.25
friction: 0.5
stiffness_n_per_m: 1500
categories: [unseen, large]
basis: A box of facial tissues lying on its base, about 22 x 11.5 x 9 cm, about 250 g with its tissues (typical of a box of 100-150 two-ply tissues; estimate); printed board ~0.5; the panels give as the cereal box's (1.5 kN/m, est).
