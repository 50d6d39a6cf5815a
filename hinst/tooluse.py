"""Tool use: the pressure/angle criterion (paper "The Characteristic Criterion of Executing
Operation", Fig. S6 and 6C; SPEC section 6). Pure Python and numpy, no pybullet.

While the hand holds a tool, the contact-change logic of the fingertips cannot see what happens
at the far end of the tool. The paper's criterion: the sum of the thumb and index pressure
signals against the sum of the thumb and index joint-angle changes; the ratio
dPressure / dAngle rises sharply when the hand, or the tool it holds, meets something, and falls
sharply on separation. A linear-kernel SVM on measured ratios gives the threshold.

Here, per 20 ms tick, :class:`PressureAngleCriterion` takes the pressure sum (V) and the angle
sum (rad, changes counted in the closing sense, relative to any reference) and forms, over a
sliding window of ``window_ticks``, the stiffness the fingers meet::

    ratio = |dP| / (|dA| + angle_floor)          (V/rad)

``angle_floor`` keeps the ratio finite when the fingers stop: then the ratio is the pressure
change itself over a small angle, i.e. large. A compliant load (fingers closing the tongs against
their spring) gives a small ratio; a blocked one (the tongs' pads on the object, or an arm at its
stop) a large one. The criterion is a two-state machine, *compliant* and *stiff*:

* compliant -> stiff when the ratio stays above ``rise_v_per_rad`` for ``confirm_ticks``:
  **+1**, contact made (directly or through the tool);
* stiff -> compliant when the ratio stays below ``fall_v_per_rad`` for ``confirm_ticks`` while
  the fingers really move (``|dA| >= min_angle_change_rad``): **-1**, separation;
* otherwise 0. A still hand (no change of either) is neither: the state is kept.

After ``reset(stiff=None)`` the state is *unknown*: the first sustained reading (stiff above
``rise_v_per_rad``, compliant below ``fall_v_per_rad`` while the fingers move) sets it without a
report, so a change is reported only from a state that was read or known, never from one
assumed (the release: see :class:`hinst.tool_policies.InstinctToolPolicy`).

:func:`fit_criterion` sets both thresholds from recorded runs with
:class:`hinst.calibration.ThresholdSVM`, labelling every tick from the simulation's ground
truth: tool tip on the object (label 1, stiff) or tool moving freely (label 0, compliant).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from enum import Enum
from typing import NamedTuple

import numpy as np
import pandas as pd

COMPLIANT, STIFF, UNKNOWN = 0, 1, 2


class ToolPhase(Enum):
    """What the tool-use task is doing (the finger policy's behaviour depends on it)."""

    APPROACH = "approach"  # the hand moves to the tool, fingers open
    GRASP_TOOL = "grasp_tool"  # close on the tool (and, once it holds, the rack lets go)
    CARRY = "carry"  # take the tool to the object and lower it around the object
    SQUEEZE = "squeeze"  # close the tool on the object
    LIFT = "lift"  # lift the object with the tool
    MOVE = "move"  # take it to the tray and lower it
    RELEASE = "release"  # open the tool: the object stays, the tool stays in the hand
    HOLD = "hold"  # keep holding the tool


class ToolReading(NamedTuple):
    """One 50 Hz sample for a tool-use finger policy.

    ``pressure_v`` / ``interface_v``: the four fingertip sensors (index, middle, ring, thumb);
    ``joint_angles_rad``: the index finger's four joints then the thumb's four;
    ``angle_sum_rad``: the sum of the thumb and index joint-angle changes in the closing sense,
    relative to the grasp's reference posture (what the criterion reads).
    """

    t_s: float
    pressure_v: tuple[float, ...] | list[float]
    interface_v: tuple[float, ...] | list[float]
    joint_angles_rad: tuple[float, ...] | list[float]
    angle_sum_rad: float
    phase: ToolPhase

    @property
    def pressure_sum_v(self) -> float:
        """Thumb + index pressure (the criterion's vertical axis)."""
        return float(self.pressure_v[0] + self.pressure_v[3])


@dataclass(frozen=True)
class CriterionConfig:
    """The pressure/angle criterion (volts, radians, ticks of 20 ms).

    The default thresholds are the linear-SVM fit of :func:`fit_criterion` on the recorded
    calibration runs of :func:`hinst.experiments.criterion_calibration.record_calibration_runs`
    (see there; ``calibrate_criterion()``), to two decimals, refitted whenever those runs change
    (notebook 05's full run checks it: :func:`hinst.experiments.criterion_calibration.
    check_defaults`): last on 2026-12-18, when the fit had drifted to 3.62 / 1.46 from the 2.82 /
    1.48 V/rad of an earlier fit (1.82 / 1.36 V/rad when the robot aimed at the true places).
    """

    window_ticks: int = 5
    angle_floor_rad: float = 0.004
    rise_v_per_rad: float = 3.62
    fall_v_per_rad: float = 1.46
    min_angle_change_rad: float = 0.006
    confirm_ticks: int = 2
    settle_ticks: int = 5  # after a reset, also wait this long: the pressure layer lags 80 ms

    def __post_init__(self) -> None:
        if self.window_ticks < 1 or self.confirm_ticks < 1 or self.settle_ticks < 0:
            raise ValueError(
                "CriterionConfig: window_ticks and confirm_ticks must be >= 1, settle_ticks >= 0"
            )
        if self.angle_floor_rad <= 0:
            raise ValueError("CriterionConfig.angle_floor_rad must be > 0 rad")
        if not 0 < self.fall_v_per_rad <= self.rise_v_per_rad:
            raise ValueError(
                "CriterionConfig: need 0 < fall_v_per_rad <= rise_v_per_rad "
                f"(got {self.fall_v_per_rad}, {self.rise_v_per_rad})"
            )


class PressureAngleCriterion:
    """Streaming dPressure/dAngle inflection detector: ``update(p, a) -> +1 / 0 / -1``."""

    def __init__(self, config: CriterionConfig | None = None, stiff: bool | None = False) -> None:
        self.config = config or CriterionConfig()
        self.reset(stiff)

    def reset(self, stiff: bool | None = False) -> None:
        """Start again; ``stiff`` says what the fingers press on now (e.g. a tool at its stop),
        or ``None``: not known, to be read from the first sustained ratio."""
        n = self.config.window_ticks + 1
        self._p = [0.0] * n
        self._a = [0.0] * n
        self._head = 0
        self._count = 0
        self.state = UNKNOWN if stiff is None else (STIFF if stiff else COMPLIANT)
        self._run = 0
        self.ratio = math.nan
        self.d_pressure_v = 0.0
        self.d_angle_rad = 0.0

    @property
    def stiff(self) -> bool:
        return self.state == STIFF

    def update(self, pressure_sum_v: float, angle_sum_rad: float) -> int:
        c = self.config
        n = c.window_ticks + 1
        head = self._head
        self._p[head] = float(pressure_sum_v)
        self._a[head] = float(angle_sum_rad)
        self._head = (head + 1) % n
        self._count += 1
        if self._count < n:
            return 0
        old = self._head  # the oldest sample, window_ticks ago
        dp = self._p[head] - self._p[old]
        da = self._a[head] - self._a[old]
        self.d_pressure_v = dp
        self.d_angle_rad = da
        ratio = abs(dp) / (abs(da) + c.angle_floor_rad)
        self.ratio = ratio
        if self._count < n + c.settle_ticks:
            return 0  # the grip command just changed course: the sensor has not caught up
        if self.state == UNKNOWN:
            moving = abs(da) >= c.min_angle_change_rad
            if ratio > c.rise_v_per_rad:
                self._run = self._run + 1 if self._run > 0 else 1
            elif ratio < c.fall_v_per_rad and moving:
                self._run = self._run - 1 if self._run < 0 else -1
            else:
                self._run = 0
            if abs(self._run) >= c.confirm_ticks:  # read, not a change: no report
                self.state = STIFF if self._run > 0 else COMPLIANT
                self._run = 0
            return 0
        if self.state == COMPLIANT:
            self._run = self._run + 1 if ratio > c.rise_v_per_rad else 0
            if self._run >= c.confirm_ticks:
                self.state = STIFF
                self._run = 0
                return 1
        else:
            moving = abs(da) >= c.min_angle_change_rad
            self._run = self._run + 1 if (ratio < c.fall_v_per_rad and moving) else 0
            if self._run >= c.confirm_ticks:
                self.state = COMPLIANT
                self._run = 0
                return -1
        return 0


def ratio_series(
    pressure_sum_v: Sequence[float] | np.ndarray,
    angle_sum_rad: Sequence[float] | np.ndarray,
    config: CriterionConfig | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """The criterion's ratio and angle change for every tick of a recorded run (NaN for the
    first ``window_ticks``)."""
    c = config or CriterionConfig()
    p = np.asarray(pressure_sum_v, float)
    a = np.asarray(angle_sum_rad, float)
    w = c.window_ticks
    dp = np.full(p.shape, np.nan)
    da = np.full(a.shape, np.nan)
    if len(p) > w:
        dp[w:] = p[w:] - p[:-w]
        da[w:] = a[w:] - a[:-w]
    return np.abs(dp) / (np.abs(da) + c.angle_floor_rad), da


@dataclass(frozen=True)
class CriterionFit:
    """The fitted criterion and what it was fitted on."""

    config: CriterionConfig
    rise_samples: dict[str, int]
    fall_samples: dict[str, int]
    rise_margin_v_per_rad: float
    fall_margin_v_per_rad: float
    fall_fit_v_per_rad: float  # the release SVM's own threshold, before capping at the rise


def label_ticks(
    run: pd.DataFrame, config: CriterionConfig | None = None, event_ticks: int = 10
) -> pd.DataFrame:
    """Ratios of one recorded run with ground-truth labels.

    ``run`` needs per-tick columns ``phase``, ``pressure_sum_v``, ``angle_sum_rad``,
    ``kp_nm_per_rad``, ``closure``, ``tip_contact`` (the tool's tip holds the object: both pads
    touch it) and ``tip_gap_m`` (the tool's opening). Kept: squeeze and release ticks whose
    window sees the grip command change (a still grip says nothing about stiffness), none in
    the first ``window_ticks + settle_ticks`` of a phase (the criterion is blind then), and only
    windows without a transition: label 1 (stiff), the tip holds the object all through the
    window; label 0 (compliant), it touches nothing and the tool moves all through the window
    (its gap changes by more than 0.1 mm every tick). The tool held still at its own stop is
    neither, and is left out. ``near_event`` marks the windows ending within ``event_ticks``
    (plus the window length) of a contact's start or end: the inflections themselves.

    Returns columns ``phase``, ``ratio``, ``d_angle_rad``, ``label``, ``near_event``.
    """
    c = config or CriterionConfig()
    w = c.window_ticks
    ratio, da = ratio_series(run["pressure_sum_v"], run["angle_sum_rad"], c)
    rolling = {"window": w + 1, "min_periods": w + 1}
    contact = run["tip_contact"].astype(float)
    all_contact = (contact.rolling(**rolling).min() > 0.5).to_numpy()
    no_contact = (contact.rolling(**rolling).max() < 0.5).to_numpy()
    speed = run["tip_gap_m"].diff().abs()
    moving = (speed.rolling(w, min_periods=w).min() > 1e-4).to_numpy()
    grip = run["kp_nm_per_rad"].diff().abs() + run["closure"].diff().abs()
    active = (grip.rolling(w, min_periods=w).min() > 0.0).to_numpy()
    flags = run["tip_contact"].to_numpy(bool)
    events = np.flatnonzero(flags[1:] != flags[:-1]) + 1
    near = np.zeros(len(run), bool)
    for e in events:
        near[max(0, e - event_ticks) : e + w + event_ticks + 1] = True
    phase = run["phase"].to_numpy()
    started = np.r_[True, phase[1:] != phase[:-1]]
    since_start = np.arange(len(run)) - np.maximum.accumulate(
        np.where(started, np.arange(len(run)), 0)
    )
    settled = since_start >= w + c.settle_ticks
    label = np.full(len(run), -1)
    label[all_contact] = 1
    label[no_contact & moving] = 0
    out = pd.DataFrame(
        {
            "phase": run["phase"].to_numpy(),
            "ratio": ratio,
            "d_angle_rad": da,
            "label": label,
            "near_event": near,
        }
    )
    keep = np.array(out.phase.isin([ToolPhase.SQUEEZE.value, ToolPhase.RELEASE.value]))
    keep &= (label >= 0) & active & settled & np.isfinite(ratio)
    return out[keep].reset_index(drop=True)


def fit_criterion(
    runs: Sequence[pd.DataFrame],
    config: CriterionConfig | None = None,
    svm_c: float = 10.0,
) -> CriterionFit:
    """Fit the two thresholds with a linear-kernel SVM on the ratios, labelled from the ground
    truth of recorded runs (see :func:`label_ticks`).

    * rise (contact made): squeeze ticks near the tip-contact start, compliant (the tool closing
      freely) against stiff (the tip on the object): the threshold that finds the inflection;
    * fall (separation): every release tick with the grip changing and the fingers moving
      (``|dA| >= min_angle_change_rad``): stiff (the object still held, including the hand's own
      give as the grip eases) against compliant (the tool opening freely): the threshold that
      must not fire while the object is held (if no stiff tick moves the fingers, all stiff
      release ticks are used). It is kept at or below the rise threshold.
    """
    from hinst.calibration import ThresholdSVM

    c = config or CriterionConfig()
    ticks = pd.concat([label_ticks(r, c) for r in runs], ignore_index=True)
    squeeze = ticks[(ticks.phase == ToolPhase.SQUEEZE.value) & ticks.near_event]
    release = ticks[ticks.phase == ToolPhase.RELEASE.value]
    moving = release.d_angle_rad.abs() >= c.min_angle_change_rad
    if (moving & (release.label == 1)).any():  # else no stiff tick could fire a -1 anyway
        release = release[moving]
    fits = []
    for part, name in ((squeeze, "squeeze"), (release, "release")):
        counts = part.label.value_counts()
        if counts.get(0, 0) == 0 or counts.get(1, 0) == 0:
            raise ValueError(
                f"fit_criterion: the {name} ticks need both labels (tip on the object and tool "
                f"moving freely); got {dict(counts)}"
            )
        svm = ThresholdSVM(C=svm_c, scale=0.1).fit(part.ratio.to_numpy(), part.label.to_numpy())
        fits.append((svm, {str(k): int(v) for k, v in counts.items()}))
    (rise, rise_n), (fall, fall_n) = fits
    rise_v = float(rise.threshold_)
    fall_v = float(min(fall.threshold_, rise_v))
    fitted = replace(c, rise_v_per_rad=rise_v, fall_v_per_rad=fall_v)
    return CriterionFit(
        config=fitted,
        rise_samples=rise_n,
        fall_samples=fall_n,
        rise_margin_v_per_rad=float(rise.margin_),
        fall_margin_v_per_rad=float(fall.margin_),
        fall_fit_v_per_rad=float(fall.threshold_),
    )
