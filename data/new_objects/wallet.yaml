name: wallet
shape: box
size_m: [0.11, 0.09, 0.02]
mass_kg: 0.1
friction: 0.6
categories: [unseen]
basis: A bifold leather wallet with a few cards in it, 11 x 9 x 2 cm, about 100 g; leather ~0.5-0.7.
