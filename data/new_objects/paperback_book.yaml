name: paperback_book
shape: box
size_m: [0.178, 0.108, 0.02]
mass_kg: 0.25
friction: 0.5
categories: [unseen]
basis: A mass-market paperback of about 300 pages, 17.8 x 10.8 x 2 cm, about 250 g; coated card cover ~0.4-0.6.
