"""What the edge grasp's tip-up buys: ``PickupConfig.tip_up_rad``.

An object pinched at its edge (the edge grasp) that reaches further beyond the pinch than the
10 cm lift is first tipped up about its far edge on the table, the hand turning with it, until
it hangs from the pinch, and tipped back down once set down (the README's "How a pickup is
judged"). This script runs Hinst on the flat objects of the catalog and of ``data/new_objects``
(the ones the camera classes flat, picked by the edge grasp), ``--trials`` seeds each, once per
tip-up angle (0 degrees: lifted level, as before the tip-up), and prints per angle the share
picked with its 95 % Wilson interval, then each object's successes and how its other trials
ended. Each finished trial is appended to ``OUT/tip-DEG/trials.jsonl`` at once and skipped on a
re-run (``--out`` defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/edge_tip_up.py [--angles 0,90] [--trials 10] [--seed 0] [--out DIR]
       [--jobs J]
"""

from __future__ import annotations

import argparse
import math

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

# the objects whose plan is the edge grasp (flat as the camera sees them): the catalog's, and
# those of data/new_objects (their file names)
CATALOG = ("notebook", "usb_data_cable")
NEW = ("hardback_book", "paperback_book", "phone", "chocolate_bar")


def run_one(label: str, name: str, seed: int, angle_deg: float) -> dict:
    """One pickup of ``name`` (a catalog name or a YAML path; ``label`` names it in the store)
    with the tip-up at ``angle_deg``."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupConfig, run_pickup
    from hinst.objects import resolve_object

    spec = resolve_object(name)
    config = PickupConfig(tip_up_rad=math.radians(angle_deg))
    result, _ = run_pickup(spec, make_controller("hinst"), seed=seed, config=config)
    return trial_row(
        label,
        seed,
        "angle_deg",
        angle_deg,
        result,
        tipped_up=any(t.tipped_up for t in result.tries),
    )


def tipped(rows) -> str:
    """How many of an object's trials tipped it up."""
    return f"tipped up in {int(rows.tipped_up.sum())}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--angles", default="0,90", help="tip-up angles in degrees, comma-separated")
    add_trial_options(ap, 10, "the benchmark's 10")
    args = ap.parse_args()

    from hinst.experiments.sweeps import number_settings, run_sweep

    angles = number_settings(ap, args.angles, "--angles", "degrees", 0, 90, "degrees", args.trials)
    label = "tip-up {:g} degrees".format
    run_sweep(
        run_one, CATALOG, NEW, args, angles, "edge_tip_up", "edge grasp", "tip", label, tipped
    )


if __name__ == "__main__":
    main()
