name: wooden_ruler
shape: box
size_m: [0.31, 0.03, 0.006]
mass_kg: 0.033
friction: 0.5
categories: [unseen, large, hard]
basis: A 30 cm wooden ruler lying flat, about 310 x 30 x 6 mm; 33 g from beech or maple's ~0.6 g/cm3 x 56 cm3 (less its bevelled edge); varnished wood on silicone ~0.4-0.6.
