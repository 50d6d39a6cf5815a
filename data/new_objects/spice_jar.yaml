name: spice_jar
shape: cylinder
size_m: [0.0225, 0.10]
mass_kg: 0.16
friction: 0.4
categories: [unseen, slippery]
basis: A glass spice jar with its cap, 45 mm across and 100 mm tall, about 110 g of glass and cap (an estimate) and 50 g of ground pepper (a typical fill); smooth glass ~0.4 (as the glass tumbler).
