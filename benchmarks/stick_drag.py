"""What the stick rule buys: ``GraspConfig.stick_edge``.

A stick (``hinst.grasp.is_a_stick``: a lump no thicker than a fingertip both ways, long
enough to overhang the table's edge past a fingertip; a pen, a marker) is dragged to the
table's edge in a pinch from above, turned to lie along the edge's normal, and pinched there at
its middle height from beyond the edge (the README's grasp rule). Without the rule it is
pinched from above where it lies, as before. This script runs Hinst on the sticks of
``data/new_objects``, ``--trials`` seeds each, with the rule on and off, and prints per setting
the share picked with its 95 % Wilson interval, then each object's successes and how its other
trials ended. Each finished trial is appended to ``OUT/stick-on|off/trials.jsonl`` at once and
skipped on a re-run (``--out`` defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/stick_drag.py [--rule on,off] [--trials 10] [--seed 0] [--out DIR]
       [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

NEW = ("pen", "marker")  # the sticks of data/new_objects (their file names)


def run_one(label: str, path: str, seed: int, rule: str) -> dict:
    """One pickup of the object in ``path`` (``label`` names it in the store) with the stick
    rule ``on`` or ``off``."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupConfig, run_pickup
    from hinst.grasp import GraspConfig
    from hinst.objects import resolve_object

    config = PickupConfig(grasp=GraspConfig(stick_edge=rule == "on"))
    result, _ = run_pickup(resolve_object(path), make_controller("hinst"), seed=seed, config=config)
    return trial_row(
        label,
        seed,
        "rule",
        rule,
        result,
        grasp=result.tries[-1].grasp["type"],
    )


def grasps(rows) -> str:
    """Which grasp each of an object's trials ended with."""
    return "grasp " + ", ".join(f"{kind} {n}" for kind, n in rows.grasp.value_counts().items())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--rule", default="on,off", help="the stick rule's settings: on, off or both")
    add_trial_options(ap, 10, "the benchmark's 10")
    args = ap.parse_args()

    from hinst.experiments.sweeps import on_off_settings, run_sweep

    rules = on_off_settings(ap, args.rule, "--rule", args.trials)
    label = "stick rule {}".format
    run_sweep(run_one, (), NEW, args, rules, "stick_drag", "sticks", "stick", label, grasps)


if __name__ == "__main__":
    main()
