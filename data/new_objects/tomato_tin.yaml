name: tomato_tin
shape: cylinder
size_m: [0.0365, 0.11]
mass_kg: 0.46
friction: 0.35
categories: [unseen, heavy, slippery, hard]
basis: A 400 g tin of chopped tomatoes standing, the European 73 x 110 mm can (73 mm across, 110 mm tall), about 460 g with the tin; lacquered tinplate and its paper label ~0.3-0.4 (as the tuna can).
