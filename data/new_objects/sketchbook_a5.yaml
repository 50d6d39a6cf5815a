name: sketchbook_a5
shape: box
size_m: [0.21, 0.148, 0.011]
mass_kg: 0.33
friction: 0.5
categories: [unseen]
basis: An A5 sketchbook lying closed, 210 x 148 mm (ISO 216 A5) and 11 mm thick; 60 sheets of 150 g/m2 paper over A5's 0.0311 m2 is 0.28 kg, with its board covers about 330 g (an estimate); uncoated board ~0.5.
