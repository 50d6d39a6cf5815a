"""Contact-change cognition: the nine-case table, the four-finger vote, and the reference-window
change detector (paper Fig. 3C; Experimental Section, "The Extracting and Voting Method of Contact
Change based on Tactile Signals" and "Grasping Experiment").

Codes are ints: -1 / 0 / +1 mean down / flat / up for a channel's change, and negative / maintain
/ positive for a contact change. Everything is pure numpy or plain Python.

Per channel, the change is the current value against a reference, the mean of the signal 0.4 s to
0.2 s before now: +1 above it by more than the channel's threshold (Uthresh1 for pressure,
Uthresh2 for interface), -1 below it by more, else 0. The (interface, pressure) pair maps to a
contact change by :data:`CONTACT_CHANGE`; the vote over the fingers is positive if positives
outnumber negatives, negative if the reverse, maintain if equal, i.e. the sign of the sum.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

DOWN, FLAT, UP = -1, 0, 1
NEGATIVE, MAINTAIN, POSITIVE = -1, 0, 1

#: contact change for [interface + 1][pressure + 1] (rows: interface down/flat/up)
CONTACT_CHANGE = np.array(
    [
        # pressure:  down      flat      up
        [NEGATIVE, NEGATIVE, MAINTAIN],  # interface down: disengaging / poorer region / implausible
        [NEGATIVE, MAINTAIN, POSITIVE],  # interface flat: easing / maintain / pressing harder
        [NEGATIVE, NEGATIVE, POSITIVE],  # interface up: slip+disengage / slipping / contact
    ],
    dtype=np.int8,
)
_TABLE_FLAT = CONTACT_CHANGE.ravel()
_TABLE_TUPLE = tuple(int(v) for v in _TABLE_FLAT)
MEANING = {
    (UP, UP): "making contact",
    (FLAT, UP): "pressing harder on a stable contact",
    (DOWN, DOWN): "disengaging",
    (UP, FLAT): "slipping",
    (FLAT, DOWN): "pressure easing, separation coming",
    (DOWN, FLAT): "slipping onto a poorer region of an uneven surface",
    (UP, DOWN): "slipping and disengaging at once",
    (FLAT, FLAT): "stable contact, or no contact",
    (DOWN, UP): "physically implausible, treated as maintain",
}


def _check_codes(a: np.ndarray, name: str) -> None:
    if a.size and (a.min() < -1 or a.max() > 1):
        bad = a[(a < -1) | (a > 1)].ravel()[0]
        raise ValueError(f"{name} change codes must be -1, 0 or +1 (down/flat/up); got {bad}")


def classify_change(interface, pressure):
    """Contact change for (interface, pressure) channel changes; ints or arrays (elementwise)."""
    if isinstance(interface, (int, np.integer)) and isinstance(pressure, (int, np.integer)):
        i, p = int(interface), int(pressure)
        if i not in (-1, 0, 1) or p not in (-1, 0, 1):
            bad, name = (i, "interface") if i not in (-1, 0, 1) else (p, "pressure")
            raise ValueError(f"{name} change codes must be -1, 0 or +1 (down/flat/up); got {bad}")
        return _TABLE_TUPLE[3 * i + p + 4]
    i = np.asarray(interface)
    p = np.asarray(pressure)
    if not (np.issubdtype(i.dtype, np.integer) and np.issubdtype(p.dtype, np.integer)):
        raise ValueError("change codes must be integers -1, 0 or +1 (down/flat/up)")
    _check_codes(i, "interface")
    _check_codes(p, "pressure")
    idx = 3 * i.astype(np.intp) + p + 4
    return _TABLE_FLAT[idx]


def vote(changes):
    """Whole-hand contact change from the fingers' changes (over the last axis for arrays)."""
    if isinstance(changes, (list, tuple)) and all(isinstance(c, int) for c in changes):
        s = sum(changes)
        return (s > 0) - (s < 0)
    c = np.asarray(changes)
    if not np.issubdtype(c.dtype, np.integer):
        raise ValueError("contact change codes must be integers -1, 0 or +1")
    _check_codes(c, "contact")
    return np.sign(c.sum(axis=-1, dtype=np.int32)).astype(np.int8)


def channel_change(delta, threshold):
    """+1 / 0 / -1 for a change ``delta`` against ``threshold`` (volts); arrays elementwise."""
    d = np.asarray(delta)
    return ((d > threshold).astype(np.int8) - (d < -threshold).astype(np.int8)).astype(np.int8)


@dataclass(frozen=True)
class Thresholds:
    """Uthresh1 (pressure) and Uthresh2 (interface), volts."""

    pressure_v: float
    interface_v: float

    def __post_init__(self) -> None:
        for name in ("pressure_v", "interface_v"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and v > 0):
                raise ValueError(f"threshold {name} must be a positive number of volts, got {v!r}")


@dataclass(frozen=True)
class ReferenceWindow:
    """The reference: mean of the signal from ``start_s`` to ``end_s`` before now."""

    start_s: float = 0.4
    end_s: float = 0.2
    sample_period_s: float = 0.02

    @property
    def lags(self) -> tuple[int, int]:
        """Sample lags (nearest, farthest) covered by the window, inclusive."""
        return round(self.end_s / self.sample_period_s), round(self.start_s / self.sample_period_s)


class ChangeDetector:
    """Streaming per-finger channel changes against the reference window, then table and vote.

    Plain Python on flat ring buffers with running window sums: a few microseconds a tick (small
    numpy arrays are slower than floats at this size). Until the window has filled, every change
    is 0 (flat).
    """

    def __init__(
        self, thresholds: Thresholds, n_fingers: int = 4, window: ReferenceWindow | None = None
    ) -> None:
        self.thresholds = thresholds
        self.window = window or ReferenceWindow()
        self.n = n_fingers
        self._near, self._far = self.window.lags
        self._count = self._far - self._near + 1
        self.reset()

    def reset(self) -> None:
        size = self._far + 1
        self._buf_p = [[0.0] * self.n for _ in range(size)]
        self._buf_i = [[0.0] * self.n for _ in range(size)]
        self._head = 0  # where the next sample goes
        self._filled = 0
        self._sum_p = [0.0] * self.n
        self._sum_i = [0.0] * self.n

    def reference(self) -> tuple[list[float], list[float]] | None:
        if self._filled <= self._far:
            return None
        c = self._count
        return [s / c for s in self._sum_p], [s / c for s in self._sum_i]

    def update(self, pressure, interface) -> tuple[list[int], list[int], list[int], int]:
        """Add one sample. Returns (pressure changes, interface changes, contact changes, vote)."""
        n, near, far = self.n, self._near, self._far
        size = far + 1
        head = self._head
        bp, bi = self._buf_p, self._buf_i
        sum_p, sum_i = self._sum_p, self._sum_i
        filled = self._filled
        # the window moves: the sample that is now `near` old enters, the one past `far` leaves
        if filled >= near:
            slot = (head - near) % size
            ep, ei = bp[slot], bi[slot]
            for k in range(n):
                sum_p[k] += ep[k]
                sum_i[k] += ei[k]
        if filled == size:
            lp, li = bp[head], bi[head]
            for k in range(n):
                sum_p[k] -= lp[k]
                sum_i[k] -= li[k]
        row_p, row_i = bp[head], bi[head]
        for k in range(n):
            row_p[k] = pressure[k]
            row_i[k] = interface[k]
        self._head = (head + 1) % size
        if filled < size:
            filled += 1
            self._filled = filled
        if filled <= far:
            zeros = [0] * n
            return zeros, zeros, zeros, 0
        inv = 1.0 / self._count
        tp, ti = self.thresholds.pressure_v, self.thresholds.interface_v
        table = _TABLE_TUPLE
        dp_codes, di_codes, changes = [0] * n, [0] * n, [0] * n
        total = 0
        for k in range(n):
            dp = pressure[k] - sum_p[k] * inv
            di = interface[k] - sum_i[k] * inv
            cp = 1 if dp > tp else (-1 if dp < -tp else 0)
            ci = 1 if di > ti else (-1 if di < -ti else 0)
            dp_codes[k] = cp
            di_codes[k] = ci
            ch = table[3 * ci + cp + 4]
            changes[k] = ch
            total += ch
        return dp_codes, di_codes, changes, (total > 0) - (total < 0)
