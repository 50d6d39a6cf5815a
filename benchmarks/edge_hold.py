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
from pathlib import Path

from hinst.experiments.benchmark import add_trial_options

LENGTH_M, WIDTH_M = 0.25, 0.18
G_M_S2 = 9.81


def plate(thickness_mm: float, friction: float, mass_kg: float):
    """A plate of ``LENGTH_M`` x ``WIDTH_M`` and the given thickness, friction and mass."""
    from hinst.objects import object_from_dict

    name = f"plate_{thickness_mm:g}mm_mu{friction:g}_{mass_kg:g}kg".replace(".", "p")
    return object_from_dict(
        {
            "name": name,
            "shape": "box",
            "size_m": [LENGTH_M, WIDTH_M, thickness_mm / 1000],
            "mass_kg": mass_kg,
            "friction": friction,
            "categories": ["large"],
        },
        "benchmarks/edge_hold.py",
    )


def run_one(key: str, thickness_mm: float, friction: float, mass_kg: float, seed: int, kp: float):
    """One pickup of a plate with the constant grip gain ``kp``."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import run_pickup

    result, _ = run_pickup(
        plate(thickness_mm, friction, mass_kg), make_controller(f"fixed:{kp:g}"), seed=seed
    )
    return {
        "key": key,
        "thickness_mm": thickness_mm,
        "friction": friction,
        "mass_kg": mass_kg,
        "seed": seed,
        "kp": kp,
        "success": result.success,
        "failure": result.failure,
        "grasp": result.tries[-1].grasp["type"],
        "tipped_up": result.tries[-1].tipped_up,
        "duration_s": result.duration_s,
    }


def bound_lines(t) -> list[str]:
    """Per plate: the trials held at each mass and the squeeze per side it needed."""
    lines = []
    for (thick, mu), rows in t.groupby(["thickness_mm", "friction"]):
        held = rows.groupby("mass_kg").success.agg(["sum", "count"])
        cells = "  ".join(f"{m:g} kg {int(r['sum'])}/{int(r['count'])}" for m, r in held.iterrows())
        most = held["sum"] > held["count"] / 2
        need = {m: m * G_M_S2 / (2 * mu) for m in held.index}
        heaviest = max((m for m in held.index if most[m]), default=None)
        lightest = min((m for m in held.index if not most[m]), default=None)
        said = []
        if heaviest is not None:
            said.append(f"held in most up to {heaviest:g} kg ({need[heaviest]:.1f} N a side)")
        if lightest is not None:
            said.append(f"not from {lightest:g} kg ({need[lightest]:.1f} N a side)")
        lines.append(f"  {thick:g} mm, mu {mu:g}: {cells}")
        lines.append(f"      {'; '.join(said)}")
    return lines


def separating_squeeze(t) -> tuple[float, float, int, int]:
    """The squeezes a side ``F`` that sort the most plate settings (a thickness, friction and
    mass) as they ended, a setting counted held if held in most of its trials and called held
    if it needs no more than F, ``m g / (2 mu) <= F``: (the range's low end, its high end, how
    many settings it sorts wrongly, how many there are). The candidates lie between the
    settings' needed squeezes, in turn; of ranges that tie, the lowest."""
    settings = t.groupby(["thickness_mm", "friction", "mass_kg"]).success.agg(["sum", "count"])
    need = [m * G_M_S2 / (2 * mu) for _, mu, m in settings.index]
    held = list(settings["sum"] > settings["count"] / 2)
    steps = sorted(set(need))
    ranges = list(zip(steps, steps[1:], strict=False))
    wrong = [sum((n <= lo) != h for n, h in zip(need, held, strict=True)) for lo, _ in ranges]
    k = wrong.index(min(wrong))
    return ranges[k][0], ranges[k][1], wrong[k], len(need)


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

    from hinst.experiments.benchmark import TrialStore
    from hinst.experiments.studies import study_dir

    seeds = [args.seed * 1000 + k for k in range(args.trials)]
    out = Path(args.out) if args.out else study_dir("edge_hold")
    calls = {}
    for t in thick:
        for mu in frictions:
            for m in masses:
                for s in seeds:
                    key = f"{t:g}|{mu:g}|{m:g}|{s}|{args.kp:g}"
                    calls[key] = (run_one, key, t, mu, m, s, args.kp)
    print(
        f"edge pinch, constant gain {args.kp:g} N m/rad, plates {100 * LENGTH_M:g} x "
        f"{100 * WIDTH_M:g} cm, {len(calls)} pickups; trials: {out}"
    )
    rows = pd.DataFrame(TrialStore(out / "plates").fill(calls, args.jobs))
    print("\n".join(bound_lines(rows)))
    lo, hi, wrong, n = separating_squeeze(rows)
    print(
        f"  the squeeze a side that sorts the most of the {n} plates as they ended: "
        f"between {lo:.2f} and {hi:.2f} N ({wrong} sorted wrongly)"
    )


if __name__ == "__main__":
    main()
