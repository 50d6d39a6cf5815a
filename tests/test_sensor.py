"""The tactile sensor model honours the paper's measured facts (SPEC section 2)."""

from __future__ import annotations

import numpy as np
import pytest

from hinst.sensor import FingerContact, SensorConfig, TactileSensor

QUIET = SensorConfig(noise_pressure_v=0.0, noise_interface_v=0.0, spike_probability=0.0)


def run(sensor: TactileSensor, force_n, slip=0.0, n=50, finger=0):
    out = []
    for _ in range(n):
        contacts = [FingerContact() for _ in range(4)]
        contacts[finger] = FingerContact(force_n, slip)
        out.append(sensor.read(contacts))
    p = np.array([o[0][finger] for o in out])
    i = np.array([o[1][finger] for o in out])
    return p, i


def rise_time_s(signal: np.ndarray, dt: float) -> float:
    lo, hi = signal[0], signal[-1]
    s = (signal - lo) / (hi - lo)
    return (np.argmax(s >= 0.9) - np.argmax(s >= 0.1)) * dt


def test_below_detection_limit_no_response_above_it_a_clear_one():
    s = TactileSensor(QUIET)
    p, _ = run(s, 0.009)
    assert np.allclose(p, QUIET.pressure_baseline_v)
    s = TactileSensor(SensorConfig())
    p, _ = run(s, 0.012, n=100)
    noise = SensorConfig().noise_pressure_v
    # 0.01 N is resolvable: the settled change exceeds 3 sigma of the noise
    assert p[-30:].mean() - SensorConfig().pressure_baseline_v > 3 * noise


def test_pressure_response_time_is_80_ms_and_interface_rise_about_0_2_s():
    dt = 0.001
    cfg = SensorConfig(
        noise_pressure_v=0.0, noise_interface_v=0.0, spike_probability=0.0, sample_period_s=dt
    )
    p, i = run(TactileSensor(cfg), 2.0, n=2000)
    assert rise_time_s(p, dt) == pytest.approx(0.080, abs=0.004)
    assert rise_time_s(i, dt) == pytest.approx(0.200, abs=0.01)


def test_contact_both_rise_disengage_both_fall_to_baseline():
    s = TactileSensor(QUIET)
    p_on, i_on = run(s, 3.0)
    assert p_on[-1] > QUIET.pressure_baseline_v + 0.1
    assert i_on[-1] > QUIET.interface_baseline_v + 0.1
    p_off, i_off = run(s, 0.0)
    assert p_off[-1] == pytest.approx(QUIET.pressure_baseline_v, abs=1e-3)
    assert i_off[-1] == pytest.approx(QUIET.interface_baseline_v, abs=1e-3)


def test_slip_raises_interface_sharply_pressure_unchanged():
    s = TactileSensor(QUIET)
    p0, i0 = run(s, 3.0)
    p1, i1 = run(s, 3.0, slip=0.03, n=10)
    assert i1.max() - i0[-1] > 0.2
    assert abs(p1[-1] - p0[-1]) < 1e-6


def test_spikes_in_rising_phase_only():
    s = TactileSensor(SensorConfig(noise_pressure_v=0.0, noise_interface_v=0.0), seed=3)
    p, i = run(s, 3.0, n=100)
    d = np.diff(i)
    assert (d[:15] < 0).any()  # a spike comes and goes while rising
    assert np.allclose(d[60:], 0.0, atol=1e-4)  # settled: no spikes


def test_noise_is_seeded_and_far_below_event_changes():
    a = run(TactileSensor(seed=5), 0.0)[0]
    b = run(TactileSensor(seed=5), 0.0)[0]
    c = run(TactileSensor(seed=6), 0.0)[0]
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert a.std() < 0.01 * SensorConfig().pressure_span_v


def test_dead_finger_stays_at_baseline_and_dropout_holds_output():
    s = TactileSensor(SensorConfig(dead_fingers=(0,), noise_pressure_v=0.0))
    p, _ = run(s, 5.0)
    assert np.allclose(p, SensorConfig().pressure_baseline_v)
    cfg = SensorConfig(dropouts_s=((0.2, 0.4),), noise_pressure_v=0.0, noise_interface_v=0.0)
    p, _ = run(TactileSensor(cfg), 5.0, n=40)
    held = p[10:20]
    assert np.all(held == held[0])
    with pytest.raises(ValueError, match="dead_fingers"):
        SensorConfig(dead_fingers=(7,))
