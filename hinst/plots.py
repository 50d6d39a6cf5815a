"""One function per paper figure: each takes tidy data (DataFrames from the experiments) and
returns a matplotlib Figure. Notebooks call these and save the figures; no plotting logic lives in
a notebook."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

FINGER_COLORS = {"index": "#1f77b4", "middle": "#ff7f0e", "ring": "#2ca02c", "thumb": "#d62728"}


def save(fig, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    return path


def _finger(trace: pd.DataFrame, finger: str) -> pd.DataFrame:
    return trace[trace.finger == finger].reset_index(drop=True)


def event_windows(
    cup: pd.DataFrame, water_cup: pd.DataFrame, finger: str = "thumb"
) -> dict[str, tuple[pd.DataFrame, float]]:
    """Find the four typical events of Fig. 3B in two pickup traces.

    contact: the first rise of ``finger``'s pressure in the grasp of ``cup``; disengage: the
    start of its release; maintain: the middle of its hold; slip: the fastest slip of the
    water-filled cup while it is lifted. Returns name -> (the finger's trace, event time).
    """
    a = _finger(cup, finger)
    base = a.pressure_v.iloc[:5].mean()
    grasp = a[(a.phase == "grasp") & (a.pressure_v > base + 0.005)]
    t_contact = float(grasp.t_s.iloc[0]) if len(grasp) else float(a.t_s.iloc[0])
    rel = a[a.phase == "release"]
    t_release = float(rel.t_s.iloc[0]) if len(rel) else float(a.t_s.iloc[-1])
    hold = a[a.phase == "hold"]
    t_hold = float(hold.t_s.iloc[len(hold) // 2]) if len(hold) else t_contact + 2.0
    w = _finger(water_cup, finger)
    lift = water_cup[water_cup.phase == "lift"]
    t_slip = float(lift.loc[lift.slip_speed_m_s.idxmax(), "t_s"]) if len(lift) else 0.0
    return {
        "contact": (a, t_contact),
        "disengage": (a, t_release),
        "slip": (w, t_slip),
        "maintain": (a, t_hold),
    }


def fig3b_typical_signals(cup: pd.DataFrame, water_cup: pd.DataFrame, finger: str = "thumb"):
    """Fig. 3B: the interface and pressure signals at contact, disengage, slip and maintain."""
    windows = event_windows(cup, water_cup, finger)
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.4), sharey=False)
    titles = {
        "contact": "(i) contact",
        "disengage": "(ii) disengage",
        "slip": "(iii) slip (cup 1/3 water, lifting)",
        "maintain": "(iv) maintain",
    }
    for ax, (name, (tr, t0)) in zip(axes, windows.items(), strict=True):
        lo, hi = (t0 - 0.4, t0 + 0.8) if name != "maintain" else (t0 - 0.6, t0 + 0.6)
        seg = tr[(tr.t_s >= lo) & (tr.t_s <= hi)]
        t = seg.t_s - t0
        ax.plot(t, seg.interface_v, color="#8e44ad", label="interface")
        ax.plot(t, seg.pressure_v, color="#16a085", label="pressure")
        ax.set_title(titles[name], fontsize=10)
        ax.set_xlabel("time from event (s)")
        ax.axvline(0, color="grey", lw=0.6, ls=":")
        ax2 = ax.twinx()
        ax2.fill_between(t, seg.normal_force_n, color="grey", alpha=0.15, step="mid")
        ax2.set_ylim(0, max(1.0, 3 * float(tr.normal_force_n.max())))
        ax2.set_yticks([])
    axes[0].set_ylabel(f"{finger} sensor (V)")
    axes[0].legend(loc="upper left", fontsize=8, frameon=False)
    fig.suptitle(
        "Typical tactile signals from simulated pickups (grey: fingertip normal force)", fontsize=11
    )
    fig.tight_layout()
    return fig


def pickup_overview(trace: pd.DataFrame, title: str = ""):
    """All fingers' channels, forces, slip, grasp state and Kp over one pickup, phases marked."""
    fig, ax = plt.subplots(5, 1, figsize=(10, 10), sharex=True)
    for f, g in trace.groupby("finger", sort=False):
        col = FINGER_COLORS.get(f)
        ax[0].plot(g.t_s, g.normal_force_n, color=col, label=f)
        ax[1].plot(g.t_s, g.pressure_v, color=col)
        ax[2].plot(g.t_s, g.interface_v, color=col)
        ax[3].plot(g.t_s, 1000 * g.slip_speed_m_s, color=col)
    one = trace[trace.finger == trace.finger.iloc[0]]
    ax[0].plot(one.t_s, one.grip_force_n, "k", lw=1.2, label="grip (sum on object)")
    ax[4].plot(one.t_s, one.kp_nm_per_rad, color="k", label="Kp (N m/rad)")
    state = one.grasp_state.map({"no_contact": 0, "unstable": 1, "stable": 2})
    ax4b = ax[4].twinx()
    ax4b.step(one.t_s, state, color="#c0392b", where="post", label="grasp state")
    ax4b.set_yticks([0, 1, 2], ["none", "unstable", "stable"])
    for a, label in zip(
        ax, ["normal force (N)", "pressure (V)", "interface (V)", "slip (mm/s)", "Kp"], strict=True
    ):
        a.set_ylabel(label)
    _mark_phases(ax, one)
    ax[0].legend(fontsize=8, ncol=5, loc="upper left", frameon=False)
    ax[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def _mark_phases(axes, one: pd.DataFrame) -> None:
    ph = one.phase.to_numpy()
    t = one.t_s.to_numpy()
    change = np.flatnonzero(ph[1:] != ph[:-1]) + 1
    for k in change:
        for a in axes:
            a.axvline(t[k], color="grey", lw=0.5, alpha=0.6)
        axes[0].annotate(
            ph[k], (t[k], 1.0), xycoords=("data", "axes fraction"), fontsize=7, va="bottom"
        )


KIND_COLORS = {
    "noise": "#7f8c8d",
    "contact": "#27ae60",
    "disengage": "#2980b9",
    "slip": "#c0392b",
}


def figS5_threshold_calibration(result):
    """Fig. S5: event changes vs maintain-state noise per channel, the SVM threshold, 3 sigma."""
    samples = result.samples
    fig, axes = plt.subplots(1, 2, figsize=(12, 4))
    thr = {"pressure": result.thresholds.pressure_v, "interface": result.thresholds.interface_v}
    names = {"pressure": "pressure, Uthresh1", "interface": "interface, Uthresh2"}
    used = result.config.events_for
    for ax, ch in zip(axes, ("pressure", "interface"), strict=True):
        s = samples[samples.channel == ch]
        lo = max(1e-6, s.change_v[s.change_v > 0].min())
        bins = np.logspace(np.log10(lo), np.log10(s.change_v.max() * 1.1), 50)
        for kind in ("noise", "contact", "disengage", "slip"):
            v = s[s.kind == kind].change_v
            if v.empty:
                continue
            label = f"{kind} (n={len(v)})" + (
                "" if kind == "noise" or kind in used[ch] else ", not used"
            )
            ax.hist(
                v,
                bins=bins,
                alpha=0.55,
                color=KIND_COLORS[kind],
                label=label,
                density=False,
                log=True,
            )
        ax.set_xscale("log")
        ax.axvline(thr[ch], color="k", lw=1.8, label=f"SVM threshold {1000 * thr[ch]:.1f} mV")
        sig3 = 3 * result.no_contact_sigma_v[ch]
        ax.axvline(
            sig3, color="k", lw=1.2, ls="--", label=f"3 sigma no-contact {1000 * sig3:.2f} mV"
        )
        ax.set_xlabel("|change against reference| (V)")
        ax.set_ylabel("samples")
        ax.set_title(names[ch])
        ax.legend(fontsize=8, frameon=False)
    fig.suptitle("One-object learning: signal changes at events vs noise, four paper-cup pickups")
    fig.tight_layout()
    return fig


def fig3cde_cognition(trace: pd.DataFrame, title: str = ""):
    """Fig. 3C-E on a real trace: each finger's contact change, the vote, grasp state, Kp."""
    from matplotlib.colors import ListedColormap

    fingers = list(dict.fromkeys(trace.finger))
    one = trace[trace.finger == fingers[0]].reset_index(drop=True)
    t = one.t_s.to_numpy()
    codes = np.vstack([trace[trace.finger == f].change.to_numpy() for f in fingers])
    fig, ax = plt.subplots(
        5, 1, figsize=(11, 9), sharex=True, gridspec_kw={"height_ratios": [1.2, 0.6, 0.8, 1, 1]}
    )
    cmap = ListedColormap(["#c0392b", "#ecf0f1", "#27ae60"])
    ax[0].pcolormesh(
        np.r_[t, t[-1] + 0.02],
        np.arange(len(fingers) + 1),
        codes,
        cmap=cmap,
        vmin=-1.5,
        vmax=1.5,
        shading="flat",
    )
    ax[0].set_yticks(np.arange(len(fingers)) + 0.5, fingers)
    ax[0].set_title(
        "(C) contact change per finger: green positive, red negative, blank maintain",
        fontsize=9,
        loc="left",
    )
    ax[1].step(t, one.vote, where="post", color="k")
    ax[1].set_yticks([-1, 0, 1], ["neg", "keep", "pos"])
    ax[1].set_title("vote", fontsize=9, loc="left")
    state = one.grasp_state.map({"no_contact": 0, "unstable": 1, "stable": 2})
    ax[2].step(t, state, where="post", color="#8e44ad")
    ax[2].set_yticks([0, 1, 2], ["no contact", "unstable", "stable"])
    ax[2].set_title("(D) grasp state", fontsize=9, loc="left")
    ax[3].plot(t, one.kp_nm_per_rad, color="k")
    ax[3].set_ylabel("Kp (N m/rad)")
    ax3b = ax[3].twinx()
    ax3b.plot(t, one.grip_force_n, color="#e67e22", lw=1)
    ax3b.set_ylabel("grip (N)", color="#e67e22")
    ax[3].set_title("(E) control: grip gain Kp and the grip force it gives", fontsize=9, loc="left")
    ax[4].plot(t, 100 * (one.object_z_m - one.object_z_m.iloc[0]), color="#2c3e50")
    ax[4].set_ylabel("object rise (cm)")
    for f in fingers:
        g = trace[trace.finger == f]
        ax4b = ax[4]
        ax4b.plot(
            g.t_s, 1000 * g.slip_speed_m_s / 10, lw=0.6, alpha=0.6, color=FINGER_COLORS.get(f)
        )
    ax[4].set_title("object rise; thin lines: fingertip slip speed (cm/s)", fontsize=9, loc="left")
    ax[4].set_xlabel("time (s)")
    _mark_phases(ax, one)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


CONTROLLER_COLORS = {"hinst": "#c0392b", "fixed": "#7f8c8d", "romano": "#2980b9"}
FAILURE_COLORS = {
    "success": "#27ae60",
    "not_lifted": "#95a5a6",
    "slipped": "#e67e22",
    "dropped": "#d35400",
    "crushed": "#8e44ad",
    "toppled": "#34495e",
    "not_released": "#16a085",
}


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
        ax.plot(sweep.index, 100 * sweep.success, "o-", color="k", label="fixed grip: success")
        ax.plot(
            sweep.index,
            100 * sweep.crushed,
            "s--",
            color=FAILURE_COLORS["crushed"],
            label="crushed",
        )
        ax.plot(
            sweep.index,
            100 * sweep.not_held,
            "^--",
            color=FAILURE_COLORS["slipped"],
            label="not held (not lifted / slipped / dropped)",
        )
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


OUTCOME_COLORS = {"success": "#27ae60", "failed to release": "#e67e22", "tongs dropped": "#c0392b"}


def figS6_pressure_angle(runs: dict[str, tuple]):
    """Fig. S6: thumb+index pressure against their joint-angle change, for three outcomes, with
    the pressure/angle criterion's inflections marked; below, the ratio over time."""
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    for col, (name, (result, trace)) in enumerate(runs.items()):
        ax = axes[0, col]
        color = OUTCOME_COLORS.get(name, "k")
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
        _mark_phases([ax], one)
    fig.suptitle("Pressure/angle criterion with tongs: success, failed to release, tongs dropped")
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


RELATION_STYLES = {
    "plan": ("#2c3e50", "solid"),
    "before": ("#2980b9", "dashed"),
    "tool": ("#c0392b", "dotted"),
}


def fig6b_task_graph(graph, focus: str | None = "serve_breakfast"):
    """Fig. 6B / S2: the task graph (tasks and objects; plan, before and tool relations)."""
    import networkx as nx

    g = graph.g
    if focus is not None and focus in g:
        keep = {focus} | nx.descendants(g, focus)
        for n in list(keep):
            keep |= set(g.predecessors(n)) if g.nodes[n].get("kind") == "task" else set()
        g = g.subgraph(keep)
    fig, ax = plt.subplots(figsize=(13, 8))
    tasks = [n for n, d in g.nodes(data=True) if d.get("kind") == "task"]
    objs = [n for n, d in g.nodes(data=True) if d.get("kind") != "task"]
    pos = nx.kamada_kawai_layout(nx.Graph(g))
    nx.draw_networkx_nodes(
        g, pos, nodelist=tasks, node_color="#f5cba7", node_size=1700, node_shape="s", ax=ax
    )
    nx.draw_networkx_nodes(g, pos, nodelist=objs, node_color="#aed6f1", node_size=1300, ax=ax)
    nx.draw_networkx_labels(g, pos, font_size=8, ax=ax)
    for rel, (color, style) in RELATION_STYLES.items():
        edges = [(u, v) for u, v, d in g.edges(data=True) if d.get("relation") == rel]
        nx.draw_networkx_edges(
            g,
            pos,
            edgelist=edges,
            edge_color=color,
            style=style,
            arrows=True,
            arrowsize=14,
            ax=ax,
            node_size=1500,
        )
        ax.plot([], [], color=color, ls=style, label=f"{rel} relation")
    ax.scatter([], [], marker="s", color="#f5cba7", s=120, label="task")
    ax.scatter([], [], marker="o", color="#aed6f1", s=120, label="object")
    ax.legend(loc="lower left", fontsize=8)
    ax.set_title(f"task graph around '{focus}'" if focus else "task graph")
    ax.set_axis_off()
    fig.tight_layout()
    return fig


def fig6c_tactile(tongs_trace: pd.DataFrame, egg_trace: pd.DataFrame, cup_trace: pd.DataFrame):
    """Fig. 6C: tactile records of (i, ii) the cake picked with tongs and released onto the
    plate, (iii) an egg picked up, (iv) a cup of water picked up, slipping and corrected."""
    fig, axes = plt.subplots(2, 2, figsize=(13, 8))
    tr = tongs_trace
    for ax, phases, title in (
        (
            axes[0, 0],
            ("grasp_tool", "carry", "squeeze", "lift"),
            "(i) picking up the cake with tongs",
        ),
        (axes[0, 1], ("move", "release", "hold"), "(ii) releasing the cake onto the plate"),
    ):
        seg = tr[tr.phase.isin(phases)]
        ax.plot(seg.t_s, seg.pressure_sum_v, color="#16a085", label="thumb + index pressure (V)")
        ax2 = ax.twinx()
        ax2.plot(
            seg.t_s,
            seg.ratio_v_per_rad,
            color="#8e44ad",
            lw=0.8,
            alpha=0.7,
            label="dPressure/dAngle (V/rad)",
        )
        ax2.set_ylim(-2, 10)
        ev = seg[seg.criterion != 0]
        ax.scatter(
            ev.t_s,
            ev.pressure_sum_v,
            c=np.where(ev.criterion > 0, "k", "w"),
            edgecolors="k",
            zorder=5,
            label="inflection",
        )
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=7, loc="upper left")
        ax2.legend(fontsize=7, loc="upper right")
        _mark_phases([ax], seg.assign(finger="x"))
    for ax, trace, title in (
        (axes[1, 0], egg_trace, "(iii) picking up an egg"),
        (axes[1, 1], cup_trace, "(iv) picking up a cup of water: slip and grip correction"),
    ):
        one = trace[trace.finger == "thumb"]
        ax.plot(one.t_s, one.pressure_v, color="#16a085", label="thumb pressure (V)")
        ax.plot(one.t_s, one.interface_v, color="#8e44ad", label="thumb interface (V)")
        ax2 = ax.twinx()
        ax2.plot(one.t_s, one.kp_nm_per_rad, color="k", lw=1, label="Kp (N m/rad)")
        state = one.grasp_state.map({"no_contact": 0, "unstable": 1, "stable": 2})
        ax2.step(
            one.t_s,
            0.1 * state,
            where="post",
            color="#c0392b",
            lw=0.8,
            label="state (0 / 0.1 / 0.2 = none / unstable / stable)",
        )
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("time (s)")
        ax.legend(fontsize=7, loc="upper left")
        ax2.legend(fontsize=7, loc="upper right")
        _mark_phases([ax], one)
    fig.tight_layout()
    return fig
