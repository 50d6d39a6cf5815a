"""What every figure module shares: the non-interactive backend, colours, saving, phase marks."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402, F401  (re-exported for the figure modules)
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

FINGER_COLORS = {"index": "#1f77b4", "middle": "#ff7f0e", "ring": "#2ca02c", "thumb": "#d62728"}


def save(fig, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=130, bbox_inches="tight")
    return path


def mark_phases(axes, one: pd.DataFrame) -> None:
    ph = one.phase.to_numpy()
    t = one.t_s.to_numpy()
    change = np.flatnonzero(ph[1:] != ph[:-1]) + 1
    for k in change:
        for a in axes:
            a.axvline(t[k], color="grey", lw=0.5, alpha=0.6)
        axes[0].annotate(
            ph[k], (t[k], 1.0), xycoords=("data", "axes fraction"), fontsize=7, va="bottom"
        )


def outcome_strip(ax, rows, seed: int = 0) -> None:
    """A yes/no outcome against a value: ``rows`` = ((x values, colour, label) for "no", the
    same for "yes"), drawn at y 0 and 1 with a seeded vertical jitter so that points do not
    hide each other."""
    rng = np.random.default_rng(seed)
    for y, (x, colour, label) in enumerate(rows):
        x = np.asarray(x, float)
        jitter = rng.uniform(-0.2, 0.2, len(x))
        ax.scatter(x, y + jitter, s=14, color=colour, alpha=0.7, label=label)
    ax.set_ylim(-0.6, 1.6)
