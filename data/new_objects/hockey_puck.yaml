name: hockey_puck
shape: cylinder
size_m: [0.0381, 0.0254]
mass_kg: 0.163
friction: 0.9
categories: [unseen, rough, hard]
basis: An ice-hockey puck of vulcanised rubber, 3 in across and 1 in thick (76.2 x 25.4 mm), 5.5-6 oz (156-170 g; the NHL and IIHF rule books' puck); rubber ~0.8-1.0.
