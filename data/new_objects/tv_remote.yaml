name: tv_remote
shape: box
size_m: [0.17, 0.045, 0.022]
mass_kg: 0.12
friction: 0.5
categories: [unseen]
basis: A TV remote control, 17 x 4.5 x 2.2 cm, about 120 g with two AAA cells (typical maker data); ABS plastic ~0.4-0.6.
