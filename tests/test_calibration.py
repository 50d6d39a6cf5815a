"""One-object learning: the SVM threshold estimator and the calibration procedure."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from sklearn.base import clone

from hinst.calibration import (
    CalibrationConfig,
    ThresholdSVM,
    extract_samples,
    fit_thresholds,
    load_calibration_grip,
    load_fixed_grip,
    load_thresholds,
    save_thresholds,
)
from hinst.experiments.one_object_learning import calibrate


def synthetic(threshold: float, rng, n_noise=800, n_events=40):
    """Noise below ``threshold - gap`` and events above ``threshold + gap``: the max-margin
    threshold is ``threshold``."""
    gap = 0.2 * threshold
    noise = rng.uniform(0, threshold - gap, n_noise)
    noise[0] = threshold - gap  # the closest noise sample
    events = rng.uniform(threshold + gap, 5 * threshold, n_events)
    events[0] = threshold + gap  # the closest event
    X = np.r_[noise, events]
    y = np.r_[np.zeros(n_noise, int), np.ones(n_events, int)]
    return X, y


@pytest.mark.parametrize("threshold", [0.002, 0.02, 0.2])
def test_svm_recovers_a_known_threshold(threshold):
    X, y = synthetic(threshold, np.random.default_rng(0))
    m = ThresholdSVM(C=1000.0).fit(X, y)
    assert m.threshold_ == pytest.approx(threshold, rel=0.02)
    assert m.score(X, y) == 1.0
    assert m.margin_ == pytest.approx(0.2 * threshold, rel=0.05)


def test_estimator_contract():
    X, y = synthetic(0.01, np.random.default_rng(1))
    m = ThresholdSVM()
    assert m.fit(X, y) is m
    assert hasattr(m, "threshold_") and hasattr(m, "svm_") and hasattr(m, "classes_")
    c = clone(m)
    assert not hasattr(c, "threshold_") and c.get_params() == m.get_params()
    assert m.predict(np.array([0.0, 1.0])).tolist() == [0, 1]
    with pytest.raises(ValueError, match="both"):
        ThresholdSVM().fit(X[:10], np.zeros(10, int))


def synthetic_trace() -> pd.DataFrame:
    """One finger: 0.5 s in the air, contact (both channels step up), a slip, release."""
    dt = 0.02
    rows = []
    for k in range(200):
        t = k * dt
        f = 2.0 if 40 <= k < 160 else 0.0
        slip = 0.05 if 100 <= k < 105 else 0.0
        p = 1.0 + (0.1 if f else 0.0)
        i = 0.6 + (0.3 if f else 0.0) + (0.3 if slip else 0.0)
        phase = "approach" if k < 40 else ("hold" if k < 160 else "release")
        rows.append(
            dict(
                t_s=t,
                finger="index",
                phase=phase,
                normal_force_n=f,
                slip_speed_m_s=slip,
                pressure_v=p + 0.0003 * np.sin(k),
                interface_v=i + 0.0005 * np.cos(k),
                **{"try": 0},
            )
        )
    return pd.DataFrame(rows)


def test_event_and_noise_extraction_on_a_known_trace():
    s = extract_samples(synthetic_trace())
    kinds = s.groupby(["channel", "kind"]).size()
    assert kinds[("pressure", "contact")] == 1 and kinds[("pressure", "disengage")] == 1
    assert kinds[("interface", "slip")] == 1
    ev = s[(s.channel == "pressure") & (s.kind == "contact")].change_v.iloc[0]
    assert ev == pytest.approx(0.1, abs=0.002)
    noise = s[(s.kind == "noise") & (s.channel == "pressure")].change_v
    assert len(noise) > 50 and noise.max() < 0.002
    thr, _ = fit_thresholds(s)
    assert 0.002 < thr.pressure_v < 0.1 and 0.002 < thr.interface_v < 0.3


@pytest.mark.sim
@pytest.mark.slow  # the quick notebook 02 runs the same calibration and checks its values
def test_calibration_on_the_paper_cup(tmp_path):
    result = calibrate(CalibrationConfig())
    t = result.thresholds
    # the paper's check: both thresholds above 3 sigma of the no-contact noise
    assert result.above_3_sigma == {"pressure": True, "interface": True}
    assert t.pressure_v > 3 * result.no_contact_sigma_v["pressure"]
    # the stable criterion's basis: the change crosses the threshold within ~0.1 s of contact
    # (the paper; here 0.16 s at the 90th percentile, the README's row): at least within the
    # signal's rise time the reference window is built on (the paper: "the rise time was
    # ~0.2 s", so the reference is the mean 0.4-0.2 s before)
    assert result.time_to_threshold_s["pressure"] <= 0.2
    path = save_thresholds(result, tmp_path / "thresholds.json")
    assert load_thresholds(path) == t
    counts = result.samples.groupby("kind").size()
    assert {"contact", "disengage", "slip", "noise"} <= set(counts.index)
    # the two grip rules, from the sweep: the calibration grip lifts the empty cup and lets the
    # cup with water slip (both twice); the fixed grip is 1.5 x the least grip lifting all four
    by_kp = {row["kp_nm_per_rad"]: row["lifted"] for row in result.sweep}
    assert by_kp[result.calibration_kp_nm_per_rad] == [True, True, False, False]
    assert all(by_kp[result.lifts_all_kp_nm_per_rad])
    assert not any(all(v) for k, v in by_kp.items() if k < result.lifts_all_kp_nm_per_rad)
    assert result.fixed_grip_kp_nm_per_rad == pytest.approx(1.5 * result.lifts_all_kp_nm_per_rad)
    assert load_fixed_grip(path) == pytest.approx(result.fixed_grip_kp_nm_per_rad)
    assert load_calibration_grip(path) == result.calibration_kp_nm_per_rad
    assert [p["success"] for p in result.pickups] == [True, True, False, False]


def _ended(*failures):
    """Stand-ins for pickup results: success when the failure is None."""
    from types import SimpleNamespace

    return [SimpleNamespace(success=f is None, failure=f) for f in failures]


def test_the_calibration_grip_needs_the_cup_with_water_to_slip_not_to_break():
    """The rule (paper: the cup with water slips while it is lifted): a crushed or toppled cup
    with water does not count as slipped out; not lifted or slipped does; and the empty cup
    must be held in both its pickups."""
    from hinst.experiments.one_object_learning import is_calibration_grip

    c = CalibrationConfig()  # empty, empty, water, water
    assert is_calibration_grip(_ended(None, None, "not_lifted", "slipped"), c)
    assert not is_calibration_grip(_ended(None, None, "not_lifted", "crushed"), c)
    assert not is_calibration_grip(_ended(None, None, "toppled", "not_lifted"), c)
    assert not is_calibration_grip(_ended(None, None, None, "not_lifted"), c)
    assert not is_calibration_grip(_ended("slipped", None, "not_lifted", "not_lifted"), c)


def test_the_slipping_cup_must_be_one_of_the_cups_beside_a_held_one():
    with pytest.raises(ValueError, match="slipping_cup 'mug' must be one of the cups"):
        CalibrationConfig(slipping_cup="mug")
    with pytest.raises(ValueError, match="beside at least one cup meant to be held"):
        CalibrationConfig(cups=("paper_cup_water",) * 2)
    with pytest.raises(ValueError, match="kp_grid_nm_per_rad: positive grips in ascending"):
        CalibrationConfig(kp_grid_nm_per_rad=(0.1, 0.05))


def _stored(tmp_path, pressure_v, interface_v, calibration_kp, fixed_kp):
    import json

    from hinst.calibration import THRESHOLDS_VERSION

    path = tmp_path / "thresholds.json"
    path.write_text(
        json.dumps(
            {
                "version": THRESHOLDS_VERSION,
                "pressure_threshold_v": pressure_v,
                "interface_threshold_v": interface_v,
                "procedure": {"calibration_kp_nm_per_rad": calibration_kp},
                "fixed_grip": {"kp_nm_per_rad": fixed_kp},
            }
        )
    )
    return path


def test_a_stale_thresholds_file_is_named_with_every_value_that_differs(tmp_path):
    """Notebook 02's check: the stored file must hold what the calibration gives now."""
    from types import SimpleNamespace

    from hinst.cognition import Thresholds
    from hinst.experiments.one_object_learning import StaleCalibrationError, check_stored

    result = SimpleNamespace(
        thresholds=Thresholds(0.0141, 0.1143),
        calibration_kp_nm_per_rad=0.061,
        fixed_grip_kp_nm_per_rad=0.1431,
    )
    same = _stored(tmp_path, 0.01412, 0.11428, 0.061, 0.1431)  # float noise under 0.05 mV
    assert "holds what this calibration gives" in check_stored(result, same)
    stale = _stored(tmp_path, 0.0166, 0.1143, 0.0763, 0.1431)
    with pytest.raises(StaleCalibrationError) as e:
        check_stored(result, stale)
    msg = str(e.value)
    assert "Uthresh1 (pressure): stored 16.600 mV, this calibration 14.100 mV" in msg
    assert "calibration grip: stored 0.0763 N m/rad, this calibration 0.061 N m/rad" in msg
    assert "Uthresh2" not in msg and "fixed baseline" not in msg
    assert "hinst calibrate" in msg
