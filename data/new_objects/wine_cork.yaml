name: wine_cork
shape: cylinder
size_m: [0.012, 0.044]
lying: true
mass_kg: 0.004
friction: 0.9
categories: [unseen, small]
basis: A natural cork stopper of a still-wine bottle lying on the table, the usual 24 x 44 mm, about 4 g (cork's density 0.12-0.24 g/cm3 over its 20 cm3); cork on silicone ~0.8-1.0.
