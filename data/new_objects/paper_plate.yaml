name: paper_plate
shape: cylinder
size_m: [0.1145, 0.01]
mass_kg: 0.01
friction: 0.5
categories: [unseen, large]
basis: A 9-inch (229 mm) uncoated paper plate lying face up, modelled as a solid disc of its outline and its rim's height (about 10 mm), about 10 g (an estimate); paper ~0.4-0.6.
