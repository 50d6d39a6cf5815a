"""How heavy a flat thing can the edge pinch hold? Plates of rising mass at the highest grip gain.

The reach rule's "too heavy" (``hinst/reach.py``) takes the hand's squeeze as the thumb's force
at its joint bound in the pinch from above (8 N). The edge grasp holds a flat thing differently:
pushed over the table's edge, pinched across its thickness (thumb below, fingers above) and
tipped up to hang from the pinch, its weight lies along the fingers' plane. This script
measures what that pinch holds: plates of 25 x 18 cm (a tablet's size) of each thickness in
``--thickness-mm`` and each friction in ``--friction``, at each mass in ``--masses-kg``, are
picked ``--trials`` seeds each with a constant grip gain ``--kp`` (default 3 N m/rad, the
highest gain Hinst and the Romano peer command; a constant gain, so that the grip is there
before the weight comes on). It prints per plate (thickness, friction) the trials held at each
mass, then the squeeze per side the heaviest plate held in most trials needed, ``m g / (2 mu)``,
and the lightest one not held in most trials would have. The plates are built in code (nothing
is read from ``data/``); each finished trial is appended to ``OUT/plates/trials.jsonl`` at once
and skipped on a re-run (``--out`` defaults to a folder named for the code's fingerprint).

Usage: python benchmarks/edge_hold.py [--thickness-mm 7,15] [--friction 0.35,0.5]
       [--masses-kg 0.2,0.3,0.4,0.5,0.6] [--kp 3] [--trials 3] [--seed 0] [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse

from hinst.experiments.benchmark import add_trial_options


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--thickness-mm", default="7,15", help="plate thicknesses, mm (2..60)")
    ap.add_argument("--friction", default="0.35,0.5", help="plate frictions (0.1..1.5)")
    ap.add_argument("--masses-kg", default="0.2,0.3,0.4,0.5,0.6", help="plate masses, kg (0.01..3)")
    ap.add_argument("--kp", type=float, default=3.0, help="the constant grip gain, N m/rad (>0)")
    add_trial_options(ap, 3, "3")
    args = ap.parse_args()
    from hinst.experiments.sweeps import number_settings

    trials = args.trials
    thick = number_settings(ap, args.thickness_mm, "--thickness-mm", "mm", 2, 60, "mm", trials)
    frictions = number_settings(
        ap, args.friction, "--friction", "coefficients", 0.1, 1.5, "", trials
    )
    masses = number_settings(ap, args.masses_kg, "--masses-kg", "kg", 0.01, 3.0, "kg", trials)
    if not args.kp > 0:
        ap.error("--kp must be > 0 N m/rad")

    import pandas as pd

    from hinst.experiments import edge_hold

    n = len(thick) * len(frictions) * len(masses) * trials
    length, width = 100 * edge_hold.PLATE_LENGTH_M, 100 * edge_hold.PLATE_WIDTH_M
    print(
        f"edge pinch, constant gain {args.kp:g} N m/rad, plates {length:g} x {width:g} cm, "
        f"{n} pickups"
    )
    t = edge_hold.edge_hold_trials(
        thick, frictions, masses, trials, args.seed, args.kp, args.out, args.jobs
    )
    for b in edge_hold.plate_bounds(t).itertuples():
        print(f"  {b.thickness_mm:g} mm, mu {b.friction:g}: {b.trials}")
        said = []
        if pd.notna(b.held_up_to_kg):
            said.append(
                f"held in most up to {b.held_up_to_kg:g} kg ({b.held_up_to_n:.1f} N a side)"
            )
        if pd.notna(b.not_held_from_kg):
            said.append(f"not from {b.not_held_from_kg:g} kg ({b.not_held_from_n:.1f} N a side)")
        print(f"      {'; '.join(said)}")
    lo, hi, wrong, total = edge_hold.separating_squeeze(t)
    print(
        f"  the squeeze a side that sorts the most of the {total} plates as they ended: "
        f"between {lo:.2f} and {hi:.2f} N ({wrong} sorted wrongly)"
    )


if __name__ == "__main__":
    main()
