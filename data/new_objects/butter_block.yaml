name: butter_block
shape: box
size_m: [0.115, 0.075, 0.032]
mass_kg: 0.25
friction: 0.4
categories: [unseen, heavy, slippery]
basis: A 250 g block of butter from the fridge lying on its broad face, 115 x 75 x 32 mm (250 g at butter's ~0.91 g/cm3 is 275 cm3); its foil-laminated paper wrap ~0.3-0.5; cold butter as rigid.
