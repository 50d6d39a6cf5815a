"""The contact-change cognition: the paper's nine cases, the vote, and the reference window."""

from __future__ import annotations

import numpy as np
import pytest

from hinst.cognition import (
    ChangeDetector,
    ReferenceWindow,
    Thresholds,
    channel_change,
    classify_change,
    vote,
)

UP, FLAT, DOWN = 1, 0, -1
POS, KEEP, NEG = 1, 0, -1

# (interface, pressure) -> contact change, exactly SPEC section 3 / paper Fig. 3C
NINE_CASES = [
    (UP, UP, POS),  # making contact
    (FLAT, UP, POS),  # pressing harder on a stable contact
    (DOWN, DOWN, NEG),  # disengaging
    (UP, FLAT, NEG),  # slipping
    (FLAT, DOWN, NEG),  # pressure easing, separation coming
    (DOWN, FLAT, NEG),  # slipping onto a poorer region
    (UP, DOWN, NEG),  # slipping and disengaging at once
    (FLAT, FLAT, KEEP),  # stable contact, or no contact
    (DOWN, UP, KEEP),  # physically implausible
]


@pytest.mark.parametrize(("interface", "pressure", "expected"), NINE_CASES)
def test_nine_cases(interface, pressure, expected):
    assert classify_change(interface, pressure) == expected


def test_nine_cases_vectorised_and_int_dtypes():
    i = np.array([c[0] for c in NINE_CASES], dtype=np.int8)
    p = np.array([c[1] for c in NINE_CASES], dtype=np.int64)
    assert classify_change(i, p).tolist() == [c[2] for c in NINE_CASES]
    grid = classify_change(i.reshape(3, 3), p.reshape(3, 3))
    assert grid.shape == (3, 3)


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ([POS, POS, NEG, KEEP], POS),
        ([NEG, NEG, POS, KEEP], NEG),
        ([POS, NEG, KEEP, KEEP], KEEP),  # tie
        ([POS, POS, NEG, NEG], KEEP),  # tie
        ([KEEP, KEEP, KEEP, KEEP], KEEP),
        ([POS, KEEP, KEEP, KEEP], POS),  # one finger in contact decides
        ([NEG, KEEP, KEEP, KEEP], NEG),
    ],
)
def test_vote(changes, expected):
    assert vote(changes) == expected
    assert vote(np.array(changes)) == expected


def test_vote_over_last_axis():
    batch = np.array([[1, 1, -1, 0], [1, -1, 0, 0], [-1, -1, -1, 1]])
    assert vote(batch).tolist() == [1, 0, -1]


@pytest.mark.parametrize("bad", [2, -2, 5])
def test_out_of_range_codes_raise(bad):
    with pytest.raises(ValueError, match="-1, 0 or \\+1"):
        classify_change(bad, 0)
    with pytest.raises(ValueError, match="-1, 0 or \\+1"):
        classify_change(np.array([0, bad]), np.array([0, 0]))
    with pytest.raises(ValueError):
        vote(np.array([0, bad, 0, 0]))


def test_float_codes_are_rejected():
    with pytest.raises(ValueError, match="integers"):
        classify_change(np.array([0.5]), np.array([0]))


def test_channel_change_against_threshold():
    assert channel_change(np.array([0.02, -0.02, 0.005]), 0.01).tolist() == [1, -1, 0]


def test_reference_window_is_0_4_to_0_2_s_before_now():
    assert ReferenceWindow().lags == (10, 20)


def feed(det: ChangeDetector, p_series, i_series):
    out = None
    for p, i in zip(p_series, i_series, strict=True):
        out = det.update([p] * 4, [i] * 4)
    return out


def test_detector_flat_until_window_fills_then_sees_steps():
    det = ChangeDetector(Thresholds(0.01, 0.01))
    # 20 samples of baseline: still filling -> all flat
    out = feed(det, [1.0] * 20, [0.6] * 20)
    assert out[3] == 0
    # a step up on both channels (contact) -> positive on every finger, vote positive
    _, _, changes, v = feed(det, [1.0, 1.1], [0.6, 0.8])
    assert changes == [POS] * 4 and v == POS
    # interface up, pressure unchanged (slip) -> negative
    det2 = ChangeDetector(Thresholds(0.01, 0.01))
    feed(det2, [1.1] * 25, [0.8] * 25)
    _, _, changes, v = feed(det2, [1.1], [1.0])
    assert changes == [NEG] * 4 and v == NEG


def test_detector_matches_offline_reference():
    rng = np.random.default_rng(0)
    p = 1 + np.cumsum(rng.normal(0, 0.003, 200))
    i = 0.6 + np.cumsum(rng.normal(0, 0.003, 200))
    det = ChangeDetector(Thresholds(0.005, 0.005))
    for k in range(200):
        dp, di, _, _ = det.update([p[k]] * 4, [i[k]] * 4)
        if k >= 20:
            ref_p = p[k - 20 : k - 9].mean()
            expected = int(np.sign(p[k] - ref_p)) if abs(p[k] - ref_p) > 0.005 else 0
            assert dp[0] == expected
