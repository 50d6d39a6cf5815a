name: jar_candle
shape: cylinder
size_m: [0.0375, 0.09]
mass_kg: 0.42
friction: 0.4
categories: [unseen, hard, slippery, heavy]
basis: A candle poured in a glass jar, lid off, 75 mm across and 90 mm tall; about 200 g of glass and 220 g of paraffin (0.9 g/cm3 over ~245 cm3 of the jar, filled to 80 %; estimates); smooth glass ~0.4 (as the glass tumbler).
