name: pint_glass
shape: cylinder
size_m: [0.0365, 0.15]
mass_kg: 0.40
friction: 0.4
categories: [unseen, hard, slippery, heavy]
basis: A conical 16 oz shaker pint glass, empty, 86 mm at the rim and 60 mm at the base, 150 mm tall, as a cylinder of its mean radius; about 400 g (soda-lime glass ~2.5 g/cm3 over a 4-5 mm wall and a 10 mm base; an estimate); smooth glass ~0.4 (as the glass tumbler).
