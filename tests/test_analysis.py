"""The push fault's split by the grip's friction against the shove (pure pandas)."""

import pandas as pd
import pytest

from hinst.experiments.analysis import push_holding
from hinst.experiments.headlines import push_values


def _faults() -> pd.DataFrame:
    rows = [
        # object, fault, success, peak grip (N), out of reach
        ("grape", "push", False, 2.0, ""),
        ("grape", "push", False, 2.5, ""),
        ("can", "push", True, 30.0, ""),
        ("can", "push", False, 20.0, ""),
        ("can", "noise_3x", True, 1.0, ""),  # another fault: left out
        ("balloon", "push", False, 19.0, "too wide"),  # out of reach: left out
    ]
    return pd.DataFrame(
        rows, columns=["object", "fault", "success", "peak_grip_force_n", "out_of_reach"]
    ).assign(failure=None)


def test_the_push_trials_are_split_by_friction_times_grip_against_the_shove():
    push = push_holding(_faults(), {"grape": 0.45, "can": 0.35, "balloon": 0.8}, 3.0)
    assert list(push.object) == ["grape", "grape", "can", "can"]
    assert push.friction_hold_n.tolist() == pytest.approx([0.9, 1.125, 10.5, 7.0])
    assert push.above_push.tolist() == [False, False, True, True]
    v = push_values(push, 3.0)["push_margin"]
    assert v["value"]["above"]["value"] == pytest.approx(0.5)
    assert v["value"]["below"]["value"] == pytest.approx(0.0)
    assert "50 % of the 2 trials" in v["text"] and "0 % of the 2 below" in v["text"]


def test_the_push_figure_marks_the_shove():
    from hinst.plots import fig_push_margin

    push = push_holding(_faults(), {"grape": 0.45, "can": 0.35, "balloon": 0.8}, 3.0)
    fig = fig_push_margin(push, 3.0)
    ax = fig.axes[0]
    assert ax.get_xscale() == "log"
    assert any(line.get_xdata()[0] == 3.0 for line in ax.get_lines())
