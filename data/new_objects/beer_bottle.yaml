name: beer_bottle
shape: cylinder
size_m: [0.031, 0.23]
mass_kg: 0.52
friction: 0.4
categories: [unseen, heavy, slippery, hard]
basis: A full 330 ml glass beer bottle standing, about 62 mm across and 23 cm tall (its neck as part of one cylinder); about 190 g of glass and 330 g of beer (the liquid as a rigid load; estimates of the usual returnable bottle); dry glass on silicone ~0.4.
