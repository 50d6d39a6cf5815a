"""The typical-event read-out of Fig. 3B (hinst.experiments.signals) on a synthetic trace."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hinst.experiments.signals import event_changes, until_touched_again


def _release_then_rub() -> pd.DataFrame:
    """One fingertip at 50 Hz: held until 0.30 s, released (both channels fall), then from
    0.40 s it brushes the object again on the way up (the interface channel rises with the rub)."""
    t = np.round(np.arange(0.0, 0.62, 0.02), 2)
    force = np.where(t < 0.30, 1.0, np.where((t >= 0.40) & (t < 0.48), 0.02, 0.0))
    interface = np.where(t < 0.24, 0.85, 0.85 - 0.15 * np.clip((t - 0.24) / 0.12, 0, 1))
    interface = interface + np.where(force == 0.02, 0.32, 0.0)  # the rub heats the interface
    pressure = np.where(t < 0.24, 1.07, 1.0)
    return pd.DataFrame(
        {
            "t_s": t,
            "normal_force_n": force,
            "interface_v": interface,
            "pressure_v": pressure,
            "slip_speed_m_s": np.where(force == 0.02, 0.12, 0.0),
        }
    )


def test_the_disengage_window_ends_where_the_fingertip_touches_again():
    trace = _release_then_rub()
    changes = event_changes({"disengage": (trace, 0.24, "thumb")})
    row = changes.loc["disengage"]
    # the paper's disengage: both channels fall; the later rub is another contact
    assert row["interface change (V)"] < -0.1
    assert row["pressure change (V)"] < 0
    assert row["slide (mm/s)"] < 1.0


def test_a_window_without_a_new_touch_is_kept_whole():
    trace = _release_then_rub()
    held = trace[trace.t_s < 0.30]  # never lets go
    assert len(until_touched_again(held)) == len(held)
    let_go = trace[trace.t_s < 0.40]  # lets go, never touches again
    assert len(until_touched_again(let_go)) == len(let_go)
    cut = until_touched_again(trace)
    assert cut.t_s.max() < 0.40 and (cut.normal_force_n > 0).any()
