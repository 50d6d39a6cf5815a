name: cricket_ball
shape: sphere
size_m: [0.0361]
mass_kg: 0.16
friction: 0.6
categories: [unseen, hard, heavy]
basis: A men's cricket ball, 22.4-22.9 cm round (about 72 mm across) and 155.9-163 g (MCC Laws of Cricket, Law 4); polished leather ~0.6 (leather on metal 0.6, data/sources/hand_and_benchmarks.md).
