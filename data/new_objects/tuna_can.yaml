name: tuna_can
shape: cylinder
size_m: [0.0435, 0.04]
mass_kg: 0.17
friction: 0.35
categories: [unseen, slippery, hard]
basis: A 5 oz (142 g) can of tuna, the US 307 x 109 can (3-7/16 in across, 1-9/16 in tall - 87 x 40 mm), about 170 g with the can; lacquered steel ~0.3-0.4.
