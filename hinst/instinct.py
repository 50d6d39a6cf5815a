"""The interactive instinct: grasp states and the Hinst grip controller (paper Fig. 2B, 3D, 3E;
Experimental Section, "Control and Retry Strategy of Practicing Intelligence").

A tick-based controller: configuration in ``__init__``, ``update(reading) -> command`` every 20 ms
(50 Hz), a :class:`GraspState` enum. It never touches the simulator: the experiment feeds it
sensor volts and the task layer's phase, and applies its command (grip gain ``kp`` and finger
closure) to whatever hand there is.

Rules (paper):

* From no contact or unstable, positive contact changes sustained for 0.1 s -> stable; otherwise
  stay unstable and keep increasing the grip (``kp += kp_step`` each tick). The grip rises from
  the first felt touch, or, if none is felt, once the fingers have closed (a touch on a soft
  object can stay below the pressure threshold at the initial grip).
* In stable, a negative change -> unstable, and increase the grip at once.
* Pressure back to baseline on every finger -> no contact. An unexpected no contact while the
  object should be held (lift, carry, hold, place) means it slipped out: the task failed.
* The grip starts from a small initial ``kp``; it is only raised when the touch says so, which
  keeps it as small as possible. The arm moves only while the grasp is stable ("moving with
  tactile feedback").
* Placing: the arm lowers the object; the first negative contact change means the surface has
  taken the load (the object is pushed up in the fingers): touchdown, stop lowering.
* Release: open gradually until every finger's pressure is back to baseline, then open fully.
* Retry after a failure with the initial ``kp`` and the step raised by 20 % (:meth:`retry`).

Not the paper's, off by default: ``carry_kp_factor`` multiplies the gain once, as the carry
begins on a stable grasp (a firmer grasp for the transport; ``benchmarks/push_reaction.py``
measures it against the push fault).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum, IntEnum
from typing import NamedTuple

from hinst.cognition import ChangeDetector, ReferenceWindow, Thresholds


class GraspState(IntEnum):
    NO_CONTACT = 0
    UNSTABLE = 1
    STABLE = 2


class Phase(Enum):
    """What the task layer is doing; the controller's grip behaviour depends on it."""

    APPROACH = "approach"
    GRASP = "grasp"
    LIFT = "lift"
    CARRY = "carry"
    HOLD = "hold"
    PLACE = "place"
    RELEASE = "release"
    RETREAT = "retreat"


HOLDING_PHASES = frozenset({Phase.LIFT, Phase.CARRY, Phase.HOLD, Phase.PLACE})


class TactileReading(NamedTuple):
    """One 50 Hz sample: time, four fingers' volts (index, middle, ring, thumb), the task phase.

    (NamedTuples, not frozen dataclasses, for the per-tick records: they are as immutable and
    several times cheaper to create, which matters at 50 Hz beside the physics.)
    """

    t_s: float
    pressure_v: tuple[float, ...] | list[float]
    interface_v: tuple[float, ...] | list[float]
    phase: Phase


class GripCommand(NamedTuple):
    """What the hand should do: PD gain (N m/rad) and finger closure (0 open .. 1 closed)."""

    kp_nm_per_rad: float
    closure: float
    state: GraspState
    stable: bool  # the arm may move
    failed: bool = False  # the controller perceives the task has failed (object lost)
    released: bool = False  # release finished: no finger touches any more
    touchdown: bool = False  # while placing: the touch says the object has met the surface
    vote: int = 0
    changes: tuple[int, ...] = (0, 0, 0, 0)


@dataclass(frozen=True)
class HinstConfig:
    """Hinst's two grip parameters and its timing (gains in N m/rad, times in s)."""

    kp_initial_nm_per_rad: float = 0.05
    kp_step_nm_per_rad: float = 0.01
    kp_max_nm_per_rad: float = 3.0
    slip_jump_steps: int = 5  # "increase the grip at once": this many steps on stable -> unstable
    stable_time_s: float = 0.1
    tick_s: float = 0.02
    retry_gain: float = 1.2
    # a firmer grasp for the transport: the gain is multiplied by this once, as the carry begins
    # on a stable grasp (1 = the paper's instinct, which keeps the grip it found)
    carry_kp_factor: float = 1.0
    closing_rate_per_s: float = 2.0  # finger closure ramp (0 -> 1 in 0.5 s)
    release_rate_per_s: float = 1.5  # closure reduction speed while releasing
    baseline_time_s: float = 0.2  # baseline pressure: mean over this long before contact
    window: ReferenceWindow = ReferenceWindow()

    def __post_init__(self) -> None:
        if self.kp_initial_nm_per_rad <= 0 or self.kp_step_nm_per_rad <= 0:
            raise ValueError("HinstConfig: kp_initial and kp_step must be > 0 N m/rad")
        if self.carry_kp_factor < 1:
            raise ValueError(
                f"HinstConfig: carry_kp_factor must be >= 1 (1 = off), got {self.carry_kp_factor}"
            )


class HinstController:
    """The Hinst instinct: contact-change cognition -> grasp state -> grip gain."""

    name = "hinst"

    def __init__(self, thresholds: Thresholds, config: HinstConfig | None = None) -> None:
        self.config = config or HinstConfig()
        self.thresholds = thresholds
        self.detector = ChangeDetector(thresholds, window=self.config.window)
        self.kp_initial = self.config.kp_initial_nm_per_rad
        self.kp_step = self.config.kp_step_nm_per_rad
        self._stable_ticks = max(1, round(self.config.stable_time_s / self.config.tick_s))
        self._baseline_n = max(1, round(self.config.baseline_time_s / self.config.tick_s))
        self.reset()

    # -- attempts ----------------------------------------------------------------------------
    def reset(self) -> None:
        """Start a new attempt (same parameters)."""
        self.detector.reset()
        self.state = GraspState.NO_CONTACT
        self.kp = self.kp_initial
        self.closure = 0.0
        self._positive_run = 0
        self._baseline_sum = [0.0] * 4
        self._baseline_count = 0
        self.baseline: list[float] | None = None
        self._touched = False
        self._released = False
        self._touchdown = False
        self._carrying = False

    def retry(self) -> None:
        """After a failure: raise the initial gain and the step by 20 %, then start again."""
        g = self.config.retry_gain
        self.kp_initial *= g
        self.kp_step *= g
        self.reset()

    # -- the tick ----------------------------------------------------------------------------
    def _in_contact(self, pressure) -> bool:
        base = self.baseline
        if base is None:
            return False
        thr = self.thresholds.pressure_v
        for k in range(len(base)):
            if pressure[k] - base[k] > thr:
                return True
        return False

    def update(self, reading: TactileReading) -> GripCommand:
        c = self.config
        pressure = reading.pressure_v
        _, _, changes, v = self.detector.update(pressure, reading.interface_v)
        phase = reading.phase
        failed = False
        if phase is Phase.APPROACH:
            # learn the no-contact baseline while the hand is still in the air
            self._baseline_sum = [a + b for a, b in zip(self._baseline_sum, pressure, strict=True)]
            self._baseline_count += 1
            if self._baseline_count >= self._baseline_n:
                n = self._baseline_count
                self.baseline = [s / n for s in self._baseline_sum]
            self.closure = 0.0
            return self._command(v, changes)
        if self.baseline is None:  # no approach seen: take this sample as the baseline
            self.baseline = list(pressure)
        contact = self._in_contact(pressure)
        self._positive_run = self._positive_run + 1 if v > 0 else 0

        if phase is Phase.RELEASE or phase is Phase.RETREAT:
            if not contact:
                self._released = True
            if self._released or phase is Phase.RETREAT:
                self.closure = 0.0
            else:
                self.closure = max(0.0, self.closure - c.release_rate_per_s * c.tick_s)
            self.state = GraspState.STABLE if contact else GraspState.NO_CONTACT
            return self._command(v, changes)

        self.closure = min(1.0, self.closure + c.closing_rate_per_s * c.tick_s)
        if phase is Phase.PLACE and contact and v < 0:
            self._touchdown = True
            return self._command(v, changes)
        if contact:
            self._touched = True
        if phase is Phase.CARRY and not self._carrying:
            self._carrying = True
            if c.carry_kp_factor > 1 and self.state is GraspState.STABLE:
                self.kp = min(self.kp * c.carry_kp_factor, c.kp_max_nm_per_rad)
        if not contact and self._touched:
            # pressure back to baseline on every finger
            self.state = GraspState.NO_CONTACT
            if phase in HOLDING_PHASES:
                failed = True
            return self._command(v, changes, failed=failed)
        if self.state is GraspState.STABLE:
            if v < 0:
                self.state = GraspState.UNSTABLE
                self._raise(c.slip_jump_steps)
        else:
            if self._positive_run >= self._stable_ticks and contact:
                self.state = GraspState.STABLE
            elif contact:
                self.state = GraspState.UNSTABLE
                self._raise()
            elif phase is Phase.GRASP and self.closure >= 1.0:
                # the fingers have closed and no touch is felt yet (a touch too light for the
                # pressure threshold, on a soft object): the paper's "otherwise it remains in a
                # transitional unstable state and continues to increase the grasping force"
                self.state = GraspState.UNSTABLE
                self._raise()
            elif phase in HOLDING_PHASES:
                # lifted without ever touching: nothing in the hand
                failed = True
        return self._command(v, changes, failed=failed)

    def _raise(self, steps: int = 1) -> None:
        self.kp = min(self.kp + steps * self.kp_step, self.config.kp_max_nm_per_rad)

    def _command(self, v: int, changes: list[int], failed: bool = False) -> GripCommand:
        return GripCommand(
            kp_nm_per_rad=self.kp,
            closure=self.closure,
            state=self.state,
            stable=self.state is GraspState.STABLE,
            failed=failed,
            released=self._released,
            touchdown=self._touchdown,
            vote=v,
            changes=tuple(changes),
        )
