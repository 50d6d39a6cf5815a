name: dice_16mm
shape: box
size_m: [0.016, 0.016, 0.016]
mass_kg: 0.005
friction: 0.45
categories: [unseen, small, hard]
basis: A common 16 mm six-sided die of acrylic (density ~1.19 g/cm3, 4.1 cm3 less its pips and rounded corners, about 5 g); plastic ~0.4-0.5.
