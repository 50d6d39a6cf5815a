name: flower_pot
shape: cylinder
size_m: [0.05, 0.09]
mass_kg: 0.25
friction: 0.6
categories: [unseen, rough, heavy]
basis: An empty terracotta flower pot standing, about 10 cm across and 9 cm tall (a usual 4-inch pot), about 250 g (an estimate from fired clay's ~1.9 g/cm3 over a 6 mm wall and base), as a solid cylinder of its outline; unglazed terracotta ~0.5-0.7 (an estimate).
