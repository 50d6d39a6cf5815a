name: deck_of_cards
shape: box
size_m: [0.089, 0.064, 0.019]
mass_kg: 0.1
friction: 0.5
categories: [unseen]
basis: A 52-card deck in its tuck box, poker size (2.5 x 3.5 in cards, 63.5 x 88.9 mm), 19 mm thick, about 100 g; paperboard ~0.5.
