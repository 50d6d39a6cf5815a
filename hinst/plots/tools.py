"""Figures of tool use, teaching and practice (paper Fig. S6, 5B)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hinst.plots._base import mark_phases, outcome_strip, plt

#: Fig. S6's runs by the paper's outcome each stands for (the names end in it)
OUTCOME_COLORS = {
    "success)": "#27ae60",
    "failed to release)": "#e67e22",
    "tongs dropped)": "#c0392b",
}


def figS6_pressure_angle(runs: dict[str, tuple]):
    """Fig. S6: thumb+index pressure against their joint-angle change, for three outcomes, with
    the pressure/angle criterion's inflections marked; below, the ratio over time."""
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    for col, (name, (result, trace)) in enumerate(runs.items()):
        ax = axes[0, col]
        color = next((v for k, v in OUTCOME_COLORS.items() if name.endswith(k)), "k")
        for phase, g in trace.groupby("phase", sort=False):
            ax.plot(g.angle_sum_rad, g.pressure_sum_v, lw=1.2, label=phase)
        ev = trace[trace.criterion != 0]
        ax.scatter(
            ev.angle_sum_rad,
            ev.pressure_sum_v,
            c=np.where(ev.criterion > 0, "k", "w"),
            edgecolors="k",
            zorder=5,
            s=40,
            label="inflection (+ filled, - open)",
        )
        ax.set_xlabel("thumb + index joint-angle change (rad)")
        ax.set_ylabel("thumb + index pressure (V)")
        verdict = "all steps done" if result.success else f"{result.failure}"
        ax.set_title(f"{name}: {verdict}", color=color, fontsize=10)
        if col == 0:
            ax.legend(fontsize=7, ncol=2)
        ax = axes[1, col]
        ax.plot(trace.t_s, trace.ratio_v_per_rad, color=color, lw=1)
        ax.set_ylim(-2, 10)
        ax.set_ylabel("dPressure / dAngle (V/rad)")
        ax.set_xlabel("time (s)")
        ax2 = ax.twinx()
        ax2.step(trace.t_s, trace.tip_contact.astype(int), where="post", color="grey", lw=0.8)
        ax2.step(
            trace.t_s,
            0.5 * trace.tongs_in_hand.astype(int),
            where="post",
            color="k",
            lw=0.8,
            ls=":",
        )
        ax2.set_yticks([0, 0.5, 1], ["", "tongs held", "tips touch"], fontsize=7)
        one = trace.assign(finger="x")
        mark_phases([ax], one)
    fig.suptitle(
        "Pressure/angle criterion with tongs: three release policies (the paper's success, failed"
        " to release, tongs dropped); each title says how the run ended"
    )
    fig.tight_layout()
    return fig


def fig5b_step_success(rates: pd.DataFrame, paper: dict[str, tuple] | None = None, title: str = ""):
    """Fig. 5B: success up to each step, per mode, beside the paper's numbers."""
    steps = list(rates.columns)
    modes = list(rates.index)
    fig, ax = plt.subplots(figsize=(max(7, 2.2 * len(modes)), 4))
    x = np.arange(len(steps))
    w = 0.8 / len(modes)
    for k, m in enumerate(modes):
        bars = ax.bar(x + k * w, 100 * rates.loc[m], width=w, label=f"{m} (this run)")
        if paper and m in paper:
            vals = [np.nan if v is None else v for v in paper[m]]
            ax.scatter(
                x + k * w,
                vals,
                marker="_",
                s=400,
                color="k",
                zorder=5,
                label="paper" if k == 0 else None,
            )
        for b, v in zip(bars, rates.loc[m], strict=True):
            ax.text(
                b.get_x() + b.get_width() / 2,
                100 * v + 1,
                f"{100 * v:.0f}",
                ha="center",
                fontsize=7,
            )
    ax.set_xticks(x + 0.4 - w / 2, steps)
    ax.set_ylabel("success up to this step (%)")
    ax.set_ylim(0, 110)
    ax.legend(fontsize=8, ncol=2)
    ax.set_title(title)
    fig.tight_layout()
    return fig


def fig_release_by_contact_grip(table: pd.DataFrame, mode: str = "VHT"):
    """Each ``mode`` run that picked the object: whether it released it onto the tray, against
    the grip gain its squeeze had reached where the tongs met the object (``table``: teaching
    rows with ``contact_kp_nm_per_rad`` and ``released``)."""
    from hinst.experiments.analysis import release_runs

    runs = release_runs(table, mode)
    kp = runs.contact_kp_nm_per_rad.to_numpy(float)
    ok = runs.released.to_numpy(bool)
    fig, ax = plt.subplots(figsize=(7, 3.2))
    rows = (
        (kp[~ok], "#e67e22", f"not released ({int((~ok).sum())})"),
        (kp[ok], "#27ae60", f"released ({int(ok.sum())})"),
    )
    outcome_strip(ax, rows)
    ax.set_yticks([0, 1], ["not released", "released"])
    ax.set_xlabel("grip gain at the contact inflection (N m/rad)")
    ax.set_title(f"{mode}: the release against the grip the squeeze reached")
    ax.legend(loc="center right", fontsize=8)
    fig.tight_layout()
    return fig
