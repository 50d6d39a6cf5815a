name: marshmallow
shape: cylinder
size_m: [0.014, 0.03]
mass_kg: 0.0072
friction: 1.0
stiffness_n_per_m: 150
categories: [unseen, small, soft]
basis: A regular marshmallow standing on its end, about 28 mm across and 30 mm tall, 7.2 g (USDA FoodData Central, SR Legacy "Marshmallows", 1 regular); its sugar-dusted skin ~1.0; a foam far softer than a kitchen sponge, a lumped 150 N/m, an estimate (half the sponge's 300 N/m of data/sources/fragility.md); it springs back, so no crush limit.
