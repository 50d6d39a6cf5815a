name: audio_cassette
shape: box
size_m: [0.1004, 0.0638, 0.012]
mass_kg: 0.045
friction: 0.4
categories: [unseen, hard]
basis: A compact audio cassette lying flat, out of its case, 100.4 x 63.8 x 12 mm (the compact cassette's dimensions, IEC 60094-7); about 45 g with its tape (an estimate); smooth polystyrene shell ~0.4 (as the CD case).
