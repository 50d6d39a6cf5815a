name: battery_9v
shape: box
size_m: [0.0485, 0.0265, 0.0175]
mass_kg: 0.046
friction: 0.4
categories: [unseen, small, hard]
basis: An alkaline 9 V battery (IEC 6LR61) lying on its broad face, 48.5 x 26.5 x 17.5 mm (IEC 60086-2), about 46 g (makers' data sheets give 45-47 g); its printed jacket ~0.4.
