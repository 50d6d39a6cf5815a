"""One-object learning: threshold calibration from four paper-cup pickups (paper "Grasping
Experiment", Fig. S5).

Four pickups of the paper cup with one grip configuration (two empty, two 1/3 full of water, which
slips while lifted): each grasps on the table, lifts, and releases. The configuration is chosen by
a stated rule from a sweep of fixed grips over the same four pickups (:class:`CalibrationConfig`),
which also sets the fixed-force baseline's grip; both are stored with the thresholds. From the
traces we extract, per channel, the signal change (current value against the reference window,
0.4 s to 0.2 s before) at every contact, disengagement and slip, and the change at every tick of
the maintain state (no contact, and a still, stable hold). A linear-kernel SVM on the 1-D values
separates events from noise: the pressure threshold Uthresh1 (events: contact, disengage) and the
interface threshold Uthresh2 (events: contact, disengage, slip). Check: both above 3 sigma of the
no-contact noise. We also measure how soon after contact onset the change crosses the threshold,
the paper's basis for "0.1 s of positive change = stable".

Events are located from the simulation's ground truth (fingertip normal force crossing the
0.01 N detection limit, sliding speed above 1 cm/s), as the paper located them from its
experiments; the thresholds themselves come only from the sensor volts.

This module is pure (pandas and scikit-learn on recorded traces; no simulator): the thresholds
file, the SVM estimator and the extraction. The four pickups themselves are run by
:func:`hinst.experiments.one_object_learning.calibrate`.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.svm import SVC
from sklearn.utils.validation import check_is_fitted, check_X_y

from hinst import paths
from hinst.atomic import write_atomic
from hinst.cognition import ReferenceWindow, Thresholds

THRESHOLDS_VERSION = 2


REGENERATE = "regenerate it with `hinst calibrate`"


class ThresholdFileError(ValueError):
    """The thresholds file is missing or unreadable; the message says how to regenerate it."""


def _read_file(path: str | Path | None) -> tuple[Path, dict]:
    path = Path(path) if path is not None else paths.THRESHOLDS
    if not path.exists():
        raise ThresholdFileError(f"{path}: no thresholds file; {REGENERATE}")
    try:
        d = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ThresholdFileError(f"{path}: not readable as JSON ({e}); {REGENERATE}") from e
    if not isinstance(d, dict):
        raise ThresholdFileError(f"{path}: expected a JSON object; {REGENERATE}")
    if d.get("version") != THRESHOLDS_VERSION:
        raise ThresholdFileError(
            f"{path}: field 'version' is {d.get('version')!r}, this hinst reads version "
            f"{THRESHOLDS_VERSION}; {REGENERATE}"
        )
    return path, d


def load_thresholds(path: str | Path | None = None) -> Thresholds:
    """Read Uthresh1 / Uthresh2 from ``path`` (default ``data/thresholds.json``)."""
    path, d = _read_file(path)
    try:
        return Thresholds(
            pressure_v=float(d["pressure_threshold_v"]),
            interface_v=float(d["interface_threshold_v"]),
        )
    except KeyError as e:
        raise ThresholdFileError(f"{path}: field {e} is missing; {REGENERATE}") from e
    except (TypeError, ValueError) as e:
        raise ThresholdFileError(f"{path}: {e}; {REGENERATE}") from e


def load_calibration_grip(path: str | Path | None = None) -> float:
    """The one-object learning's grip (N m/rad), as ``hinst calibrate`` chose it."""
    path, d = _read_file(path)
    try:
        return float(d["procedure"]["calibration_kp_nm_per_rad"])
    except (KeyError, TypeError, ValueError) as e:
        raise ThresholdFileError(
            f"{path}: field 'procedure.calibration_kp_nm_per_rad' is missing; {REGENERATE}"
        ) from e


def load_fixed_grip(path: str | Path | None = None) -> float:
    """The pre-defined grip of the fixed-force baseline (N m/rad), set by the stated rule from
    the calibration pickups (:class:`CalibrationConfig`) and stored beside the thresholds."""
    path, d = _read_file(path)
    try:
        kp = float(d["fixed_grip"]["kp_nm_per_rad"])
    except (KeyError, TypeError) as e:
        raise ThresholdFileError(
            f"{path}: field 'fixed_grip.kp_nm_per_rad' is missing; {REGENERATE}"
        ) from e
    if not kp > 0:
        raise ThresholdFileError(f"{path}: field 'fixed_grip.kp_nm_per_rad' must be > 0")
    return kp


# -- the SVM threshold estimator ------------------------------------------------------------


class ThresholdSVM(ClassifierMixin, BaseEstimator):
    """Linear-kernel SVM on 1-D values: the threshold between noise (0) and events (1).

    scikit-learn estimator: ``fit(X, y)`` returns self; learned attributes end in ``_``:
    ``threshold_`` (same unit as X), ``svm_`` (the fitted SVC), ``margin_`` (half the width of
    the margin, unit of X), ``classes_``. ``X`` may be shape (n,) or (n, 1). Values are scaled by
    ``scale`` before fitting so that the margin penalty ``C`` means the same for volts as for
    millivolts.
    """

    def __init__(self, C: float = 10.0, class_weight: str | None = "balanced", scale=1e-3):
        self.C = C
        self.class_weight = class_weight
        self.scale = scale

    def fit(self, X, y):
        X = np.asarray(X, dtype=float)
        if X.ndim == 1:
            X = X[:, None]
        X, y = check_X_y(X, y)
        if X.shape[1] != 1:
            raise ValueError(f"ThresholdSVM needs 1-D values, got {X.shape[1]} features")
        self.classes_ = np.unique(y)
        if len(self.classes_) != 2:
            raise ValueError("ThresholdSVM needs both noise (0) and event (1) samples")
        self.n_features_in_ = 1
        svm = SVC(kernel="linear", C=self.C, class_weight=self.class_weight)
        svm.fit(X / self.scale, y)
        w = float(svm.coef_[0, 0])
        b = float(svm.intercept_[0])
        if w <= 0:
            raise ValueError("events are not larger than noise: no threshold separates them")
        self.svm_ = svm
        self.threshold_ = -b / w * self.scale
        self.margin_ = 1.0 / abs(w) * self.scale
        return self

    def decision_function(self, X):
        check_is_fitted(self, "threshold_")
        X = np.asarray(X, dtype=float).reshape(-1)
        return X - self.threshold_

    def predict(self, X):
        return np.where(self.decision_function(X) > 0, self.classes_[1], self.classes_[0])


# -- event and noise extraction ---------------------------------------------------------------
@dataclass(frozen=True)
class CalibrationConfig:
    """The one-object learning: which pickups, which grips, how events are located (N m/rad, N,
    m/s, s).

    The four pickups run with fixed grips of ``kp_grid_nm_per_rad`` (ascending) until every cup
    is lifted. ``slipping_cup`` names the cup meant to slip (1/3 full of water); the others are
    meant to be held. Two rules, stated before any run:

    * the **calibration grip** is the strongest grip of the grid that lifts each other cup in
      every one of its pickups while the slipping cup slips out in every one of its own (ends
      ``not_lifted`` or ``slipped``: lost as it is lifted; a crushed or toppled cup does not
      count as slipped) (the paper's one configuration: it holds the empty cup, and the cup
      with water slips while it is lifted); its four pickups give the events and the noise;
    * the **fixed-force baseline's grip** is the least grip of the grid that lifts all four cups,
      times ``safety_factor`` (a margin over the least grip that held, as a person would add to
      the slip force: tens of percent; 1.5 here).
    """

    cups: tuple[str, ...] = (
        "paper_cup_empty",
        "paper_cup_empty",
        "paper_cup_water",
        "paper_cup_water",
    )
    slipping_cup: str = "paper_cup_water"
    kp_grid_nm_per_rad: tuple[float, ...] = tuple(round(0.02 * 1.25**k, 4) for k in range(22))
    safety_factor: float = 1.5
    seed: int = 0
    contact_force_n: float = 0.01  # the sensor's detection limit
    slip_speed_m_s: float = 0.01
    still_slip_m_s: float = 0.002
    event_window_s: float = 0.3
    window: ReferenceWindow = ReferenceWindow()
    svm_c: float = 10.0

    #: which events define each channel's threshold
    events_for = {
        "pressure": ("contact", "disengage"),
        "interface": ("contact", "disengage", "slip"),
    }

    def __post_init__(self) -> None:
        grid = self.kp_grid_nm_per_rad
        if not grid or any(k <= 0 for k in grid) or list(grid) != sorted(grid):
            raise ValueError(
                "CalibrationConfig.kp_grid_nm_per_rad: positive grips in ascending order"
            )
        held = [c for c in self.cups if c != self.slipping_cup]
        if self.slipping_cup not in self.cups or not held:
            raise ValueError(
                f"CalibrationConfig.slipping_cup {self.slipping_cup!r} must be one of the cups "
                f"{list(self.cups)}, beside at least one cup meant to be held"
            )
        if self.safety_factor < 1.0:
            raise ValueError("CalibrationConfig.safety_factor must be >= 1")


def reference_changes(trace: pd.DataFrame, window: ReferenceWindow | None = None) -> pd.DataFrame:
    """Add ``d_pressure_v`` and ``d_interface_v``: each sample minus the mean of the samples
    0.4 s to 0.2 s before it (NaN until the window has filled), per finger and attempt."""
    w = window or ReferenceWindow()
    near, far = w.lags
    out = trace.copy()
    for ch in ("pressure_v", "interface_v"):
        g = out.groupby(["finger", "try"], sort=False)[ch]
        ref = g.transform(lambda x: x.rolling(far - near + 1).mean().shift(near))
        out[f"d_{ch}"] = out[ch] - ref
    return out


def extract_samples(trace: pd.DataFrame, config: CalibrationConfig | None = None) -> pd.DataFrame:
    """One row per sample: channel, kind (contact / disengage / slip / noise), |change| (V)."""
    c = config or CalibrationConfig()
    tr = reference_changes(trace, c.window)
    n_win = max(1, round(c.event_window_s / c.window.sample_period_s))
    rows = []
    for (finger, attempt), g in tr.groupby(["finger", "try"], sort=False):
        g = g.reset_index(drop=True)
        touching = (g.normal_force_n >= c.contact_force_n).to_numpy()
        slipping = (g.slip_speed_m_s >= c.slip_speed_m_s).to_numpy() & touching
        onsets = {
            "contact": np.flatnonzero(touching[1:] & ~touching[:-1]) + 1,
            "disengage": np.flatnonzero(~touching[1:] & touching[:-1]) + 1,
            "slip": np.flatnonzero(slipping[1:] & ~slipping[:-1]) + 1,
        }
        for kind, idx in onsets.items():
            for k in idx:
                seg = g.iloc[k : k + n_win]
                for ch in ("pressure", "interface"):
                    d = seg[f"d_{ch}_v"].abs().dropna()
                    if len(d):
                        rows.append((ch, kind, finger, attempt, float(g.t_s[k]), float(d.max())))
        # maintain: no contact anywhere in the reference span, or a still, steady hold
        span = c.window.lags[1] + 1
        quiet_air = pd.Series(~touching).rolling(span).min().fillna(0).astype(bool).to_numpy()
        steady = pd.Series((g.slip_speed_m_s < c.still_slip_m_s).to_numpy() & touching)
        still = (g.phase == "hold").to_numpy() & (
            steady.rolling(span).min().fillna(0).astype(bool).to_numpy()
        )
        for k in np.flatnonzero(quiet_air | still):
            for ch in ("pressure", "interface"):
                v = g[f"d_{ch}_v"].iloc[k]
                if np.isfinite(v):
                    rows.append((ch, "noise", finger, attempt, float(g.t_s[k]), abs(float(v))))
    cols = ["channel", "kind", "finger", "try", "t_s", "change_v"]
    return pd.DataFrame(rows, columns=cols)


@dataclass
class CalibrationResult:
    thresholds: Thresholds
    samples: pd.DataFrame
    no_contact_sigma_v: dict[str, float]
    above_3_sigma: dict[str, bool]
    time_to_threshold_s: dict[str, float]  # 90th percentile over contact onsets, per channel
    models: dict[str, ThresholdSVM] = field(default_factory=dict)
    config: CalibrationConfig = field(default_factory=CalibrationConfig)
    pickups: list[dict] = field(default_factory=list)  # the calibration grip's four pickups
    calibration_kp_nm_per_rad: float = 0.0
    lifts_all_kp_nm_per_rad: float = 0.0  # the least grip of the grid that lifted all four
    sweep: list[dict] = field(default_factory=list)  # every grip tried: which cups it lifted

    @property
    def fixed_grip_kp_nm_per_rad(self) -> float:
        return round(self.lifts_all_kp_nm_per_rad * self.config.safety_factor, 4)

    def to_json(self) -> dict:
        counts = self.samples.groupby(["channel", "kind"]).size()
        return {
            "version": THRESHOLDS_VERSION,
            "pressure_threshold_v": self.thresholds.pressure_v,
            "interface_threshold_v": self.thresholds.interface_v,
            "no_contact_sigma_v": {k: round(v, 7) for k, v in self.no_contact_sigma_v.items()},
            "above_3_sigma": self.above_3_sigma,
            "p90_time_to_threshold_after_contact_s": self.time_to_threshold_s,
            "samples": {f"{a}/{b}": int(n) for (a, b), n in counts.items()},
            "procedure": {
                "cups": list(self.config.cups),
                "calibration_kp_nm_per_rad": self.calibration_kp_nm_per_rad,
                "slipping_cup": self.config.slipping_cup,
                "calibration_grip_rule": "the strongest grip of the grid that lifts the other "
                "cups in every pickup while the slipping cup slips out (not lifted, or slipped "
                "while lifted; not crushed) in every one of its own",
                "seed": self.config.seed,
                "svm": f"linear kernel, C={self.config.svm_c}, balanced classes",
            },
            "fixed_grip": {
                "kp_nm_per_rad": self.fixed_grip_kp_nm_per_rad,
                "rule": f"{self.config.safety_factor:g} x the least grip of the grid that lifts "
                "all four calibration cups",
                "least_grip_lifting_all_kp_nm_per_rad": self.lifts_all_kp_nm_per_rad,
                "safety_factor": self.config.safety_factor,
            },
            "pickups": self.pickups,
            "grip_sweep": self.sweep,
            "regenerate": "hinst calibrate",
        }


def fit_thresholds(samples: pd.DataFrame, config: CalibrationConfig | None = None):
    """The per-channel SVMs on event vs noise samples; returns (Thresholds, models)."""
    c = config or CalibrationConfig()
    models = {}
    for ch in ("pressure", "interface"):
        s = samples[samples.channel == ch]
        is_event = s.kind.isin(c.events_for[ch])
        keep = is_event | (s.kind == "noise")
        models[ch] = ThresholdSVM(C=c.svm_c).fit(s.change_v[keep], is_event[keep].astype(int))
    thr = Thresholds(models["pressure"].threshold_, models["interface"].threshold_)
    return thr, models


def no_contact_sigma(traces: list[pd.DataFrame], c: CalibrationConfig) -> dict[str, float]:
    """Per channel: the standard deviation of the signals while no finger touches (approach)."""
    out = {}
    for ch in ("pressure", "interface"):
        vals = []
        for tr in traces:
            air = tr[(tr.phase == "approach") & (tr.normal_force_n < c.contact_force_n)]
            for _, g in air.groupby("finger"):
                vals.append(g[f"{ch}_v"].to_numpy() - g[f"{ch}_v"].mean())
        out[ch] = float(np.std(np.concatenate(vals)))
    return out


def time_to_threshold(traces, thr: Thresholds, c: CalibrationConfig) -> dict[str, float]:
    """Per channel: 90th percentile of the delay from contact onset to the change crossing the
    threshold."""
    out = {}
    for ch, t in (("pressure", thr.pressure_v), ("interface", thr.interface_v)):
        delays = []
        for tr in traces:
            d = reference_changes(tr, c.window)
            for _, g in d.groupby("finger"):
                g = g.reset_index(drop=True)
                touching = (g.normal_force_n >= c.contact_force_n).to_numpy()
                for k in np.flatnonzero(touching[1:] & ~touching[:-1]) + 1:
                    above = np.flatnonzero(g[f"d_{ch}_v"].to_numpy()[k:] > t)
                    if len(above):
                        delays.append(above[0] * c.window.sample_period_s)
        out[ch] = float(np.percentile(delays, 90)) if delays else float("nan")
    return out


def save_thresholds(result: CalibrationResult, path: str | Path | None = None) -> Path:
    """Write the thresholds file atomically (:func:`hinst.atomic.write_atomic`)."""
    path = Path(path) if path is not None else paths.THRESHOLDS
    return write_atomic(path, json.dumps(result.to_json(), indent=2) + "\n")


__all__ = [
    "CalibrationConfig",
    "CalibrationResult",
    "ThresholdFileError",
    "ThresholdSVM",
    "extract_samples",
    "fit_thresholds",
    "load_calibration_grip",
    "load_fixed_grip",
    "load_thresholds",
    "no_contact_sigma",
    "reference_changes",
    "save_thresholds",
    "time_to_threshold",
]
