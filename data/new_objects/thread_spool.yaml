name: thread_spool
shape: cylinder
size_m: [0.0165, 0.05]
mass_kg: 0.03
friction: 0.5
categories: [unseen, small]
basis: A spool of sewing thread standing on its end, 33 mm across and 50 mm tall, about 30 g of plastic spool and polyester thread (an estimate); thread ~0.5.
