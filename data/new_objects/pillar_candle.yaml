name: pillar_candle
shape: cylinder
size_m: [0.0381, 0.1016]
mass_kg: 0.415
friction: 0.3
categories: [unseen, heavy, slippery]
basis: A 3 x 4 in pillar candle standing (76.2 mm across, 101.6 mm tall), about 415 g from paraffin wax's 0.9 g/cm3 over its 463 cm3; smooth wax ~0.3 (an estimate, slipperier than the plastics here).
