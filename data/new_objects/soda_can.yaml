name: soda_can
shape: cylinder
size_m: [0.0331, 0.1152]
mass_kg: 0.345
friction: 0.35
categories: [unseen, heavy, slippery, hard]
basis: A full 330 ml aluminium drinks can standing, 66.2 mm across and 115.2 mm tall (the standard 330 ml can), about 345 g (330 g of drink and a 13-15 g can); printed and lacquered aluminium ~0.3-0.4 (as the tuna can).
