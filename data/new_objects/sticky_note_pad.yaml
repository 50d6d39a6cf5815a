name: sticky_note_pad
shape: box
size_m: [0.076, 0.076, 0.015]
mass_kg: 0.045
friction: 0.5
categories: [unseen]
basis: A pad of 100 sticky notes, 3 x 3 in (76 x 76 mm), about 15 mm thick and 45 g (paper of 70-80 g/m2); paper ~0.5.
