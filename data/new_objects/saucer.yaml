name: saucer
shape: cylinder
size_m: [0.07, 0.018]
mass_kg: 0.15
friction: 0.3
categories: [unseen, hard, slippery]
basis: A ceramic saucer lying flat, 14 cm across and 18 mm high at its rim, as a disc of that size; about 150 g (stoneware, an estimate from a 4 mm wall at 2.3 g/cm3); glazed ceramic ~0.3.
