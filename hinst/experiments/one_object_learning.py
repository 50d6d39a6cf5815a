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
    load_calibration_grip,
    load_fixed_grip,
    load_thresholds,
    no_contact_sigma,
    time_to_threshold,
)
from hinst.controllers import make_controller
from hinst.experiments.pickup import PickupResult, run_pickup
from hinst.experiments.signals import CUP_PINCH
from hinst.objects import load_catalog


class CalibrationError(RuntimeError):
    """No grip of the grid satisfied a rule; the message says which."""


#: how the slipping cup may end for it to count as slipped out: lost as it is lifted
SLIPPED_OUT = ("not_lifted", "slipped")


def _pickups(kp: float, c: CalibrationConfig, cat) -> list[tuple[PickupResult, pd.DataFrame]]:
    return [
        run_pickup(cat[name], make_controller(f"fixed:{kp!r}"), c.seed + k, CUP_PINCH, trace=True)
        for k, name in enumerate(c.cups)
    ]


def is_calibration_grip(results: list[PickupResult], config: CalibrationConfig) -> bool:
    """The calibration grip's rule on one grip's pickups (``results`` in the order of
    ``config.cups``): every other cup lifted, the slipping cup slipped out in every pickup
    (:data:`SLIPPED_OUT`: a crushed or toppled cup did not slip)."""
    cups = config.cups
    held = [r.success for r, n in zip(results, cups, strict=True) if n != config.slipping_cup]
    slipped = [
        r.failure in SLIPPED_OUT
        for r, n in zip(results, cups, strict=True)
        if n == config.slipping_cup
    ]
    return all(held) and all(slipped)


def calibrate(config: CalibrationConfig | None = None, progress=None) -> CalibrationResult:
    """Sweep the fixed grips over the four cup pickups, apply the two grip rules and fit the
    thresholds on the calibration grip's pickups. ``progress(kp, lifted)`` is told each grip."""
    c = config or CalibrationConfig()
    cat = load_catalog()
    sweep: list[dict] = []
    runs_at: dict[float, list] = {}
    calibration_kp = lifts_all_kp = None
    for kp in c.kp_grid_nm_per_rad:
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
        if is_calibration_grip([r for r, _ in runs], c):
            calibration_kp = kp  # the strongest such grip so far
        if all(lifted):
            lifts_all_kp = kp
            break
    if calibration_kp is None or lifts_all_kp is None:
        raise CalibrationError(
            f"no grip of the grid (up to {c.kp_grid_nm_per_rad[-1]:g} N m/rad) lifted "
            + (
                f"the other cups in every pickup while {c.slipping_cup} slipped out in each"
                if calibration_kp is None
                else "all four cups"
            )
            + "; widen CalibrationConfig.kp_grid_nm_per_rad"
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


class StaleCalibrationError(CalibrationError):
    """``data/thresholds.json`` is not what the calibration gives with the code as it is."""


def check_stored(result: CalibrationResult, path=None, tolerance_v: float = 5e-5) -> str:
    """Check that the stored thresholds file (default ``data/thresholds.json``, which every
    controller loads) holds what ``result``, a fresh calibration, gives: both thresholds within
    ``tolerance_v`` (float noise, far under the millivolts a change of the pickups moves them),
    the calibration grip and the fixed baseline's grip equal. Returns a line saying so; raises
    :class:`StaleCalibrationError` naming every value that differs."""
    stored_thr = load_thresholds(path)
    got, want = result.thresholds, stored_thr
    pairs = [
        ("Uthresh1 (pressure)", 1000 * want.pressure_v, 1000 * got.pressure_v, "mV"),
        ("Uthresh2 (interface)", 1000 * want.interface_v, 1000 * got.interface_v, "mV"),
    ]
    bad = [
        f"{name}: stored {a:.3f} {unit}, this calibration {b:.3f} {unit}"
        for name, a, b, unit in pairs
        if abs(a - b) > 1000 * tolerance_v
    ]
    grips = [
        ("calibration grip", load_calibration_grip(path), result.calibration_kp_nm_per_rad),
        ("fixed baseline's grip", load_fixed_grip(path), result.fixed_grip_kp_nm_per_rad),
    ]
    bad += [
        f"{name}: stored {a:g} N m/rad, this calibration {b:g} N m/rad"
        for name, a, b in grips
        if abs(a - b) > 1e-9
    ]
    where = path or "data/thresholds.json"
    if bad:
        raise StaleCalibrationError(
            f"{where} is stale: " + "; ".join(bad) + ". Every controller loads that file: run "
            "`hinst calibrate` to rewrite it, then the full reproduction (`make figures`)."
        )
    return (
        f"{where} holds what this calibration gives: Uthresh1 {pairs[0][1]:.2f} mV, Uthresh2 "
        f"{pairs[1][1]:.2f} mV, calibration grip {grips[0][1]:g} N m/rad, fixed baseline's grip "
        f"{grips[1][1]:g} N m/rad"
    )
