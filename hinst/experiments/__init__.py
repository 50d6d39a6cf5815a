"""Episodes and runs that drive the simulator and a controller: pickups, benchmarks, studies."""
