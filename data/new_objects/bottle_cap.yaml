name: bottle_cap
shape: cylinder
size_m: [0.015, 0.016]
mass_kg: 0.002
friction: 0.45
categories: [unseen, small, hard]
basis: A plastic screw cap of a drinks bottle lying on its top, about 30 mm across and 16 mm tall, 2 g (the common 28 mm PCO neck's cap; estimate); HDPE ~0.4-0.5; hollow, as a solid cylinder of its outline.
