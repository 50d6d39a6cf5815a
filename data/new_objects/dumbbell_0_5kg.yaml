name: dumbbell_0_5kg
shape: cylinder
size_m: [0.0225, 0.15]
lying: true
mass_kg: 0.5
friction: 0.6
categories: [unseen, heavy]
basis: A 0.5 kg vinyl-coated hand weight lying on the table, about 15 cm long and 45 mm across its ends (estimates of a usual one), as a lying cylinder of its outline; vinyl ~0.5-0.7 (an estimate).
