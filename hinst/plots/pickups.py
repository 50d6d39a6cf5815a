"""Figures of the pick-up benchmark (paper Fig. 4A, 4B; robustness)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hinst.plots._base import outcome_strip, plt

CONTROLLER_COLORS = {"hinst": "#c0392b", "fixed": "#7f8c8d", "romano": "#2980b9"}
FAILURE_COLORS = {
    "success": "#27ae60",
    "not_lifted": "#95a5a6",
    "slipped": "#e67e22",
    "dropped": "#d35400",
    "crushed": "#8e44ad",
    "toppled": "#34495e",
    "not_released": "#16a085",
    "fell_off_table": "#e74c3c",
    "disturbed": "#f1c40f",
}


def _sweep_lines(ax, curve, not_held_label: str) -> None:
    """The fixed-grip sweep's success, crushing and holding failures (%) against Kp."""
    ax.plot(curve.index, 100 * curve.success, "o-", color="k", label="fixed grip: success")
    ax.plot(
        curve.index, 100 * curve.crushed, "s--", color=FAILURE_COLORS["crushed"], label="crushed"
    )
    ax.plot(
        curve.index,
        100 * curve.not_held,
        "^--",
        color=FAILURE_COLORS["slipped"],
        label=not_held_label,
    )


def fig4a_success(table: pd.DataFrame, paper_hinst: float = 0.972, paper_fixed: float = 0.680):
    """Fig. 4A: success per object (sorted), per category, and the time per pickup."""
    from hinst.experiments.analysis import per_category, per_object

    obj = per_object(table)
    ctrls = [c for c in ("hinst", "fixed", "romano") if c in obj.columns]
    obj = obj.sort_values(ctrls[0], ascending=True)
    fig = plt.figure(figsize=(14, 11))
    gs = fig.add_gridspec(2, 2, width_ratios=[1.2, 1], height_ratios=[1, 0.8])
    ax = fig.add_subplot(gs[:, 0])
    y = np.arange(len(obj))
    h = 0.8 / len(ctrls)
    for k, c in enumerate(ctrls):
        ax.barh(y + k * h, 100 * obj[c], height=h, color=CONTROLLER_COLORS.get(c, None), label=c)
    ax.set_yticks(y + 0.4 - h / 2, obj.index, fontsize=7)
    ax.set_xlabel("success (%)")
    ax.set_xlim(0, 100)
    ax.set_title("per object")
    ax.legend(loc="lower right", fontsize=8)
    cat = per_category(table)
    ax2 = fig.add_subplot(gs[0, 1])
    x = np.arange(len(cat))
    w = 0.8 / len(ctrls)
    for k, c in enumerate(ctrls):
        if c in cat.columns:
            ax2.bar(x + k * w, 100 * cat[c], width=w, color=CONTROLLER_COLORS.get(c), label=c)
    ax2.set_xticks(x + 0.4 - w / 2, cat.index, rotation=45, ha="right", fontsize=8)
    ax2.set_ylabel("success (%)")
    ax2.axhline(
        100 * paper_hinst,
        color=CONTROLLER_COLORS["hinst"],
        ls="--",
        lw=1,
        label=f"paper Hinst {100 * paper_hinst:.1f} %",
    )
    ax2.axhline(
        100 * paper_fixed,
        color=CONTROLLER_COLORS["fixed"],
        ls="--",
        lw=1,
        label=f"paper fixed {100 * paper_fixed:.1f} %",
    )
    ax2.set_ylim(0, 105)
    ax2.set_title("per category (an object counts in each of its categories)")
    ax2.legend(fontsize=7, ncol=2)
    ax3 = fig.add_subplot(gs[1, 1])
    bins = np.arange(0, max(20.0, float(table.duration_s.max()) + 1), 0.5)
    for c in ctrls:
        d = table[(table.controller == c) & table.success].duration_s
        ax3.hist(d, bins=bins, alpha=0.6, color=CONTROLLER_COLORS.get(c), label=f"{c} (successes)")
    ax3.axvspan(5, 7, color="gold", alpha=0.25, label="paper: 5-7 s")
    ax3.set_xlabel("time per pickup (s, simulated)")
    ax3.set_ylabel("trials")
    ax3.legend(fontsize=8)
    ax3.set_title("time per pickup")
    fig.tight_layout()
    return fig


def fig4b_comparison(table: pd.DataFrame, sweep: pd.DataFrame | None = None):
    """Fig. 4B / Table S1: controllers per category, failure modes, sweep, grip economy."""
    from hinst.experiments.analysis import failure_modes, per_category

    ctrls = [c for c in ("hinst", "fixed", "romano") if c in set(table.controller)]
    base = table[table.controller.isin(ctrls)]
    fig, axes = plt.subplots(2, 2, figsize=(14, 9))
    cat = per_category(base)
    x = np.arange(len(cat))
    w = 0.8 / len(ctrls)
    ax = axes[0, 0]
    for k, c in enumerate(ctrls):
        ax.bar(x + k * w, 100 * cat[c], width=w, color=CONTROLLER_COLORS[c], label=c)
    ax.set_xticks(x + 0.4 - w / 2, cat.index, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("success (%)")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=8)
    ax.set_title("success per category")
    fm = failure_modes(base).reindex(ctrls)
    ax = axes[0, 1]
    left = np.zeros(len(fm))
    for mode in FAILURE_COLORS:
        if mode in fm.columns:
            ax.barh(fm.index, 100 * fm[mode], left=left, color=FAILURE_COLORS[mode], label=mode)
            left += 100 * fm[mode].to_numpy()
    ax.set_xlabel("share of trials (%)")
    ax.legend(fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.12))
    ax.set_title("how trials end")
    ax = axes[1, 0]
    if sweep is not None and len(sweep):
        _sweep_lines(ax, sweep, "not held (not lifted / slipped / dropped)")
        for c in ctrls:
            if c != "fixed":
                s = 100 * base[base.controller == c].success.mean()
                ax.axhline(s, color=CONTROLLER_COLORS[c], lw=1.5, label=f"{c}: {s:.1f} %")
        ax.set_xscale("log")
        ax.set_xlabel("fixed grip gain Kp (N m/rad)")
        ax.set_ylabel("% of trials")
        ax.set_ylim(0, 105)
        ax.legend(fontsize=7)
        ax.set_title("does any single fixed grip match the instinct?")
    else:
        ax.set_axis_off()
    ax = axes[1, 1]
    ok = base[base.success]
    data = [
        np.log10(ok[ok.controller == c].peak_grip_force_n / ok[ok.controller == c].min_grip_force_n)
        for c in ctrls
    ]
    parts = ax.violinplot(data, showmedians=True)
    for body, c in zip(parts["bodies"], ctrls, strict=True):
        body.set_facecolor(CONTROLLER_COLORS[c])
    ax.set_xticks(np.arange(1, len(ctrls) + 1), ctrls)
    ax.set_yticks([0, 0.5, 1, 1.5, 2], ["1x", "3x", "10x", "30x", "100x"])
    ax.axhline(0, color="k", lw=0.8, ls=":")
    ax.set_ylabel("peak grip / least grip that holds (m g / mu)")
    ax.set_title("grip economy (successful trials)")
    fig.tight_layout()
    return fig


def fig_robustness(table: pd.DataFrame, healthy_success: float | None = None):
    """Hinst success under sensor faults and a push, against the healthy run."""
    g = table.groupby("fault").success.mean().sort_values()
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.barh(g.index, 100 * g, color="#c0392b")
    if healthy_success is not None:
        ax.axvline(
            100 * healthy_success,
            color="k",
            ls="--",
            label=f"healthy {100 * healthy_success:.1f} %",
        )
        ax.legend(fontsize=8)
    for y, v in enumerate(g):
        ax.text(100 * v + 1, y, f"{100 * v:.1f} %", va="center", fontsize=8)
    ax.set_xlim(0, 110)
    ax.set_xlabel("Hinst success (%)")
    ax.set_title("robustness: faults while picking up")
    fig.tight_layout()
    return fig


def fig_push_margin(push: pd.DataFrame, push_force_n: float, seed: int = 0):
    """The push fault, trial by trial: held or lost against the friction its grip could oppose
    the shove with (friction coefficient x the grip force at the push, or the peak grip for
    results stored without it; see :func:`hinst.experiments.analysis.push_holding`), with the
    push's force marked. Trials whose carry never reached the push are left out."""
    fig, ax = plt.subplots(figsize=(7, 3.0))
    pushed = push[push.pushed] if "pushed" in push else push
    hold = np.maximum(pushed.friction_hold_n.to_numpy(float), 1e-2)
    held = pushed.success.to_numpy(bool)
    outcome_strip(ax, ((hold[~held], "#7f8c8d", "lost"), (hold[held], "#c0392b", "held")), seed)
    ax.axvline(push_force_n, color="k", ls="--", lw=1, label=f"the push: {push_force_n:g} N")
    ax.set_xscale("log")
    ax.set_yticks([0, 1], ["lost", "held"])
    at_push = "grip_at" in push and (push.grip_at == "push").all()
    grip = "grip force at the push" if at_push else "peak grip force"
    ax.set_xlabel(f"object's friction x {grip} (N)")
    ax.set_title("the push in transport, against the friction the grip could oppose it with")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    return fig


def fig_held_out_batches(by_batch: pd.DataFrame, batches):
    """Success on the held-out objects within reach, batch by batch, per controller, with the
    95 % Wilson interval (``by_batch``: :func:`hinst.experiments.analysis.success_by_batch`;
    ``batches``: the :class:`hinst.held_out.HeldOutBatch` list, for each batch's date)."""
    written = {b.name: b.written for b in batches}
    controllers = [c for c in ("hinst", "fixed") if c in by_batch]
    # about 1 inch per batch, so that each batch's date and count stay apart under its bars
    fig, ax = plt.subplots(figsize=(max(9.0, 1.05 * len(by_batch) + 1.5), 3.6))
    x = np.arange(len(by_batch))
    width = 0.8 / max(1, len(controllers))
    for i, ctrl in enumerate(controllers):
        p = 100 * by_batch[ctrl].to_numpy(float)
        lo = np.clip(by_batch[ctrl] - by_batch[f"{ctrl} lo"], 0, None)
        hi = np.clip(by_batch[f"{ctrl} hi"] - by_batch[ctrl], 0, None)
        pos = x + (i - (len(controllers) - 1) / 2) * width
        ax.bar(pos, p, width, color=CONTROLLER_COLORS[ctrl], label=ctrl)
        ax.errorbar(pos, p, yerr=100 * np.vstack([lo, hi]), fmt="none", ecolor="k", capsize=3)
        tops = p + 100 * hi.to_numpy(float)
        for xi, pi, top, n in zip(pos, p, tops, by_batch[f"{ctrl} trials"], strict=True):
            if np.isnan(pi):
                continue
            inside = pi >= 15  # the label inside the bar, else above its interval
            ax.text(
                xi,
                2 if inside else top + 2,
                f"{pi:.0f} %\n{int(n)}",
                ha="center",
                va="bottom",
                fontsize=7,
                color="white" if inside else "k",
            )
    ax.set_xticks(
        x,
        [
            f"batch {b}\n{written.get(b, '')}\n{int(o)} objects"
            for b, o in zip(by_batch.index, by_batch.objects, strict=True)
        ],
        fontsize=8,
    )
    ax.set_ylim(0, 105)
    ax.set_ylabel("success within reach (%)")
    ax.set_title("held-out objects, by the batch they were written in (trials under each share)")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    return fig


TRADEOFF_CATEGORIES = ("fragile", "slippery", "heavy", "soft")


def fig_tradeoff(sweep_table: pd.DataFrame, table: pd.DataFrame):
    """The paper's thesis tested: against the fixed grip (Kp, log), success, crushing and
    holding failures per category, with Hinst's and the pre-defined grip's success beside; and,
    for every breakable object, Hinst's peak squeeze over its damage limit."""
    from hinst.experiments.analysis import (
        outcomes_by_category,
        squeeze_ratio,
        sweep_by_category,
        sweep_curve,
    )

    cats = ("all", *TRADEOFF_CATEGORIES)
    by_cat = sweep_by_category(sweep_table)
    ctrl = outcomes_by_category(table)
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
    for ax, cat in zip(axes.ravel()[:5], cats, strict=True):
        if cat == "all":
            curve = sweep_curve(sweep_table)
            mine = table.groupby("controller").success.mean()
        else:
            if cat not in by_cat.index.get_level_values(0):
                ax.set_axis_off()
                continue
            curve = by_cat.loc[cat]
            mine = ctrl.xs(cat, level="category").success
        _sweep_lines(ax, curve, "not held")
        for c in ("hinst", "fixed"):
            if c in mine.index:
                ax.axhline(
                    100 * mine[c],
                    color=CONTROLLER_COLORS[c],
                    lw=1.6,
                    ls="-" if c == "hinst" else ":",
                    label=f"{c}: {100 * mine[c]:.0f} %",
                )
        ax.set_xscale("log")
        ax.set_ylim(-3, 105)
        n_obj = sweep_table.object.nunique()
        ax.set_title(f"{cat} objects" if cat != "all" else f"all {n_obj} objects")
        ax.set_xlabel("fixed grip gain Kp (N m/rad)")
        ax.set_ylabel("% of trials")
        ax.legend(fontsize=7, loc="center left")
    ax = axes[1, 2]
    ratio = squeeze_ratio(table[table.controller.isin(["hinst", "fixed"])])
    objs = sorted(ratio.object.unique())
    for c in ("hinst", "fixed"):
        data = [ratio[(ratio.object == o) & (ratio.controller == c)].squeeze_ratio for o in objs]
        y = np.arange(len(objs)) + (0.2 if c == "hinst" else -0.2)
        for yy, d in zip(y, data, strict=True):
            if len(d):
                ax.plot(
                    d,
                    np.full(len(d), yy),
                    "|",
                    color=CONTROLLER_COLORS[c],
                    ms=8,
                    label=c if yy == y[0] else None,
                )
    ax.axvline(1.0, color="k", lw=1)
    ax.set_xscale("log")
    ax.set_yticks(np.arange(len(objs)), objs, fontsize=7)
    ax.set_xlabel("peak squeeze / damage limit (> 1: crushed)")
    ax.set_title("squeeze against each breakable object's damage limit")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def fig_edge_hold(trials: pd.DataFrame, bound_n: float, separating_n: tuple[float, float]):
    """The edge pinch's hold (:mod:`hinst.experiments.edge_hold`): the share of trials each
    plate was held in, against the squeeze a side its weight needs (``m g / (2 mu)``), one line
    per thickness and friction; the range of squeezes that sorts the most plates as they ended
    shaded, and the reach rule's bound (``bound_n``) marked."""
    from hinst.experiments.edge_hold import needed_squeeze_n

    fig, ax = plt.subplots(figsize=(7, 3.4))
    ax.axvspan(*separating_n, color="#f1c40f", alpha=0.3, label="sorts the most plates")
    ax.axvline(bound_n, color="k", ls="--", lw=1, label=f"reach rule's bound: {bound_n:g} N")
    styles = {7.0: "o", 15.0: "s", 40.0: "^"}
    colors = {0.35: "#2980b9", 0.5: "#c0392b"}
    for (thick, mu), g in trials.groupby(["thickness_mm", "friction"]):
        share = g.groupby("mass_kg").success.mean()
        x = needed_squeeze_n(share.index.to_numpy(float), mu)
        ax.plot(
            x,
            share.to_numpy(float),
            marker=styles.get(thick, "D"),
            color=colors.get(mu, "#7f8c8d"),
            lw=1,
            label=f"{thick:g} mm, mu {mu:g}",
        )
    ax.set_xlabel("squeeze a side the plate's weight needs, m g / (2 mu) (N)")
    ax.set_ylabel("share of trials held")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("the edge pinch at a constant grip gain: 25 x 18 cm plates")
    ax.legend(fontsize=7, loc="lower left", ncol=2)
    fig.tight_layout()
    return fig
