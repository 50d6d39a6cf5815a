"""Heavy flat things in the edge pinch: Hinst against constant grips (issue 11's held-out target).

The tablet, the beech chopping board and the boxed jigsaw (held-out, 0.48-0.63 kg) were picked
in none of their first trials: the edge grasp pushes them over the table's edge, pinches the
overhang (thumb below, fingers above) and, as they reach further beyond the pinch than the
lift's height, tips them up about their far edge to hang from the pinch. Each slipped. This
script asks whether the hand could hold them at all with a grip set before the tip-up: it runs
each object ``--trials`` seeds once per controller in ``--controllers`` (default Hinst, whose
grip starts small and rises only when the touch says so, and constant grip gains ``fixed:KP``
of 1, 2 and 3 N m/rad, 3 being the most Hinst's gain may reach) on the same seeds, with the
heavier edge-grasped things it picks (a hardback book, an A5 sketchbook, the catalog's notebook)
beside them. It prints per controller the share picked with its 95 % Wilson interval, then each
object's successes, its median peak grip and in how many trials the last try was tipped up, and
how its other trials ended. A constant grip is not the paper's instinct; it is here only to
separate what the hand cannot hold from what the grip did not reach in time. Each finished trial
is appended to ``OUT/grip-CONTROLLER/trials.jsonl`` at once and skipped on a re-run (``--out``
defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/edge_heavy.py [--controllers hinst,fixed:1,fixed:2,fixed:3]
       [--trials 4] [--seed 0] [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options
from hinst.experiments.sweeps import trial_row

CATALOG = ("notebook",)
# the held-out flat things the edge grasp tips up: the three never picked, then two it picks
NEW = ("tablet", "cutting_board", "jigsaw_box", "hardback_book", "sketchbook_a5")


def run_one(label: str, path: str, seed: int, controller: str) -> dict:
    """One pickup of the object ``path`` (``label`` names it in the store) by ``controller``."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import run_pickup
    from hinst.objects import resolve_object

    result, _ = run_pickup(resolve_object(path), make_controller(controller), seed=seed)
    last = result.tries[-1]
    return trial_row(
        label,
        seed,
        "controller",
        controller,
        result,
        peak_grip_force_n=result.peak_grip_force_n,
        tipped_up=last.tipped_up,
        phase_lost=last.phase_lost,
    )


def grip(rows) -> str:
    """An object's median peak grip and how many of its last tries were tipped up."""
    tipped = int(rows.tipped_up.sum())
    return f"median peak grip {rows.peak_grip_force_n.median():.1f} N; tipped up {tipped}"


def controller_settings(parser, value: str, trials: int) -> list[str]:
    """The controllers to compare, each checked by :func:`hinst.controllers.parse_controller`;
    a bad name, or ``trials`` under 1, is refused by name (``parser.error``)."""
    from hinst.controllers import ControllerNameError, parse_controller

    if trials < 1:
        parser.error("--trials must be >= 1")
    try:
        return [parse_controller(v) for v in value.split(",")]
    except ControllerNameError as e:
        parser.error(f"--controllers: {e}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument(
        "--controllers",
        default="hinst,fixed:1,fixed:2,fixed:3",
        help="controllers to compare, comma-separated (as hinst pickup --controller takes them)",
    )
    add_trial_options(ap, 4, "4: a trial that fails all three tries takes about a minute")
    args = ap.parse_args()

    from hinst.experiments.sweeps import run_sweep

    settings = controller_settings(ap, args.controllers, args.trials)
    heading = "heavy flat things in the edge pinch"
    run_sweep(run_one, CATALOG, NEW, args, settings, "edge_heavy", heading, "grip", str, grip)


if __name__ == "__main__":
    main()
