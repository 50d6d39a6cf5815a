name: tealight_candle
shape: cylinder
size_m: [0.019, 0.016]
mass_kg: 0.013
friction: 0.35
categories: [unseen, small]
basis: A tealight candle in its aluminium cup, the usual 38 mm across and 16 mm tall, 12-14 g of paraffin and cup; aluminium ~0.3-0.4.
