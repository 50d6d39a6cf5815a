name: bagel
shape: cylinder
size_m: [0.05, 0.03]
mass_kg: 0.105
friction: 0.6
stiffness_n_per_m: 350
categories: [unseen, soft]
basis: A plain bagel lying flat, about 10 cm across (3-1/2 to 4 in) and 105 g (USDA FoodData Central, "Bagels, plain", 1 medium), about 3 cm high (an estimate), as a solid disc (its hole not modelled); crust ~0.5-0.7; its crumb gives as the practice bread (350 N/m, data/sources/fragility.md S31-S32, an estimate for a denser bread).
