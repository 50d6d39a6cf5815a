"""How heavy a flat thing the edge pinch holds: plates of rising mass at a constant grip gain.

The reach rule's bound for a flat thing that only the edge pinch can take
(:attr:`hinst.reach.HandReach.max_edge_squeeze_n`) comes from this measurement. Plates of
25 x 18 cm (a tablet's size), wider both ways than the fingers straddle from above, are pushed
over the table's edge, pinched across their thickness and tipped up to hang from the pinch, by
a constant grip gain (3 N m/rad by default: the most Hinst's and the Romano peer's gain may
reach; a constant gain, so that the grip is there before the weight comes on). A plate's
friction hold needs a squeeze of ``m g / (2 mu)`` a side. The plates are built here, not read
from ``data/``; each finished pickup is stored at once and skipped on a re-run.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from hinst.objects import ObjectSpec, object_from_dict
from hinst.reach import G_M_S2

__all__ = [
    "PLATE_LENGTH_M",
    "PLATE_WIDTH_M",
    "edge_hold_trials",
    "needed_squeeze_n",
    "plate",
    "plate_bounds",
    "separating_squeeze",
]

PLATE_LENGTH_M, PLATE_WIDTH_M = 0.25, 0.18


def plate(thickness_mm: float, friction: float, mass_kg: float) -> ObjectSpec:
    """A plate of ``PLATE_LENGTH_M`` x ``PLATE_WIDTH_M`` with the given thickness, friction and
    mass."""
    name = f"plate_{thickness_mm:g}mm_mu{friction:g}_{mass_kg:g}kg".replace(".", "p")
    return object_from_dict(
        {
            "name": name,
            "shape": "box",
            "size_m": [PLATE_LENGTH_M, PLATE_WIDTH_M, thickness_mm / 1000],
            "mass_kg": mass_kg,
            "friction": friction,
            "categories": ["large"],
        },
        "hinst.experiments.edge_hold.plate",
    )


def needed_squeeze_n(mass_kg, friction):
    """The squeeze a side a pinch needs to hold ``mass_kg`` by friction: ``m g / (2 mu)``."""
    return mass_kg * G_M_S2 / (2 * friction)


def _run_plate(
    key: str, thickness_mm: float, friction: float, mass_kg: float, seed: int, kp: float
) -> dict:
    """One pickup of a plate with the constant grip gain ``kp`` (a stored row)."""
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import run_pickup

    spec = plate(thickness_mm, friction, mass_kg)
    result, _ = run_pickup(spec, make_controller(f"fixed:{kp:g}"), seed=seed)
    last = result.tries[-1]
    return {
        "key": key,
        "thickness_mm": thickness_mm,
        "friction": friction,
        "mass_kg": mass_kg,
        "seed": seed,
        "kp": kp,
        "success": result.success,
        "failure": result.failure,
        "grasp": last.grasp["type"],
        "tipped_up": last.tipped_up,
        "duration_s": result.duration_s,
    }


def edge_hold_trials(
    thicknesses_mm=(7.0, 15.0, 40.0),
    frictions=(0.35, 0.5),
    masses_kg=(0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.65),
    trials: int = 3,
    seed: int = 0,
    kp: float = 3.0,
    out: str | Path | None = None,
    jobs: int = -1,
) -> pd.DataFrame:
    """Every plate (each thickness x friction x mass) picked ``trials`` seeds (trial k:
    ``seed * 1000 + k``) with the constant gain ``kp``; each finished pickup is appended to
    ``OUT/plates/trials.jsonl`` (``out``, default a folder named for the code's fingerprint)."""
    from hinst.experiments.benchmark import TrialStore
    from hinst.experiments.studies import study_dir

    seeds = [seed * 1000 + k for k in range(trials)]
    calls = {}
    for t in thicknesses_mm:
        for mu in frictions:
            for m in masses_kg:
                for s in seeds:
                    key = f"{t:g}|{mu:g}|{m:g}|{s}|{kp:g}"
                    calls[key] = (_run_plate, key, float(t), float(mu), float(m), s, float(kp))
    folder = Path(out) if out is not None else study_dir("edge_hold")
    return pd.DataFrame(TrialStore(folder / "plates").fill(calls, jobs))


def _settings(t: pd.DataFrame) -> pd.DataFrame:
    """Per plate setting (thickness, friction, mass): trials held, trials, the squeeze a side
    it needs and whether it was held in most of its trials."""
    s = t.groupby(["thickness_mm", "friction", "mass_kg"]).success.agg(["sum", "count"])
    s = s.rename(columns={"sum": "held", "count": "trials"}).reset_index()
    s["needed_n"] = needed_squeeze_n(s.mass_kg, s.friction)
    s["held_in_most"] = s.held > s.trials / 2
    return s


def plate_bounds(t: pd.DataFrame) -> pd.DataFrame:
    """Per plate (thickness, friction): the heaviest mass held in most of its trials and the
    squeeze a side it needed, the lightest not held in most and the squeeze it would have
    needed (NaN where there is none), and the trials held at each mass as text."""
    rows = []
    for (thick, mu), g in _settings(t).groupby(["thickness_mm", "friction"]):
        held, lost = g[g.held_in_most], g[~g.held_in_most]
        heaviest = held.mass_kg.max() if len(held) else float("nan")
        lightest = lost.mass_kg.min() if len(lost) else float("nan")
        rows.append(
            {
                "thickness_mm": thick,
                "friction": mu,
                "held_up_to_kg": heaviest,
                "held_up_to_n": needed_squeeze_n(heaviest, mu),
                "not_held_from_kg": lightest,
                "not_held_from_n": needed_squeeze_n(lightest, mu),
                "trials": "  ".join(
                    f"{m:g} kg {h}/{n}" for m, h, n in zip(g.mass_kg, g.held, g.trials, strict=True)
                ),
            }
        )
    return pd.DataFrame(rows)


def separating_squeeze(t: pd.DataFrame) -> tuple[float, float, int, int]:
    """The squeezes a side ``F`` that sort the most plate settings (a thickness, friction and
    mass) as they ended, a setting counted held if held in most of its trials and called held
    if it needs no more than F: (the range's low end, its high end, how many settings it sorts
    wrongly, how many there are). The candidates lie between the settings' needed squeezes, in
    turn; of ranges that tie, the lowest."""
    s = _settings(t)
    need, held = list(s.needed_n), list(s.held_in_most)
    steps = sorted(set(need))
    if len(steps) < 2:
        raise ValueError("separating_squeeze: needs plates of at least two needed squeezes")
    ranges = list(zip(steps, steps[1:], strict=False))
    wrong = [sum((n <= lo) != h for n, h in zip(need, held, strict=True)) for lo, _ in ranges]
    k = wrong.index(min(wrong))
    return ranges[k][0], ranges[k][1], wrong[k], len(need)
