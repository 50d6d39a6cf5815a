name: whiteboard_eraser
shape: box
size_m: [0.15, 0.055, 0.03]
mass_kg: 0.07
friction: 0.5
categories: [unseen]
basis: A whiteboard eraser lying on its felt, 150 x 55 x 30 mm with its plastic back, about 70 g (an estimate); plastic and felt ~0.5.
