"""One function per paper figure: each takes tidy data (DataFrames from the experiments) and
returns a matplotlib Figure. Notebooks call these and save the figures with :func:`save`; no
plotting logic lives in a notebook. The figures live in one module per part of the paper."""

from __future__ import annotations

from hinst.plots._base import FINGER_COLORS, save
from hinst.plots.pickups import (
    fig4a_success,
    fig4b_comparison,
    fig_edge_hold,
    fig_held_out_batches,
    fig_push_margin,
    fig_robustness,
    fig_tradeoff,
)
from hinst.plots.service import fig6b_task_graph, fig6c_tactile
from hinst.plots.signals import (
    fig3b_typical_signals,
    fig3cde_cognition,
    figS5_threshold_calibration,
    pickup_overview,
)
from hinst.plots.tools import fig5b_step_success, fig_release_by_contact_grip, figS6_pressure_angle

__all__ = [
    "FINGER_COLORS",
    "fig3b_typical_signals",
    "fig3cde_cognition",
    "fig4a_success",
    "fig4b_comparison",
    "fig_edge_hold",
    "fig5b_step_success",
    "fig_release_by_contact_grip",
    "fig6b_task_graph",
    "fig6c_tactile",
    "figS5_threshold_calibration",
    "figS6_pressure_angle",
    "fig_held_out_batches",
    "fig_push_margin",
    "fig_robustness",
    "fig_tradeoff",
    "pickup_overview",
    "save",
]
