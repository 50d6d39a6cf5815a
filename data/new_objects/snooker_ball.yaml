name: snooker_ball
shape: sphere
size_m: [0.02625]
mass_kg: 0.142
friction: 0.3
categories: [unseen, hard, slippery, heavy]
basis: A snooker ball, 52.5 mm across (the WPBSA rules' diameter, +-0.05 mm) and about 142 g (a usual phenolic-resin ball; estimate); polished resin on silicone ~0.3 (an estimate, as the catalog's steel ball).
