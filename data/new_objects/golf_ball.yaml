name: golf_ball
shape: sphere
size_m: [0.02135]
mass_kg: 0.0459
friction: 0.5
categories: [unseen, small, hard]
basis: A golf ball at the Rules' limits (USGA/R&A Rules of Golf, Appendix III, "The Ball" - at least 42.67 mm across, at most 45.93 g; makers build to them); ionomer or urethane cover, dimpled ~0.4-0.6.
