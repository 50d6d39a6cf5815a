name: peanut_butter_jar
shape: cylinder
size_m: [0.0375, 0.115]
mass_kg: 0.40
friction: 0.35
categories: [unseen, heavy, slippery]
basis: A 340 g (12 oz) jar of peanut butter standing, a PET jar about 75 mm across and 115 mm tall with its lid, about 400 g in all (typical of the size; estimate); smooth PET ~0.3-0.4.
