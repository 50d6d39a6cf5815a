"""Human intent from hand landmarks (SPEC 7; paper: Visual Guidance and Self-Adaptation, Fig. 5).

The paper classifies the demonstrator's hand posture with fuzzy logic into relaxed, picking and
forceful grasping, after smoothing the tracked motion. This module is that stage, in pure numpy:

- ``finger_flexion``: per-finger flexion (radians) from the 21 MediaPipe hand-frame landmarks, as
  the sum of the angles between consecutive bone vectors along each finger (wrist->MCP, MCP->PIP,
  PIP->DIP, DIP->tip; for the thumb wrist->CMC, CMC->MCP, MCP->IP, IP->tip). The three angles of
  a long finger are its MCP, PIP and DIP flexion.
- ``thumb_index_distance_m``: distance between the thumb tip (4) and the index tip (8).
- ``PostureClassifier``: triangular/trapezoid memberships and min/max rules, defuzzified to the
  class of highest degree.
- ``OneEuroFilter``: the 1-euro adaptive low-pass filter for landmarks and poses.
- ``PostureHysteresis``: a new class must persist for N observed frames before the intent changes.

Landmark order (MediaPipe): 0 wrist; thumb 1-4 (CMC, MCP, IP, tip); index 5-8, middle 9-12,
ring 13-16, pinky 17-20 (MCP, PIP, DIP, tip).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

import numpy as np

FINGER_NAMES = ("thumb", "index", "middle", "ring", "pinky")
# Landmark chains from the wrist to each fingertip (MediaPipe order).
FINGER_CHAINS: tuple[tuple[int, ...], ...] = (
    (0, 1, 2, 3, 4),
    (0, 5, 6, 7, 8),
    (0, 9, 10, 11, 12),
    (0, 13, 14, 15, 16),
    (0, 17, 18, 19, 20),
)
THUMB_TIP, INDEX_TIP = 4, 8
N_LANDMARKS = 21


class Posture(Enum):
    """The demonstrator's intent, read from the hand posture (paper Fig. 5)."""

    RELAXED = "relaxed"
    PICKING = "picking"
    FORCEFUL = "forceful"


def _check_landmarks(world_m: np.ndarray) -> np.ndarray:
    pts = np.asarray(world_m, dtype=float)
    if pts.shape[-2:] != (N_LANDMARKS, 3):
        raise ValueError(f"expected (..., 21, 3) hand landmarks, got shape {pts.shape}")
    return pts


def finger_flexion(world_m: np.ndarray) -> np.ndarray:
    """Flexion of (thumb, index, middle, ring, pinky) in radians, shape (..., 5).

    Each value is the sum of the angles between consecutive bone vectors along the finger, so a
    straight finger in line with its metacarpal reads 0 and a tight fist about 4-4.9 rad (MCP
    ~90 deg + PIP ~110 deg + DIP ~80 deg). ``world_m`` is (..., 21, 3) hand-frame landmarks; the
    angles do not depend on the frame or the scale. See ``thumb_index_distance_m`` for the pinch
    aperture and ``hand_features`` for both at once.
    """
    pts = _check_landmarks(world_m)
    out = np.empty(pts.shape[:-2] + (len(FINGER_CHAINS),))
    for k, chain in enumerate(FINGER_CHAINS):
        bones = np.diff(pts[..., list(chain), :], axis=-2)
        norm = np.linalg.norm(bones, axis=-1, keepdims=True)
        unit = bones / np.maximum(norm, 1e-12)
        cos = np.clip(np.sum(unit[..., :-1, :] * unit[..., 1:, :], axis=-1), -1.0, 1.0)
        out[..., k] = np.arccos(cos).sum(axis=-1)
    return out


def thumb_index_distance_m(world_m: np.ndarray) -> np.ndarray | float:
    """Thumb tip to index tip distance (metres), shape (...) (a float for a single hand)."""
    pts = _check_landmarks(world_m)
    d = np.linalg.norm(pts[..., THUMB_TIP, :] - pts[..., INDEX_TIP, :], axis=-1)
    return float(d) if d.ndim == 0 else d


@dataclass(frozen=True)
class HandFeatures:
    """What the posture classifier looks at, for one hand."""

    flexion_rad: np.ndarray  # (5,) thumb, index, middle, ring, pinky
    mean_flexion_rad: float  # mean over the four long fingers (index..pinky)
    thumb_index_m: float


def hand_features(world_m: np.ndarray) -> HandFeatures:
    """Per-finger flexion, the mean flexion of the long fingers and the thumb-index distance."""
    pts = _check_landmarks(world_m)
    if pts.ndim != 2:
        raise ValueError("hand_features takes one hand, (21, 3)")
    flex = finger_flexion(pts)
    return HandFeatures(
        flexion_rad=flex,
        mean_flexion_rad=float(flex[1:].mean()),
        thumb_index_m=float(thumb_index_distance_m(pts)),
    )


# --------------------------------------------------------------------------- fuzzy memberships


def trapezoid(x: float | np.ndarray, a: float, b: float, c: float, d: float) -> np.ndarray:
    """Trapezoid membership: 0 below ``a``, rising to 1 at ``b``, 1 to ``c``, 0 again at ``d``.

    ``a``/``b`` may be ``-inf`` (a left shoulder) and ``c``/``d`` ``+inf`` (a right shoulder); a
    triangle is ``b == c``.
    """
    if not a <= b <= c <= d:
        raise ValueError(f"trapezoid breakpoints must be ordered, got {(a, b, c, d)}")
    x = np.asarray(x, dtype=float)
    with np.errstate(invalid="ignore", divide="ignore"):
        rise = np.where(x >= b, 1.0, (x - a) / (b - a)) if b > a else np.where(x >= b, 1.0, 0.0)
        fall = np.where(x <= c, 1.0, (d - x) / (d - c)) if d > c else np.where(x <= c, 1.0, 0.0)
    return np.clip(np.minimum(rise, fall), 0.0, 1.0)


def triangle(x: float | np.ndarray, a: float, b: float, c: float) -> np.ndarray:
    """Triangular membership with its peak at ``b``."""
    return trapezoid(x, a, b, b, c)


@dataclass(frozen=True)
class PostureConfig:
    """Membership breakpoints of the fuzzy posture classifier (radians and metres).

    Chosen from hand anatomy, not fitted to the test photos. A long finger's flexion here is MCP +
    PIP + DIP; their active ranges are about 90, 110 and 80 deg, so a tight fist is ~280 deg.
    The three flexion terms form a partition (they sum to 1 at every flexion), so some rule
    always fires with degree >= 0.5.

    - extended (fingers straight or loosely open, each joint under ~20 deg): full up to 60 deg,
      gone at 120 deg (joints averaging 40 deg no longer make an open hand).
    - partial (a precision/pinch grip holds each joint near half its range, e.g. MCP 50, PIP 60,
      DIP 40 deg = 150 deg): rises over 60-120 deg, full over 120-185 deg, gone at 215 deg.
    - curled (a power grasp or fist, joints at three quarters of their range or more, 215 deg
      of the ~280): rises over 185-215 deg.
    - near (thumb and index tips closing on a small object: an aperture up to ~4 cm, a pinch or
      an "O"): full up to 4 cm, gone at 7 cm (an adult hand opens its thumb-index web to
      ~8-10 cm; a relaxed open hand rests at about 6-9 cm). ``apart`` = 1 - ``near``.

    Rules (min = AND, max = OR): RELAXED = extended OR (partial AND apart); PICKING = partial AND
    near; FORCEFUL = curled.
    """

    extended_full_until_rad: float = math.radians(60.0)
    extended_zero_from_rad: float = math.radians(120.0)
    partial_rad: tuple[float, float, float, float] = (
        math.radians(60.0),
        math.radians(120.0),
        math.radians(185.0),
        math.radians(215.0),
    )
    curled_start_rad: float = math.radians(185.0)
    curled_full_from_rad: float = math.radians(215.0)
    near_full_until_m: float = 0.04
    near_zero_from_m: float = 0.07


class PostureClassifier:
    """Fuzzy-logic posture classifier: landmarks -> (Posture, degree of each class)."""

    def __init__(self, config: PostureConfig | None = None) -> None:
        self.config = config or PostureConfig()

    def memberships(self, features: HandFeatures) -> dict[str, float]:
        """Degrees of the linguistic terms for one hand's features."""
        c = self.config
        phi, d = features.mean_flexion_rad, features.thumb_index_m
        inf = math.inf
        near = float(trapezoid(d, -inf, -inf, c.near_full_until_m, c.near_zero_from_m))
        return {
            "extended": float(
                trapezoid(phi, -inf, -inf, c.extended_full_until_rad, c.extended_zero_from_rad)
            ),
            "partial": float(trapezoid(phi, *c.partial_rad)),
            "curled": float(trapezoid(phi, c.curled_start_rad, c.curled_full_from_rad, inf, inf)),
            "near": near,
            "apart": 1.0 - near,
        }

    def degrees(self, features: HandFeatures) -> dict[Posture, float]:
        """Rule outputs (Mamdani min/max) for each posture class."""
        m = self.memberships(features)
        return {
            Posture.RELAXED: max(m["extended"], min(m["partial"], m["apart"])),
            Posture.PICKING: min(m["partial"], m["near"]),
            Posture.FORCEFUL: m["curled"],
        }

    def classify(self, world_m: np.ndarray) -> tuple[Posture, dict[Posture, float]]:
        """Posture of highest degree (ties go to the earlier of relaxed, picking, forceful)."""
        deg = self.degrees(hand_features(world_m))
        best = max(deg, key=lambda p: deg[p])  # dict order: first maximum wins
        return best, deg


# --------------------------------------------------------------------------- streaming filters


@dataclass(frozen=True)
class OneEuroConfig:
    """1-euro filter (Casiez et al. 2012): cutoff = min_cutoff + beta * |speed|.

    ``beta`` is in (cutoff Hz) per (signal unit / s), so it depends on the signal's unit; the
    defaults suit metres. After a gap longer than ``reset_after_s`` the filter restarts.
    """

    min_cutoff_hz: float = 1.0
    beta: float = 20.0
    d_cutoff_hz: float = 1.0
    reset_after_s: float = 0.5


def _alpha(cutoff_hz: float | np.ndarray, dt_s: float) -> np.ndarray:
    tau = 1.0 / (2.0 * math.pi * np.asarray(cutoff_hz, dtype=float))
    return 1.0 / (1.0 + tau / dt_s)


class OneEuroFilter:
    """Element-wise 1-euro filter for an array of any fixed shape, fed with timestamps."""

    def __init__(self, config: OneEuroConfig | None = None) -> None:
        self.config = config or OneEuroConfig()
        self._t: float | None = None
        self._x: np.ndarray | None = None
        self._dx: np.ndarray | None = None

    def reset(self) -> None:
        self._t = self._x = self._dx = None

    def __call__(self, t_s: float, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        c = self.config
        if (
            self._x is None
            or self._t is None
            or self._x.shape != x.shape
            or t_s - self._t > c.reset_after_s
        ):
            self._t, self._x, self._dx = t_s, x.copy(), np.zeros_like(x)
            return x.copy()
        dt = t_s - self._t
        if dt <= 0.0:  # repeated or out-of-order timestamp: keep the estimate
            return self._x.copy()
        dx = (x - self._x) / dt
        a_d = _alpha(c.d_cutoff_hz, dt)
        self._dx = a_d * dx + (1.0 - a_d) * self._dx
        a = _alpha(c.min_cutoff_hz + c.beta * np.abs(self._dx), dt)
        self._x = a * x + (1.0 - a) * self._x
        self._t = t_s
        return self._x.copy()


@dataclass(frozen=True)
class HysteresisConfig:
    """A new posture must be seen on ``hold_frames`` consecutive observations to take over."""

    hold_frames: int = 4


class PostureHysteresis:
    """Debounce on the posture class, so single-frame detection jitter does not flip the intent."""

    def __init__(self, config: HysteresisConfig | None = None) -> None:
        self.config = config or HysteresisConfig()
        self.current: Posture | None = None
        self._candidate: Posture | None = None
        self._count = 0

    def reset(self) -> None:
        self.current, self._candidate, self._count = None, None, 0

    def update(self, posture: Posture) -> Posture:
        if self.current is None:
            self.current = posture
        if posture == self.current:
            self._candidate, self._count = None, 0
            return self.current
        if posture == self._candidate:
            self._count += 1
        else:
            self._candidate, self._count = posture, 1
        if self._count >= self.config.hold_frames:
            self.current, self._candidate, self._count = posture, None, 0
        return self.current
