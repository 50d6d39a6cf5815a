name: wall_tile
shape: box
size_m: [0.15, 0.15, 0.006]
mass_kg: 0.27
friction: 0.4
categories: [unseen, hard, heavy]
basis: A glazed ceramic wall tile lying face up, the common 150 x 150 mm, 6 mm thick; about 270 g from fired ceramic's ~2.0 g/cm3 over its 135 cm3; glazed face ~0.4 (an estimate, as the glass here).
