name: thermos_flask
shape: cylinder
size_m: [0.035, 0.24]
mass_kg: 0.36
friction: 0.3
categories: [unseen, hard, slippery, heavy]
basis: A 500 ml stainless-steel vacuum flask standing, empty, with its cup-lid on, 70 mm across and 240 mm tall; such flasks weigh about 330-400 g (an estimate); brushed steel ~0.3 (as the catalog's metal bottle).
