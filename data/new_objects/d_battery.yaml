name: d_battery
shape: cylinder
size_m: [0.0171, 0.0615]
mass_kg: 0.14
friction: 0.4
categories: [unseen, slippery, hard]
basis: An alkaline D cell (IEC LR20) standing on its end, 34.2 mm across and 61.5 mm tall (IEC 60086-2), about 140 g (makers' data sheets give 135-148 g); its printed steel or PVC jacket ~0.4 (as the AA cell).
