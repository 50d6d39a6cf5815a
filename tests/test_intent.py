"""Finger flexion, fuzzy posture classes and the streaming filters (SPEC 7), on synthetic
landmarks and on the real photos in data/hands."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hinst.paths import HANDS
from hinst.teaching.intent import (
    FINGER_CHAINS,
    HysteresisConfig,
    OneEuroConfig,
    OneEuroFilter,
    Posture,
    PostureClassifier,
    PostureConfig,
    PostureHysteresis,
    finger_flexion,
    hand_features,
    thumb_index_distance_m,
    trapezoid,
    triangle,
)
from hinst.teaching.tracking import HandObservation, track_image

IMAGES = HANDS / "images"
EXPECTED = {
    "asl_f110_fist.jpg": [Posture.FORCEFUL],
    "asl_f005_fist_thumb_beside.jpg": [Posture.FORCEFUL],
    "open_palm_webcam.jpg": [Posture.RELAXED],
    "open_two_hands.jpg": [Posture.RELAXED, Posture.RELAXED],
    "asl_f225_o_shape_pinch.jpg": [Posture.PICKING],
}


def _planar_hand(angles_rad: np.ndarray, bone_m: float = 0.03) -> np.ndarray:
    """21 landmarks: five fingers fanned out from the wrist, each bent in its own plane by the
    given (5, 3) joint angles."""
    pts = np.zeros((21, 3))
    for f, chain in enumerate(FINGER_CHAINS):
        fan = math.radians(-40 + 20 * f)
        direction, heading = np.array([math.sin(fan), math.cos(fan), 0.0]), 0.0
        pos = np.zeros(3)
        for j, idx in enumerate(chain[1:]):
            if j > 0:
                heading += angles_rad[f, j - 1]
            d = math.cos(heading) * direction + math.sin(heading) * np.array([0.0, 0.0, 1.0])
            pos = pos + bone_m * d
            pts[idx] = pos
    return pts


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def test_flexion_of_a_straight_and_a_bent_hand() -> None:
    assert np.allclose(finger_flexion(_planar_hand(np.zeros((5, 3)))), 0.0, atol=1e-7)
    angles = np.deg2rad(
        np.array([[10, 20, 30], [90, 100, 70], [45, 45, 45], [0, 90, 0], [5, 5, 5]])
    )
    np.testing.assert_allclose(finger_flexion(_planar_hand(angles)), angles.sum(axis=1), atol=1e-9)


def test_flexion_is_frame_and_scale_free_and_batches() -> None:
    rng = np.random.default_rng(3)
    pts = _planar_hand(np.deg2rad(rng.uniform(0, 90, (5, 3))))
    R = _random_rotation(rng)
    moved = 1.7 * pts @ R.T + np.array([0.3, -0.2, 0.5])
    np.testing.assert_allclose(finger_flexion(moved), finger_flexion(pts), atol=1e-9)
    batch = finger_flexion(np.stack([pts, moved]))
    assert batch.shape == (2, 5)
    assert thumb_index_distance_m(moved) == pytest.approx(1.7 * thumb_index_distance_m(pts))
    with pytest.raises(ValueError, match="21, 3"):
        finger_flexion(np.zeros((20, 3)))


def test_memberships() -> None:
    assert float(trapezoid(0.5, 0, 1, 2, 3)) == pytest.approx(0.5)
    assert float(trapezoid(1.5, 0, 1, 2, 3)) == 1.0
    assert float(trapezoid(2.75, 0, 1, 2, 3)) == pytest.approx(0.25)
    assert float(trapezoid(-5.0, -math.inf, -math.inf, 0, 1)) == 1.0
    assert float(trapezoid(9.0, 1, 2, math.inf, math.inf)) == 1.0
    assert float(triangle(1.0, 0, 1, 2)) == 1.0 and float(triangle(2.0, 0, 1, 2)) == 0.0
    with pytest.raises(ValueError):
        trapezoid(0.0, 1, 0, 2, 3)


def test_classifier_terms_cover_the_flexion_range() -> None:
    clf = PostureClassifier()
    for deg in range(0, 300, 5):
        for d in (0.01, 0.05, 0.1):
            pts = _planar_hand(np.full((5, 3), math.radians(deg / 3)))
            pts[8] = pts[4] + np.array([d, 0.0, 0.0])  # set the thumb-index distance
            feats = hand_features(pts)
            posture, degrees = clf.classify(pts)
            assert set(degrees) == set(Posture)
            assert max(degrees.values()) >= 0.5 - 1e-9, (deg, d, degrees)
            assert degrees[posture] == max(degrees.values())
            assert feats.thumb_index_m == pytest.approx(d)


def test_classifier_config_is_in_si_units() -> None:
    c = PostureConfig()
    assert 0 < c.extended_full_until_rad < c.extended_zero_from_rad < math.pi
    assert c.curled_start_rad < c.curled_full_from_rad < math.radians(280)
    assert 0.02 < c.near_full_until_m < c.near_zero_from_m < 0.1


@pytest.fixture(scope="module")
def photo_hands() -> dict[str, list[HandObservation]]:
    return {name: track_image(IMAGES / name) for name in [*EXPECTED, "asl_f150_index_point.jpg"]}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_posture_classes_on_photos(photo_hands, name: str) -> None:
    hands = sorted(photo_hands[name], key=lambda o: o.pixels[:, 0].mean())
    got = [PostureClassifier().classify(o.world_m)[0] for o in hands]
    assert got == EXPECTED[name]


def test_pinch_photo_aperture(photo_hands) -> None:
    (obs,) = photo_hands["asl_f225_o_shape_pinch.jpg"]
    assert thumb_index_distance_m(obs.world_m) == pytest.approx(0.038, abs=0.01)


def test_ambiguous_photo_still_gets_a_class(photo_hands) -> None:
    (obs,) = photo_hands["asl_f150_index_point.jpg"]
    posture, degrees = PostureClassifier().classify(obs.world_m)
    assert posture in Posture and 0.0 < degrees[posture] <= 1.0


def test_one_euro_filter_smooths_and_follows() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(300) / 30.0
    f = OneEuroFilter(OneEuroConfig(min_cutoff_hz=1.0, beta=20.0))
    still = np.array([f(ti, 0.2 + 0.003 * rng.normal(size=3)) for ti in t])
    assert still[30:].std() < 0.5 * 0.003  # noise on a still hand is halved
    f.reset()
    ramp = 0.3 * t  # moving at 0.3 m/s
    out = np.array([f(ti, np.array([xi])) for ti, xi in zip(t, ramp, strict=True)])[:, 0]
    assert np.abs(out[60:] - ramp[60:]).max() < 0.01  # adaptive cutoff: lag under 1 cm
    first = f(100.0, np.array([5.0]))  # long gap: restart at the new value
    assert first[0] == 5.0
    assert f(100.0, np.array([7.0]))[0] == 5.0  # repeated timestamp keeps the estimate


def test_hysteresis_ignores_short_flips() -> None:
    h = PostureHysteresis(HysteresisConfig(hold_frames=3))
    R, P, F = Posture.RELAXED, Posture.PICKING, Posture.FORCEFUL
    seq = [R, R, P, R, P, P, R, P, P, P, P, F, P, F, F, F]
    out = [h.update(p) for p in seq]
    assert out == [R, R, R, R, R, R, R, R, R, P, P, P, P, P, P, F]
    h.reset()
    assert h.update(F) == F
