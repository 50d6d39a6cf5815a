"""Where a cup pinched from the side is held: ``GraspConfig.side_pinch_at_palm``.

The pinch from the side (the paper's rule for cup-shaped things) used to hold the object at
the fingertips' full depth, 8 cm in front of the palm frame: a 7.6 cm glass had its near side
3 cm from the palm face. As its weight came on, the 250 g glass slid in the hand, towards the
palm and along the squeeze axis, and was set down outside the 4 cm tolerance (held, but placed
elsewhere: "dropped"). With the rule, the
pinch holds a cup with its near side a wrap's gap (4 mm) from the palm face, where the palm
would stop it (the README's grasp rule). This script runs Hinst on the cup-shaped things the
side pinch takes first (the catalog's and ``data/new_objects``'), ``--trials`` seeds each, with
the rule ``on`` and ``off``, and prints per setting the share picked with its 95 % Wilson
interval, then each object's successes, how its other trials ended, its median peak grip and
its median slide in the hand over the lift and carry (at the hold). Each finished trial is
appended to ``OUT/at-palm-SETTING/trials.jsonl`` at once and skipped on a re-run (``--out``
defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/side_pinch_depth.py [--at-palm on,off] [--trials 10] [--seed 0]
       [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

# the cup-shaped things whose first grasp is the pinch from the side: the catalog's, and those
# of data/new_objects (their file names)
CATALOG = ("paper_box", "paper_cup_empty", "paper_cup_water", "plastic_cup")
NEW = ("bean_can", "drinking_glass", "jam_jar", "mug", "pillar_candle", "toilet_roll")


def run_one(label: str, name: str, seed: int, at_palm: str) -> dict:
    """One pickup of ``name`` (a catalog name or a YAML path; ``label`` names it in the store)
    with the side pinch held at the palm (``on``) or at the fingertips' full depth (``off``)."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupConfig, run_pickup
    from hinst.grasp import GraspConfig
    from hinst.objects import resolve_object

    config = PickupConfig(grasp=GraspConfig(side_pinch_at_palm=at_palm == "on"))
    result, _ = run_pickup(resolve_object(name), make_controller("hinst"), seed=seed, config=config)
    return trial_row(
        label,
        seed,
        "at_palm",
        at_palm,
        result,
        peak_grip_force_n=result.peak_grip_force_n,
        hold_slide_m=result.hold_slide_m,
    )


def grip_and_slide(rows) -> str:
    """An object's median peak grip and median slide in the hand at the hold."""
    slide = rows.hold_slide_m.dropna()
    held = "never held"
    if len(slide):
        held = f"median slide at the hold {1000 * slide.median():.0f} mm"
    return f"median peak grip {rows.peak_grip_force_n.median():.1f} N, {held}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--at-palm", default="on,off", help="the rule's settings: on, off or both")
    add_trial_options(ap, 10, "the benchmark's 10")
    args = ap.parse_args()

    from hinst.experiments.sweeps import on_off_settings, run_sweep

    settings = on_off_settings(ap, args.at_palm, "--at-palm", args.trials)
    label = "side pinch at the palm {}".format
    run_sweep(
        run_one,
        CATALOG,
        NEW,
        args,
        settings,
        "side_pinch_depth",
        "side pinch",
        "at-palm",
        label,
        grip_and_slide,
    )


if __name__ == "__main__":
    main()
