name: cd_case
shape: box
size_m: [0.142, 0.125, 0.0104]
mass_kg: 0.09
friction: 0.4
categories: [unseen, hard]
basis: A standard CD jewel case with its disc, 142 x 125 x 10.4 mm, about 75 g of case and a 16 g disc; smooth polystyrene ~0.4.
