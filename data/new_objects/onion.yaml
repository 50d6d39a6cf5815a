name: onion
shape: sphere
size_m: [0.03175]
mass_kg: 0.11
friction: 0.5
categories: [unseen]
basis: A medium onion, 2-1/2 in (63.5 mm) across and 110 g (USDA FoodData Central, "Onions, raw", 1 medium), as a ball; its dry papery skin ~0.4-0.6 (an estimate).
