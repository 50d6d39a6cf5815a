"""What the edge pinch's deeper close target buys: ``GraspConfig.edge_min_squeeze_m``.

The grip is the gain times how far the finger joints are short of their targets (the paper's
"Control and Retry Strategy"). The edge grasp pinches a flat thing's overhang across its
thickness; with the pads-touching target of every other pinch, a 5 mm thing is squeezed only
5 mm past its touch. The rule puts the edge pinch's target at least ``edge_min_squeeze_m``
(default a pad's diameter, 24 mm) past the perceived touch (the README's grasp rule). This
script runs Hinst on the objects the edge grasp takes (the catalog's and ``data/new_objects``'
flat ones; the sticks, dragged and pinched otherwise, are ``stick_drag.py``'s), ``--trials``
seeds each, once per squeeze (0: the pads-touching target of before), and prints per setting
the share picked with its 95 % Wilson interval, then each object's successes, how its other
trials ended and its median peak grip. Each finished trial is appended to
``OUT/squeeze-MM/trials.jsonl`` at once and skipped on a re-run (``--out`` defaults to a folder
named for the code's fingerprint).

Usage: python benchmarks/edge_squeeze.py [--squeeze-mm 0,24] [--trials 10] [--seed 0]
       [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

# the objects whose plan is the edge grasp's pinch across the thickness (flat as the camera
# sees them): the catalog's, and those of data/new_objects (their file names)
CATALOG = ("notebook", "usb_data_cable")
NEW = (
    "cd_case",
    "chocolate_bar",
    "cork_coaster",
    "hardback_book",
    "paperback_book",
    "passport",
    "phone",
    "sticky_note_pad",
    "tablet",
    "wallet",
)


def run_one(label: str, name: str, seed: int, squeeze_mm: float) -> dict:
    """One pickup of ``name`` (a catalog name or a YAML path; ``label`` names it in the store)
    with the edge pinch's target ``squeeze_mm`` past the touch at least."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupConfig, run_pickup
    from hinst.grasp import GraspConfig
    from hinst.objects import resolve_object

    config = PickupConfig(grasp=GraspConfig(edge_min_squeeze_m=squeeze_mm / 1000))
    result, _ = run_pickup(resolve_object(name), make_controller("hinst"), seed=seed, config=config)
    return trial_row(
        label,
        seed,
        "squeeze_mm",
        squeeze_mm,
        result,
        peak_grip_force_n=result.peak_grip_force_n,
    )


def grip(rows) -> str:
    """An object's median peak grip over its trials."""
    return f"median peak grip {rows.peak_grip_force_n.median():.1f} N"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--squeeze-mm", default="0,24", help="the edge pinch's least squeeze in mm, comma-separated"
    )
    add_trial_options(ap, 10, "the benchmark's 10")
    args = ap.parse_args()

    from hinst.experiments.sweeps import number_settings, run_sweep

    squeezes = number_settings(
        ap, args.squeeze_mm, "--squeeze-mm", "millimetres", 0, 48, "mm (two pads)", args.trials
    )
    label = "least squeeze {:g} mm".format
    study = "edge_squeeze"
    run_sweep(run_one, CATALOG, NEW, args, squeezes, study, "edge pinch", "squeeze", label, grip)


if __name__ == "__main__":
    main()
