"""Figures of task planning and the breakfast service (paper Fig. 6B, 6C)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hinst.plots._base import mark_phases, plt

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
    # every order below is sorted, so every run draws the same picture: a subgraph's nodes and
    # edges come in the order of a set of names, which changes with the interpreter's string
    # hashing (PYTHONHASHSEED), and so would the layout's start and what is drawn over what
    nodes = sorted(g.nodes, key=str)
    tasks = [n for n in nodes if g.nodes[n].get("kind") == "task"]
    objs = [n for n in nodes if g.nodes[n].get("kind") != "task"]
    layout_graph = nx.Graph()
    layout_graph.add_nodes_from(nodes)
    edges = {tuple(sorted((u, v), key=str)) for u, v in g.edges()}
    layout_graph.add_edges_from(sorted(edges, key=str))
    pos = nx.kamada_kawai_layout(layout_graph)
    nx.draw_networkx_nodes(
        g, pos, nodelist=tasks, node_color="#f5cba7", node_size=1700, node_shape="s", ax=ax
    )
    nx.draw_networkx_nodes(g, pos, nodelist=objs, node_color="#aed6f1", node_size=1300, ax=ax)
    nx.draw_networkx_labels(g, pos, labels={n: n for n in nodes}, font_size=8, ax=ax)
    for rel, (color, style) in RELATION_STYLES.items():
        edges = sorted(
            ((u, v) for u, v, d in g.edges(data=True) if d.get("relation") == rel), key=str
        )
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
        mark_phases([ax], seg.assign(finger="x"))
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
        mark_phases([ax], one)
    fig.tight_layout()
    return fig
