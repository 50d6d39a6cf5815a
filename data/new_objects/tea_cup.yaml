name: tea_cup
shape: cylinder
size_m: [0.042, 0.065]
mass_kg: 0.16
friction: 0.45
categories: [unseen, hard]
basis: A porcelain teacup without its saucer (handle not modelled, as the mug's), 84 mm across and 65 mm tall; about 160 g from porcelain's ~2.4 g/cm3 over a 3 mm wall and a 5 mm foot (~67 cm3; an estimate); glaze ~0.4-0.5 (as the mug).
