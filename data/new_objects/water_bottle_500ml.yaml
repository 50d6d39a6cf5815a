name: water_bottle_500ml
shape: cylinder
size_m: [0.0325, 0.205]
mass_kg: 0.52
friction: 0.4
categories: [unseen, heavy]
basis: A full 500 ml PET water bottle, 6.5 cm across, 20.5 cm tall; 500 g of water and about 20 g of PET; PET ~0.3-0.5.
