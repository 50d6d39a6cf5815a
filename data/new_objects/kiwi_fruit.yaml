name: kiwi_fruit
shape: sphere
size_m: [0.026]
mass_kg: 0.07
friction: 0.7
categories: [unseen, irregular]
basis: A kiwifruit, about 70 x 52 mm and 70 g (a medium fruit); the ellipsoid as a sphere of its short diameter; its fuzzy skin ~0.6-0.8.
