name: cutting_board
shape: box
size_m: [0.30, 0.20, 0.015]
mass_kg: 0.63
friction: 0.5
categories: [unseen, heavy, hard]
basis: A beech chopping board lying flat, 30 x 20 x 1.5 cm; 9.0e-4 m3 x about 700 kg/m3 (beech, air-dry) = 0.63 kg; planed wood on silicone ~0.5 (an estimate).
