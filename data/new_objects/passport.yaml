name: passport
shape: box
size_m: [0.125, 0.088, 0.005]
mass_kg: 0.035
friction: 0.5
categories: [unseen]
basis: A closed 32-page passport lying on the table, the ICAO Doc 9303 TD3 booklet (125 x 88 mm), 4-5 mm thick (5 mm, the thinnest the object loader builds) and about 35 g; its coated cover ~0.5.
