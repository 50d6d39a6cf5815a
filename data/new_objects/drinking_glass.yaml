name: drinking_glass
shape: cylinder
size_m: [0.0375, 0.11]
mass_kg: 0.25
friction: 0.4
categories: [unseen, hard, slippery, heavy]
basis: A plain 300 ml glass tumbler standing, about 75 mm across and 110 mm tall and about 250 g (typical of such tumblers; estimates), empty; as a solid cylinder (its hollow not modelled, as the mug's); smooth glass ~0.4 (as the glass marble).
