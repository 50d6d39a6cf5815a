"""Tables from benchmark results: success per object and per category, failure modes, grip
economy. Pure pandas; the input is the tidy table of :func:`run_benchmark`."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd

from hinst.objects import CATEGORIES

PAPER = {"hinst_success": 0.972, "fixed_success": 0.680, "hinst_time_s": (5.0, 7.0)}


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate k/n."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (float(c - h), float(c + h))


def trial_share_lines(
    trials: pd.DataFrame, label: str, note: Callable[[pd.DataFrame], str] | None = None
) -> list[str]:
    """The benchmark scripts' table of one setting's trials (a frame with ``object``,
    ``success`` and ``failure``): the share picked with its 95 % Wilson interval, then each
    object's successes and how its other trials ended; ``note(rows)`` adds a word on each
    object's trials."""
    k, n = int(trials.success.sum()), len(trials)
    lo, hi = wilson(k, n)
    lines = [f"  {label}: picked {k / n:6.1%} [{lo:5.1%}, {hi:5.1%}] of {n}"]
    for name, rows in trials.groupby("object", sort=False):
        fails = rows.failure[~rows.success].value_counts()
        how = ", ".join(f"{kind} {count}" for kind, count in fails.items())
        extra = f"  ({note(rows)})" if note is not None else ""
        lines.append(
            f"    {name:16s} {int(rows.success.sum()):2d} of {len(rows)}"
            f"{extra}{'; ' + how if how else ''}"
        )
    return lines


def overall(table: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for ctrl, g in table.groupby("controller", sort=False):
        k, n = int(g.success.sum()), len(g)
        lo, hi = wilson(k, n)
        rows.append(
            {
                "controller": ctrl,
                "trials": n,
                "objects": g.object.nunique(),
                "success": k / n,
                "ci95_low": lo,
                "ci95_high": hi,
                "median_duration_s": float(g.duration_s.median()),
                "mean_retries": float(g.retries.mean()),
            }
        )
    return pd.DataFrame(rows).set_index("controller")


def per_object(table: pd.DataFrame) -> pd.DataFrame:
    """Success rate per object (rows) and controller (columns)."""
    return table.pivot_table(
        index="object", columns="controller", values="success", aggfunc="mean", sort=False
    )


def explode_categories(table: pd.DataFrame) -> pd.DataFrame:
    t = table.assign(category=table.categories.fillna("").str.split(";"))
    t = t.explode("category")
    return t[t.category != ""]


def per_category(table: pd.DataFrame) -> pd.DataFrame:
    """Success per category and controller; an object counts in each of its categories."""
    t = explode_categories(table)
    out = t.pivot_table(index="category", columns="controller", values="success", aggfunc="mean")
    order = [c for c in CATEGORIES if c in out.index]
    return out.loc[order]


def failure_modes(table: pd.DataFrame) -> pd.DataFrame:
    """Share of trials ending in each failure mode, per controller."""
    t = table.assign(outcome=table.failure.fillna("success"))
    counts = t.pivot_table(
        index="controller",
        columns="outcome",
        values="trial",
        aggfunc="count",
        fill_value=0,
        sort=False,
    )
    return counts.div(counts.sum(axis=1), axis=0)


def grip_economy(table: pd.DataFrame) -> pd.DataFrame:
    """Peak grip normal force over the least that holds the object (m g / mu), successes only."""
    ok = table[table.success].copy()
    ok["grip_ratio"] = ok.peak_grip_force_n / ok.min_grip_force_n
    return ok.groupby("controller", sort=False).grip_ratio.describe(percentiles=[0.25, 0.5, 0.75])


HOLDING_FAILURES = ("not_lifted", "slipped", "dropped")


def _outcome_rates(g) -> pd.DataFrame:
    return pd.DataFrame(
        {
            "trials": g.success.size(),
            "success": g.success.mean(),
            "crushed": g.failure.apply(lambda f: (f == "crushed").mean()),
            "not_held": g.failure.apply(lambda f: f.isin(HOLDING_FAILURES).mean()),
        }
    )


def _with_kp(table: pd.DataFrame) -> pd.DataFrame:
    t = table[table.controller.str.startswith("fixed:")].copy()
    t["kp_nm_per_rad"] = t.controller.str.split(":").str[1].astype(float)
    return t


def sweep_curve(table: pd.DataFrame) -> pd.DataFrame:
    """Success, crushing and holding failures (not lifted, slipped, dropped) against the fixed
    grip gain, from controllers named fixed:KP."""
    return _outcome_rates(_with_kp(table).groupby("kp_nm_per_rad")).sort_index()


def sweep_by_category(table: pd.DataFrame) -> pd.DataFrame:
    """:func:`sweep_curve` per category (index: category, kp_nm_per_rad)."""
    t = explode_categories(_with_kp(table))
    return _outcome_rates(t.groupby(["category", "kp_nm_per_rad"])).sort_index()


def outcomes_by_category(table: pd.DataFrame) -> pd.DataFrame:
    """Success, crushing and holding failures per controller and category."""
    t = explode_categories(table)
    return _outcome_rates(t.groupby(["controller", "category"]))


def squeeze_ratio(table: pd.DataFrame) -> pd.DataFrame:
    """Per trial of a breakable object: the peak squeeze (half the peak grip force) over its
    damage limit; above 1 it was crushed."""
    t = table[table.crush_force_n.notna()].copy()
    t["squeeze_ratio"] = t.peak_grip_force_n / 2 / t.crush_force_n
    return t[["object", "controller", "trial", "success", "failure", "squeeze_ratio"]]


def _reach_column(table: pd.DataFrame) -> pd.Series:
    if "out_of_reach" not in table:
        return pd.Series("", index=table.index)
    return table.out_of_reach.fillna("").astype(str)


def within_reach(table: pd.DataFrame) -> pd.DataFrame:
    """The trials of objects the hand can hold by :func:`hinst.reach.out_of_reach`."""
    return table[_reach_column(table) == ""]


def out_of_reach_objects(table: pd.DataFrame) -> pd.DataFrame:
    """The objects outside the hand's reach, why, and how often each controller picked them
    anyway (rows: object; columns: reason and one success rate per controller)."""
    t = table[_reach_column(table) != ""]
    if t.empty:
        return pd.DataFrame(columns=["reason"])
    rates = t.pivot_table(index="object", columns="controller", values="success", aggfunc="mean")
    return rates.join(t.groupby("object").out_of_reach.first().rename("reason"))


def success_by_grasp(table: pd.DataFrame) -> pd.DataFrame:
    """Trials and success per controller and grasp type (the grasp of the last attempt)."""
    t = table.assign(grasp_type=table.grasp_type.fillna("none"))
    g = t.groupby(["controller", "grasp_type"]).success
    return pd.DataFrame({"trials": g.size(), "success": g.mean()})


def success_by_batch(table: pd.DataFrame, batches) -> pd.DataFrame:
    """Held-out trials within reach per batch (``batches``: :class:`hinst.held_out.HeldOutBatch`
    list, in order): the batch's objects within reach, and per controller its trials, success
    and the 95 % Wilson interval of the success (rows: batch; columns: ``objects``, then
    ``<controller> trials``, ``<controller>``, ``<controller> lo``, ``<controller> hi``)."""
    t = within_reach(table)
    rows = []
    for b in batches:
        g = t[t.object.isin(b.objects)]
        row: dict = {"batch": b.name, "objects": int(g.object.nunique())}
        for ctrl, c in g.groupby("controller", sort=True):
            k, n = int(c.success.sum()), len(c)
            lo, hi = wilson(k, n)
            row |= {f"{ctrl} trials": n, ctrl: k / n, f"{ctrl} lo": lo, f"{ctrl} hi": hi}
        rows.append(row)
    return pd.DataFrame(rows).set_index("batch")


def push_holding(
    faults: pd.DataFrame, friction: dict[str, float], push_force_n: float
) -> pd.DataFrame:
    """The push fault's trials, each with the friction its grip could oppose the shove with:
    the object's friction coefficient times the grip force in the tick before the shove (the
    sum of the hand's normal forces on the object; ``push_grip_force_n``, at the trial's last
    push, a retry's if a retry's carry reached it). ``pushed``: a carry of the trial reached
    the push (a trial whose object was never lifted has none); ``above_push``: pushed, and
    that friction exceeds the push's ``push_force_n``. A table without ``push_grip_force_n``
    (results stored before it was recorded) uses the peak grip over the whole pickup instead,
    an upper bound on the grip at the push (``grip_at``: which one). Trials of objects outside
    the hand's reach are left out."""
    t = within_reach(faults[faults.fault == "push"]).copy()
    if "push_grip_force_n" in t:
        grip, t["grip_at"] = t.push_grip_force_n.astype(float), "push"
    else:
        grip, t["grip_at"] = t.peak_grip_force_n.astype(float), "peak"
    t["friction_hold_n"] = t.object.map(friction) * grip
    t["pushed"] = grip.notna()
    t["above_push"] = t.pushed & (t.friction_hold_n > push_force_n)
    return t[
        [
            "object",
            "success",
            "failure",
            "peak_grip_force_n",
            "friction_hold_n",
            "grip_at",
            "pushed",
            "above_push",
        ]
    ]


def push_failure_kinds(trials: pd.DataFrame) -> pd.Series:
    """How each failed trial of a push study ended, from its last attempt (columns ``success``,
    ``failure``, ``phase_lost``): "lost in the carry", "set down elsewhere" (held through the
    carry and the hold but placed beyond the tolerance), "crushed", or the failure mode."""
    failed = trials[~trials.success.astype(bool)]

    def kind(row) -> str:
        if row.phase_lost == "carry":
            return "lost in the carry"
        if row.failure == "dropped" and not isinstance(row.phase_lost, str):
            return "set down elsewhere"
        return str(row.failure)

    return failed.apply(kind, axis=1).rename("ended")


def release_runs(table: pd.DataFrame, mode: str = "VHT") -> pd.DataFrame:
    """The ``mode`` teaching runs that picked the object and reached a contact grip (teaching
    rows, :meth:`hinst.experiments.teaching.TeachingRun.row`), with ``released`` as bool."""
    runs = table[(table["mode"] == mode) & table["picked_object"].astype(bool)]
    runs = runs.dropna(subset=["contact_kp_nm_per_rad"])
    return runs.assign(released=runs["released"].astype(bool))


def preset_agreement(old: pd.DataFrame, new: pd.DataFrame) -> pd.DataFrame:
    """The same trials under two engine settings: per controller and category, the old settings'
    success with its 95 % Wilson interval and the new settings' success, ``inside`` if the new
    rate lies in that interval; rows ``(all)`` are each controller's whole benchmark."""
    rows = []
    a, b = explode_categories(old), explode_categories(new)
    groups = [("(all)", old, new)] + [
        (cat, a[a.category == cat], b[b.category == cat])
        for cat in CATEGORIES
        if (a.category == cat).any()
    ]
    for cat, ga, gb in groups:
        for ctrl in ga.controller.unique():
            sa, sb = ga[ga.controller == ctrl], gb[gb.controller == ctrl]
            k, n = int(sa.success.sum()), len(sa)
            lo, hi = wilson(k, n)
            rate = float(sb.success.mean()) if len(sb) else float("nan")
            rows.append(
                {
                    "controller": ctrl,
                    "category": cat,
                    "trials": n,
                    "old_success": k / n if n else float("nan"),
                    "old_ci95_low": lo,
                    "old_ci95_high": hi,
                    "new_success": rate,
                    "inside": bool(lo - 1e-12 <= rate <= hi + 1e-12),
                }
            )
    return pd.DataFrame(rows)


def hold_steadiness(table: pd.DataFrame) -> pd.DataFrame:
    """How far held objects moved and turned in the hand by the end of the hold (successful
    trials), per controller: median and 90th percentile, in mm and degrees."""
    ok = table[table.success]
    out = ok.groupby("controller", sort=False).agg(
        slide_median_mm=("hold_slide_m", lambda s: 1e3 * s.median()),
        slide_p90_mm=("hold_slide_m", lambda s: 1e3 * s.quantile(0.9)),
        turn_median_deg=("hold_turn_deg", "median"),
        turn_p90_deg=("hold_turn_deg", lambda s: s.quantile(0.9)),
    )
    return out
