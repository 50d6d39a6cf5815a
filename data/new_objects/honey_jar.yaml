name: honey_jar
shape: cylinder
size_m: [0.035, 0.095]
mass_kg: 0.55
friction: 0.4
categories: [unseen, heavy, slippery, hard]
basis: A glass jar of 340 g (12 oz) of honey with its metal lid, about 70 mm across and 95 mm tall, about 550 g in all (the jar ~200 g; estimates from a typical jar); glass ~0.4.
