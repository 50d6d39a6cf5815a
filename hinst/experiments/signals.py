"""Runs behind the typical-signal figure (paper Fig. 3B): paper-cup pickups with one grip.

The grip is the one-object-learning configuration (``hinst calibrate`` chose it and stored it in
``data/thresholds.json``; :func:`hinst.calibration.load_calibration_grip`): a fixed gain that
holds the empty paper cup and lets the cup 1/3 full of water slip while it is lifted, as the
paper's four calibration pickups did ("two had 1/3 of the cup filled with water to induce
slipping during lifting"). :func:`event_windows` finds each typical event on a fingertip where it
truly happens.

These pickups, and the one-object learning's (:mod:`hinst.experiments.one_object_learning`),
hold the cup in the precision pinch at the fingertips' full depth, its near side 3 cm from the
palm (:data:`CUP_PINCH`): the benchmark's pinch from the side holds a cup a wrap's gap from the
palm (``GraspConfig.side_pinch_at_palm``), where the cup with water no longer slips as it is
lifted, the event the calibration learns from and the figure shows.
"""

from __future__ import annotations

import pandas as pd

from hinst.calibration import load_calibration_grip
from hinst.controllers import make_controller
from hinst.experiments.pickup import PickupConfig, PickupResult, run_pickup
from hinst.grasp import GraspConfig
from hinst.objects import load_catalog

CUPS = ("paper_cup_empty", "paper_cup_water")
# the calibration cups' pickups: the pinch from the side at the fingertips' full depth (above)
CUP_PINCH = PickupConfig(grasp=GraspConfig(side_pinch_at_palm=False))


def cup_pickup(
    name: str, seed: int = 0, kp_nm_per_rad: float | None = None
) -> tuple[PickupResult, pd.DataFrame]:
    """One fixed-grip pickup of a calibration cup (at the calibration grip unless
    ``kp_nm_per_rad`` is given), with its per-tick trace."""
    spec = load_catalog()[name]
    kp = load_calibration_grip() if kp_nm_per_rad is None else kp_nm_per_rad
    return run_pickup(spec, make_controller(f"fixed:{kp!r}"), seed, CUP_PINCH, trace=True)


def _finger(trace: pd.DataFrame, finger: str) -> pd.DataFrame:
    return trace[trace.finger == finger].reset_index(drop=True)


def slipping_finger(trace: pd.DataFrame, phase: str = "lift") -> tuple[str, float]:
    """The finger whose fingertip slides fastest while ``phase`` lasts, and when (s)."""
    part = trace[(trace.phase == phase) & (trace.normal_force_n > 0.0)]
    if part.empty:
        part = trace[trace.phase == phase]
    row = part.loc[part.slip_speed_m_s.idxmax()]
    return str(row.finger), float(row.t_s)


def slide_onset(finger_trace: pd.DataFrame, phase: str = "lift", speed_m_s: float = 0.005) -> float:
    """When the fingertip of one finger's trace first slides faster than ``speed_m_s`` while
    ``phase`` lasts (s): the start of a slip, where the interface channel rises. (The fastest
    slide comes later, as the finger loses the object and both channels fall.)"""
    part = finger_trace[finger_trace.phase == phase]
    sliding = part[part.slip_speed_m_s > speed_m_s]
    return float(sliding.t_s.iloc[0]) if len(sliding) else float(part.t_s.iloc[0])


def event_windows(
    cup: pd.DataFrame, water_cup: pd.DataFrame, finger: str = "thumb"
) -> dict[str, tuple[pd.DataFrame, float, str]]:
    """Find the four typical events of Fig. 3B in two pickup traces, each on a finger where the
    event truly happens.

    contact: ``finger``'s first touch in the grasp of ``cup``; disengage: the
    start of its release; maintain: the middle of its hold; slip: the onset of the slide
    (:func:`slide_onset`) of the water-filled cup while it is lifted, on the finger that slides
    fastest (:func:`slipping_finger`).
    Returns name -> (that finger's trace, event time, finger).
    """
    a = _finger(cup, finger)
    grasp = a[(a.phase == "grasp") & (a.normal_force_n > 0.0)]
    t_contact = float(grasp.t_s.iloc[0]) if len(grasp) else float(a.t_s.iloc[0])
    rel = a[a.phase == "release"]
    t_release = float(rel.t_s.iloc[0]) if len(rel) else float(a.t_s.iloc[-1])
    hold = a[a.phase == "hold"]
    t_hold = float(hold.t_s.iloc[len(hold) // 2]) if len(hold) else t_contact + 2.0
    slip_finger, _ = slipping_finger(water_cup)
    b = _finger(water_cup, slip_finger)
    return {
        "contact": (a, t_contact, finger),
        "disengage": (a, t_release, finger),
        "slip": (b, slide_onset(b), slip_finger),
        "maintain": (a, t_hold, finger),
    }


def until_touched_again(window: pd.DataFrame) -> pd.DataFrame:
    """One finger's event window, cut where its fingertip touches the object again after it
    has let go: a new contact is a new event. (The fixed grip opens at once, so the thumb
    leaves the paper cup in the retreat, and on the way up it may brush the rim: that rub is
    not the disengagement.)"""
    touching = (window.normal_force_n > 0.0).to_numpy()
    if not touching.any():
        return window
    first = int(touching.argmax())
    gone = ~touching[first:]
    if not gone.any():
        return window
    let_go = first + int(gone.argmax())
    again = touching[let_go:]
    return window.iloc[: let_go + int(again.argmax())] if again.any() else window


def event_changes(windows: dict[str, tuple], span_s: float = 0.3) -> pd.DataFrame:
    """For each typical event of :func:`event_windows`: the finger, the change of each channel
    over ``span_s`` after it (volts, against the mean of the 0.1 s before), its range, and the
    fingertip's fastest slide then, so the figure's reading is also a number. A window ends
    early where its fingertip touches again after letting go (:func:`until_touched_again`)."""
    rows = []
    for name, (tr, t0, who) in windows.items():
        before = tr[(tr.t_s >= t0 - 0.1) & (tr.t_s < t0)]
        after = until_touched_again(tr[(tr.t_s >= t0) & (tr.t_s <= t0 + span_s)])
        if before.empty or after.empty:
            continue
        row = {"event": name, "finger": who}
        for ch in ("interface_v", "pressure_v"):
            ref = before[ch].mean()
            dev = after[ch] - ref
            row[f"{ch[:-2]} change (V)"] = float(dev.iloc[dev.abs().argmax()])
            row[f"{ch[:-2]} range (V)"] = float(after[ch].max() - after[ch].min())
        row["slide (mm/s)"] = 1000 * float(after.slip_speed_m_s.max())
        rows.append(row)
    return pd.DataFrame(rows).set_index("event")


def hinst_pickup(
    name: str = "paper_cup_water", seed: int = 0, thresholds_path=None
) -> tuple[PickupResult, pd.DataFrame]:
    """One Hinst pickup (calibrated thresholds from ``data/thresholds.json``), with trace, in
    the calibration cups' pinch (:data:`CUP_PINCH`)."""
    from hinst.calibration import load_thresholds

    spec = load_catalog()[name]
    controller = make_controller("hinst", load_thresholds(thresholds_path))
    return run_pickup(spec, controller, seed, CUP_PINCH, trace=True)
