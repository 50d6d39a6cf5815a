name: c_battery
shape: cylinder
size_m: [0.0131, 0.05]
mass_kg: 0.066
friction: 0.4
categories: [unseen, small, hard]
basis: An alkaline C cell (IEC LR14) standing on its end, 26.2 mm across and 50.0 mm tall (IEC 60086-2), about 66 g (makers' data sheets give 65-70 g); its printed steel or PVC jacket ~0.4 (as the AA and D cells).
