name: soap_bar
shape: box
size_m: [0.09, 0.06, 0.03]
mass_kg: 0.125
friction: 0.4
categories: [unseen, slippery]
basis: A dry bar of soap as sold, 125 g, 9 x 6 x 3 cm; dry soap ~0.3-0.5.
