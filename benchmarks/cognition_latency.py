"""Latency of the contact-change cognition and of one controller tick (paper: < 0.1 us).

Prints:
1. nanoseconds per decision of the vectorised cognition (classify the four fingers' nine-case
   table and vote), over a large batch of random channel changes; target < 100 ns;
2. microseconds per Hinst controller tick (sensor volts in, command out: reference window,
   channel changes, table, vote, grasp state, Kp), in plain Python; target < 20 us;
3. microseconds per controller tick inside a simulated Hinst pickup (sensor reading to command,
   with the physics running between ticks), and what the sensor model (the simulated hardware)
   adds; target < 20 us for the controller.

Usage: python benchmarks/cognition_latency.py [--decisions N] [--repeats R]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from hinst.cognition import Thresholds, classify_change, vote
from hinst.instinct import HinstController, Phase, TactileReading


def best_of(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def cognition_ns_per_decision(n: int, repeats: int) -> float:
    rng = np.random.default_rng(0)
    interface = rng.integers(-1, 2, size=(n, 4), dtype=np.int8)
    pressure = rng.integers(-1, 2, size=(n, 4), dtype=np.int8)

    def decide():
        vote(classify_change(interface, pressure))

    decide()  # warm up
    return best_of(decide, repeats) / n * 1e9


def controller_us_per_tick(ticks: int, repeats: int) -> float:
    rng = np.random.default_rng(1)
    p = (1.0 + 0.01 * rng.standard_normal((ticks, 4))).tolist()
    i = (0.6 + 0.01 * rng.standard_normal((ticks, 4))).tolist()
    readings = [
        TactileReading(0.02 * k, p[k], i[k], Phase.APPROACH if k < 20 else Phase.GRASP)
        for k in range(ticks)
    ]

    def loop():
        c = HinstController(Thresholds(0.005, 0.01))
        for r in readings:
            c.update(r)

    return best_of(loop, repeats) / ticks * 1e6


def pickup_loop_us_per_tick(seed: int = 0) -> tuple[float, float, int]:
    """Controller time (reading to command) and sensor-model time per tick inside a real Hinst
    pickup (calibrated thresholds); the physics runs between ticks, so caches are cold."""
    from hinst.calibration import load_thresholds
    from hinst.experiments.pickup import PickupEpisode
    from hinst.objects import load_catalog

    spec = load_catalog()["paper_cup_water"]
    ep = PickupEpisode(spec, HinstController(load_thresholds()), seed=seed)
    ep.run()
    return ep.control_s / ep.tick * 1e6, ep.sensor_s / ep.tick * 1e6, ep.tick


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--decisions", type=int, default=2_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    ns = cognition_ns_per_decision(args.decisions, args.repeats)
    print(
        f"cognition (classify 4 fingers + vote), vectorised: {ns:.1f} ns per decision "
        f"(target < 100 ns; paper < 0.1 us) {'OK' if ns < 100 else 'MISSED'}"
    )
    us = controller_us_per_tick(5000, args.repeats)
    print(
        f"Hinst controller tick (volts in, command out):       {us:.2f} us per tick "
        f"(target < 20 us) {'OK' if us < 20 else 'MISSED'}"
    )
    us, sensor_us, n = pickup_loop_us_per_tick()
    print(
        f"in a simulated Hinst pickup ({n} ticks), sensor reading to command: {us:.2f} us per "
        f"tick (target < 20 us) {'OK' if us < 20 else 'MISSED'}; the sensor model itself (the "
        f"simulated hardware) adds {sensor_us:.2f} us"
    )


if __name__ == "__main__":
    main()
