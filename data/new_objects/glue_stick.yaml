name: glue_stick
shape: cylinder
size_m: [0.0145, 0.095]
mass_kg: 0.04
friction: 0.45
categories: [unseen, small]
basis: A 40 g glue stick standing on its cap, 29 mm across, 9.5 cm tall; polypropylene ~0.4-0.5.
