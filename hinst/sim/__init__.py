"""Everything that imports pybullet lives in this package, and nothing outside it does."""
