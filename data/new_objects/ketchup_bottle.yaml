name: ketchup_bottle
shape: cylinder
size_m: [0.0325, 0.2]
mass_kg: 0.6
friction: 0.45
categories: [unseen, heavy]
basis: A full squeeze bottle of ketchup standing on its cap, 65 mm across and 20 cm tall, about 570 g of ketchup (20 oz) and a 30 g PET bottle; PET ~0.4-0.5.
