name: toothbrush
shape: box
size_m: [0.19, 0.015, 0.018]
mass_kg: 0.018
friction: 0.35
categories: [unseen, slippery]
basis: A manual toothbrush lying on the table, about 190 mm long, its handle about 15 mm wide and 18 mm high at the head with its bristles, about 18 g (estimates of a usual adult brush), as a box; polypropylene ~0.3-0.4.
