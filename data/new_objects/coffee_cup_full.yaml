name: coffee_cup_full
shape: cylinder
size_m: [0.0375, 0.11]
mass_kg: 0.212
friction: 0.55
stiffness_n_per_m: 600
crush_force_n: 8
categories: [unseen, heavy, fragile]
basis: A 12 oz (~350 ml) paper hot cup, no lid, 90 mm at the rim and 60 mm at the base, 110 mm tall, as a cylinder of its mean radius; 12 g of cup and 200 ml of coffee (the liquid as a rigid load); PE-coated paperboard ~0.5-0.6, and its wall's stiffness and crease at 8 N squeeze as the catalog's paper cups (data/sources/fragility.md; estimates for a larger cup of the same board).
