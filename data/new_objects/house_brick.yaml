name: house_brick
shape: box
size_m: [0.215, 0.1025, 0.065]
mass_kg: 2.6
friction: 0.7
categories: [unseen, heavy, rough, hard]
basis: A solid clay building brick lying on its bed, the UK work size 215 x 102.5 x 65 mm (BS EN 771-1 / BS 4729); about 2.6 kg from fired clay's 1.8-2.0 g/cm3 over its 1.43 l; rough fired clay ~0.7 (an estimate).
