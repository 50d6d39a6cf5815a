name: laptop_13in
shape: box
size_m: [0.3041, 0.215, 0.0113]
mass_kg: 1.24
friction: 0.35
categories: [unseen, large, heavy, slippery, hard]
basis: A closed 13-inch laptop lying on the table, 304.1 x 215 x 11.3 mm and 1.24 kg (Apple MacBook Air 13-inch, M2, technical specifications); anodised aluminium ~0.3-0.4 (as this folder's tablet, an estimate).
