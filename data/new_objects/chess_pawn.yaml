name: chess_pawn
shape: cylinder
size_m: [0.0145, 0.05]
mass_kg: 0.015
friction: 0.45
categories: [unseen, small]
basis: A wooden tournament chess pawn standing, about 50 mm tall on a 29 mm base (a usual Staunton set's pawn; estimate), as a cylinder of the base's radius, about 15 g; lacquered boxwood ~0.4-0.5.
