name: computer_mouse
shape: box
size_m: [0.099, 0.06, 0.039]
mass_kg: 0.0752
friction: 0.4
categories: [unseen]
basis: A wireless mouse, 99 x 60 x 39 mm and 75.2 g with its battery (Logitech M185 specifications), as a box of its outline; ABS plastic ~0.3-0.5.
