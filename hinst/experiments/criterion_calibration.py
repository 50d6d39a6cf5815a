"""Calibrating the pressure/angle criterion on recorded tongs runs (paper Fig. S6: "the VT
method was employed to conduct experiments ... plotting pressure-angle curves")."""

from __future__ import annotations

import pandas as pd

from hinst.experiments.tongs import TongsTaskConfig, run_tongs
from hinst.objects import ObjectSpec
from hinst.tool_policies import ScriptedToolConfig, ScriptedToolPolicy
from hinst.tooluse import CriterionConfig, CriterionFit, fit_criterion

#: the VT runs the criterion is calibrated on (paper: "the VT method was employed to conduct
#: experiments ... plotting pressure-angle curves"): the scripted follower with the grip
#: ramped geometrically over 1.7 s when squeezing and releasing, about the VHT's own pace
CALIBRATION_POLICY = ScriptedToolConfig(
    squeeze_ramp_s=1.7,
    release_ramp_s=1.7,
    squeeze_time_s=2.0,
    release_time_s=2.0,
    geometric_kp=True,
)


def record_calibration_runs(
    seeds: tuple[int, ...] = (0, 1, 2),
    spec: ObjectSpec | None = None,
    config: TongsTaskConfig | None = None,
) -> list[pd.DataFrame]:
    """Per-tick traces of VT runs of the tongs task (:data:`CALIBRATION_POLICY`)."""
    runs = []
    for seed in seeds:
        _, trace = run_tongs(ScriptedToolPolicy(CALIBRATION_POLICY), spec, seed, config)
        runs.append(trace)
    return runs


def calibrate_criterion(
    seeds: tuple[int, ...] = (0, 1, 2),
    spec: ObjectSpec | None = None,
    criterion: CriterionConfig | None = None,
) -> CriterionFit:
    """Fit the pressure/angle criterion's thresholds on recorded VT runs (linear SVM).

    With the defaults (three lemon runs, seeds 0-2) this gives the defaults of
    :class:`hinst.tooluse.CriterionConfig`.
    """
    return fit_criterion(record_calibration_runs(seeds, spec), criterion)


class StaleCriterionError(RuntimeError):
    """:class:`hinst.tooluse.CriterionConfig`'s default thresholds are not the fit of now."""


def check_defaults(fit: CriterionFit, quick: bool, tolerance_v_per_rad: float = 0.01) -> str:
    """Check that :class:`CriterionConfig`'s defaults, which every tongs run uses, are ``fit``
    (the full fit on the three recorded runs) to two decimals; raises
    :class:`StaleCriterionError` naming both. A quick fit (one run) is not checked: it is not
    the fit the defaults come from."""
    default = CriterionConfig()
    pairs = [
        ("contact inflection", default.rise_v_per_rad, fit.config.rise_v_per_rad),
        ("separation inflection", default.fall_v_per_rad, fit.config.fall_v_per_rad),
    ]
    if quick:
        return "quick run: the one-run fit is not the defaults' fit; not checked"
    bad = [
        f"{name}: default {a:g} V/rad, fitted now {b:.3f} V/rad"
        for name, a, b in pairs
        if abs(a - b) > tolerance_v_per_rad
    ]
    if bad:
        raise StaleCriterionError(
            "CriterionConfig's defaults (hinst/tooluse.py) are stale: " + "; ".join(bad) + ". "
            "Set them to the fit of calibrate_criterion() and run the full reproduction again."
        )
    return "CriterionConfig's defaults are the fit of now: " + ", ".join(
        f"{name} {a:g} V/rad (fitted {b:.3f})" for name, a, b in pairs
    )
