name: chopstick
shape: cylinder
size_m: [0.003, 0.23]
lying: true
mass_kg: 0.0045
friction: 0.5
categories: [unseen, small]
basis: One disposable bamboo chopstick lying, about 230 mm long and 6 mm thick (as a cylinder of its mean thickness); about 4.5 g from bamboo's ~0.7 g/cm3 over its 6.5 cm3; bamboo ~0.5 (as the wood here).
