name: matchbox
shape: box
size_m: [0.053, 0.036, 0.016]
mass_kg: 0.009
friction: 0.55
categories: [unseen, small]
basis: A box of safety matches, 53 x 36 x 16 mm, about 9 g with its matches; cardboard ~0.5-0.6.
