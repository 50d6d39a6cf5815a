"""What the fingertip pinch's resume wait buys: ``PickupConfig.fingertip_resume_after_stable_s``.

In the fingertip pinch (the middle finger and the thumb alone), a lift or carry that the grasp
held still resumes only once the grasp has been stable for this long (0.4 s, Hinst's reference
window; 0: at once, as every other grasp kind): until the window is past the grip raise that
made the grasp stable, a slip reads as a positive change (the README's instinct section). This
script runs Hinst on the small things the rule was probed on before it was adopted (ten
held-out objects of the first, fourth, sixth, seventh, tenth and eleventh batches) and on the
catalog's objects taken in the fingertip pinch, ``--trials`` seeds each, once per wait in
``--wait-s``, and prints per wait the share picked with its 95 % Wilson interval, then each
object's successes, the median time of its successful pickups and how its other trials ended.
Each finished trial is appended to ``OUT/wait-S/trials.jsonl`` at once and skipped on a re-run
(``--out`` defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/fingertip_resume.py [--wait-s 0.4,0] [--trials 10] [--seed 0]
       [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

CATALOG = (
    "grape_model",
    "jujube",
    "strawberry_model",
    "building_block_arch",
    "building_block_triangle",
)
# the held-out objects the rule was probed on (data/new_objects file names)
NEW = (
    "c_battery",
    "nail_polish_bottle",
    "lip_balm",
    "hazelnut",
    "d_battery",
    "eraser",
    "glass_marble",
    "film_canister",
    "bottle_cap",
    "dice_16mm",
)


def run_one(label: str, path: str, seed: int, wait_s: float) -> dict:
    """One pickup of the object ``path`` (``label`` names it in the store) with the fingertip
    pinch's resume wait ``wait_s``."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupConfig, run_pickup
    from hinst.objects import resolve_object

    config = PickupConfig(fingertip_resume_after_stable_s=wait_s)
    result, _ = run_pickup(resolve_object(path), make_controller("hinst"), seed=seed, config=config)
    return trial_row(label, seed, "wait_s", wait_s, result, grasp=result.tries[0].grasp["type"])


def timing(rows) -> str:
    """The median time of an object's successful pickups, and its first grasp."""
    won = rows.duration_s[rows.success]
    first = ", ".join(f"{kind} {n}" for kind, n in rows.grasp.value_counts().items())
    median = f"median {won.median():.1f} s" if len(won) else "none picked"
    return f"{median}; first grasp {first}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--wait-s",
        default="0.4,0",
        help="the fingertip pinch's resume waits to compare, seconds (0..2; default 0.4,0)",
    )
    add_trial_options(ap, 10, "the benchmark's 10")
    args = ap.parse_args()

    from hinst.experiments.sweeps import number_settings, run_sweep

    waits = number_settings(ap, args.wait_s, "--wait-s", "seconds", 0.0, 2.0, "s", args.trials)
    label = "resume wait {:g} s".format
    heading = "small things in the fingertip pinch"
    study = "fingertip_resume"
    run_sweep(run_one, CATALOG, NEW, args, waits, study, heading, "wait", label, timing)


if __name__ == "__main__":
    main()
