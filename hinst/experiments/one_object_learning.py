"""One-object learning, run in the simulator: the paper-cup pickups, the grip rules and the
threshold fit (paper "Grasping Experiment", Fig. S5). The procedure's pure parts (event
extraction, the SVM, the thresholds file) are in :mod:`hinst.calibration`; ``hinst calibrate``
calls :func:`calibrate`.

The four pickups (two of the empty cup, two of the cup 1/3 full of water, seeds ``seed`` to
``seed + 3``) run with each fixed grip of the config's grid, in ascending order, until every cup
has been lifted, in the precision pinch of the typical signals (:data:`hinst.experiments.signals.
CUP_PINCH`). The calibration grip and the fixed-force baseline's grip follow from that sweep
by the rules of :class:`hinst.calibration.CalibrationConfig`; the calibration grip's four traces
give the thresholds.
"""

from __future__ import annotations

import pandas as pd

from hinst.calibration import (
    CalibrationConfig,
    CalibrationResult,
    extract_samples,
    fit_thresholds,
    no_contact_sigma,
    time_to_threshold,
)
from hinst.controllers import make_controller
from hinst.experiments.pickup import PickupResult, run_pickup
from hinst.experiments.signals import CUP_PINCH
from hinst.objects import load_catalog


class CalibrationError(RuntimeError):
    """No grip of the grid satisfied a rule; the message says which."""


def _pickups(kp: float, c: CalibrationConfig, cat) -> list[tuple[PickupResult, pd.DataFrame]]:
    return [
        run_pickup(cat[name], make_controller(f"fixed:{kp!r}"), c.seed + k, CUP_PINCH, trace=True)
        for k, name in enumerate(c.cups)
    ]


def calibrate(config: CalibrationConfig | None = None, progress=None) -> CalibrationResult:
    """Sweep the fixed grips over the four cup pickups, apply the two grip rules and fit the
    thresholds on the calibration grip's pickups. ``progress(kp, lifted)`` is told each grip."""
    c = config or CalibrationConfig()
    cat = load_catalog()
    sweep: list[dict] = []
    runs_at: dict[float, list] = {}
    calibration_kp = lifts_all_kp = None
    for kp in c.kp_grid:
        runs = _pickups(kp, c, cat)
        runs_at[kp] = runs
        lifted = [r.success for r, _ in runs]
        sweep.append(
            {
                "kp_nm_per_rad": kp,
                "lifted": lifted,
                "failures": [r.failure for r, _ in runs],
            }
        )
        if progress is not None:
            progress(kp, lifted)
        empty = [ok for ok, name in zip(lifted, c.cups, strict=True) if name.endswith("empty")]
        water = [ok for ok, name in zip(lifted, c.cups, strict=True) if name.endswith("water")]
        if all(empty) and not any(water):
            calibration_kp = kp  # the strongest such grip so far
        if all(lifted):
            lifts_all_kp = kp
            break
    if calibration_kp is None or lifts_all_kp is None:
        raise CalibrationError(
            f"no grip of the grid (up to {c.kp_grid[-1]:g} N m/rad) lifted "
            + (
                "the empty cup in both pickups while the cup with water slipped in both"
                if calibration_kp is None
                else "all four cups"
            )
            + "; widen CalibrationConfig.kp_grid"
        )
    runs = runs_at[calibration_kp]
    traces = [trace for _, trace in runs]
    pickups, parts = [], []
    for k, (name, (result, trace)) in enumerate(zip(c.cups, runs, strict=True)):
        pickups.append(
            {
                "object": name,
                "seed": c.seed + k,
                "success": result.success,
                "failure": result.failure,
                "lift_m": result.tries[-1].lift_m,
            }
        )
        s = extract_samples(trace, c)
        s["pickup"] = k
        parts.append(s)
    samples = pd.concat(parts, ignore_index=True)
    thr, models = fit_thresholds(samples, c)
    sigma = no_contact_sigma(traces, c)
    above = {
        "pressure": bool(thr.pressure_v > 3 * sigma["pressure"]),
        "interface": bool(thr.interface_v > 3 * sigma["interface"]),
    }
    return CalibrationResult(
        thresholds=thr,
        samples=samples,
        no_contact_sigma_v=sigma,
        above_3_sigma=above,
        time_to_threshold_s=time_to_threshold(traces, thr, c),
        models=models,
        config=c,
        pickups=pickups,
        calibration_kp_nm_per_rad=calibration_kp,
        lifts_all_kp_nm_per_rad=lifts_all_kp,
        sweep=sweep,
    )
