"""The tongs task (paper "Robotic Skill Learning", Fig. 2B, 5B, S6; SPEC sections 4, 6, 7): pick
up the tongs, pick up an object with them, release it onto a tray and keep the tongs.

A scripted episode with a pluggable finger policy (tick interface ``update(reading) ->
GripCommand``, :class:`hinst.tooluse.ToolReading` in). The task layer moves the hand's mount
along minimum-jerk segments; the policy decides grip gain ``kp`` and finger ``closure`` every
20 ms. Steps:

(a) approach the tongs hanging on the rack from the side and pinch their arms 4.5 cm below the
    hinge (palm vertical, index finger on top: index, middle and ring on one arm, the thumb on
    the other); once the policy calls the grasp stable the rack lets go, and the hand holds
    them for a moment (``picked_tongs``);
(b) carry them over the object and lower them until the pads straddle it at mid-height;
(c) squeeze until the pads hold it, lift 10 cm (``picked_object``);
(d) move over the tray, lower, open to release the object while keeping the tongs, hold, and
    raise the hand (``released``: the object rests on the tray and the tongs are still held).

Closure (:func:`tool_postures`): the finger row travels from 2 cm outside the resting arms
(closure 0) to 3 cm beyond the fully closed ones (closure 1); the thumb comes in with it and
stops at its touch posture, an anvil holding arm "a" (the Allegro thumb opposes with its stiffly
held rotation joints, its kp-driven flexion hardly pushes along the squeeze axis). The fingers
close along the Jacobian-transpose direction of their flexion joints, so the torques that ``kp``
bounds press straight across the tongs. With the target deep inside, ``kp`` is the grip knob:
about 0.1 N m/rad holds the tongs open at their stop, 0.2 closes them on the lemon, 0.9 holds it.

Outcomes are judged from the simulation only: the tongs are *in the hand* while the hand touches
them and their hinge stays within 4 cm of where the grasp put it; the object is *picked* if it
rose 5 cm with the tongs; it is *released* if it rests on the tray floor, touching neither pad.
Failure names: ``tongs_not_grasped`` (no stable grasp in time), ``tongs_dropped``,
``object_not_gripped`` (not lifted), ``object_dropped`` (lost on the way), ``not_released``
(still in the tongs), ``missed_tray``.

Policies: :class:`ScriptedToolPolicy` (fixed levels per phase, no touch: the vision-only
follower, VT) and :class:`InstinctToolPolicy` (VHT: Hinst grasp of the tool, then the
pressure/angle criterion for squeeze and release).
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import pandas as pd

from hinst.cognition import Thresholds
from hinst.experiments.ticks import TickLoop
from hinst.instinct import (
    GraspState,
    GripCommand,
    HinstConfig,
    HinstController,
    Phase,
    TactileReading,
)
from hinst.objects import ObjectSpec, object_from_dict
from hinst.sensor import SensorConfig, TactileSensor
from hinst.tooluse import (
    CriterionConfig,
    CriterionFit,
    PressureAngleCriterion,
    ToolPhase,
    ToolReading,
    fit_criterion,
)

if TYPE_CHECKING:
    from hinst.sim.tools import TongsConfig, TrayConfig

FAILURE_MODES = (
    "tongs_not_grasped",
    "tongs_dropped",
    "object_not_gripped",
    "object_dropped",
    "not_released",
    "missed_tray",
)

#: the lemon of the paper's teaching experiment (Fig. 5B): a sphere of the lemon's size and mass
LEMON = {
    "name": "lemon",
    "shape": "sphere",
    "size_m": [0.032],
    "mass_kg": 0.11,
    "friction": 0.6,
    "stiffness_n_per_m": 8000.0,
    "categories": ["soft", "unseen"],
    "basis": "lemon ~64 mm, ~110 g (teaching experiment object)",
    "color_rgba": [0.95, 0.85, 0.2, 1.0],
}


def lemon() -> ObjectSpec:
    return object_from_dict(LEMON, "<hinst.experiments.tongs.LEMON>")


# -- finger policies ---------------------------------------------------------------------------
class ToolPolicy(Protocol):
    name: str

    def reset(self) -> None: ...
    def update(self, reading: ToolReading) -> GripCommand: ...


def _command(kp: float, closure: float, stable: bool, released: bool = False) -> GripCommand:
    state = GraspState.STABLE if stable else GraspState.UNSTABLE
    return GripCommand(
        kp_nm_per_rad=kp, closure=closure, state=state, stable=stable, released=released
    )


@dataclass(frozen=True)
class ToolLevel:
    """One phase's grip: finger closure (0 open .. 1 closed) and gain (N m/rad)."""

    closure: float
    kp_nm_per_rad: float


@dataclass(frozen=True)
class ScriptedToolConfig:
    """Fixed grip levels per phase (the vision-only follower): no touch at all.

    A level moves to the next one over that level's ``*_ramp_s`` (a gesture takes time). The
    phase is taken as done after a fixed time: grasp, squeeze and release each after their
    ``*_time_s``.
    """

    grasp: ToolLevel = ToolLevel(1.0, 0.08)
    squeeze: ToolLevel = ToolLevel(1.0, 1.0)
    release: ToolLevel = ToolLevel(1.0, 0.08)
    grasp_ramp_s: float = 0.6
    squeeze_ramp_s: float = 0.6
    release_ramp_s: float = 0.6
    geometric_kp: bool = False  # ramp kp geometrically (a constant fraction per second)
    grasp_time_s: float = 0.8
    squeeze_time_s: float = 1.2
    release_time_s: float = 1.2
    tick_s: float = 0.02


class ScriptedToolPolicy:
    """The VT follower: ``closure`` and ``kp`` from fixed levels, ramped between phases."""

    name = "scripted"

    def __init__(self, config: ScriptedToolConfig | None = None) -> None:
        self.config = config or ScriptedToolConfig()
        self.reset()

    def reset(self) -> None:
        self._phase: ToolPhase | None = None
        self._since = 0.0  # time in this phase
        self._ramp_t = 0.0  # time since the target level last changed
        self._target = ToolLevel(0.0, self.config.grasp.kp_nm_per_rad)
        self._ramp_s = self.config.grasp_ramp_s
        self._from = self._target
        self._now = self._target

    def _level(self, phase: ToolPhase) -> tuple[ToolLevel, float]:
        """The phase's grip level and the time to ramp to it."""
        c = self.config
        if phase is ToolPhase.APPROACH:
            return ToolLevel(0.0, c.grasp.kp_nm_per_rad), 0.0
        if phase in (ToolPhase.GRASP_TOOL, ToolPhase.CARRY):
            return c.grasp, c.grasp_ramp_s
        if phase in (ToolPhase.SQUEEZE, ToolPhase.LIFT, ToolPhase.MOVE):
            return c.squeeze, c.squeeze_ramp_s
        return c.release, c.release_ramp_s  # release, hold

    def update(self, reading: ToolReading) -> GripCommand:
        c = self.config
        phase = reading.phase
        if phase is not self._phase:
            self._phase = phase
            self._since = 0.0
        else:
            self._since += c.tick_s
        target, ramp_s = self._level(phase)
        if target != self._target:
            self._from, self._target, self._ramp_t = self._now, target, 0.0
            self._ramp_s = ramp_s
        else:
            self._ramp_t += c.tick_s
        f = 1.0 if self._ramp_s <= 0 else min(1.0, (self._ramp_t + c.tick_s) / self._ramp_s)
        a, b = self._from, target
        ka, kb = a.kp_nm_per_rad, b.kp_nm_per_rad
        if c.geometric_kp and ka > 0 and kb > 0:
            kp = ka * (kb / ka) ** f
        else:
            kp = ka + f * (kb - ka)
        self._now = ToolLevel(a.closure + f * (b.closure - a.closure), kp)
        done = {
            ToolPhase.GRASP_TOOL: c.grasp_time_s,
            ToolPhase.SQUEEZE: c.squeeze_time_s,
            ToolPhase.RELEASE: c.release_time_s,
        }.get(phase)
        finished = done is None or self._since + c.tick_s >= done
        return _command(
            self._now.kp_nm_per_rad,
            self._now.closure,
            stable=finished,
            released=phase is ToolPhase.RELEASE and finished,
        )


@dataclass(frozen=True)
class InstinctToolConfig:
    """VHT: Hinst grasp of the tool, then pressure/angle feedback (gains in N m/rad, s)."""

    hinst: HinstConfig = HinstConfig()
    criterion: CriterionConfig = CriterionConfig()
    squeeze_rate_per_s: float = 1.5  # kp grows by this fraction per second while closing
    contact_margin: float = 3.0  # after the contact inflection: up to kp x (1 + margin)
    kp_max_nm_per_rad: float = 2.5
    release_rate_per_s: float = 1.5  # kp shrinks by this fraction per second while opening
    tick_s: float = 0.02


class InstinctToolPolicy:
    """VHT finger policy: the interactive instinct with the pressure/angle criterion.

    The finger targets stay at closure 1, deep beyond the closed tongs, and ``kp`` is the knob
    (paper: "the proportional coefficient ... to control the robotic grasping force"): raising
    it closes the fingers, and so the tongs, gradually, as far as the spring or the object lets
    them; lowering it opens them.

    * approach, grasp_tool: the Hinst rules (:class:`hinst.instinct.HinstController`): small
      initial ``kp`` raised until a sustained positive contact change; the tool is held with
      that gain (firm, with as little force as possible: the tongs stay at their open stop),
      also while carrying it;
    * squeeze: raise ``kp`` by ``squeeze_rate_per_s`` until the criterion reports the pads
      meeting the object (+1), after it reported the arms leaving their stop (-1); then raise
      it to ``kp x (1 + contact_margin)`` and hold. The grip at the inflection only balances
      the spring; the margin is what carries the object's weight by friction at the pads;
    * lift, move: hold that grip;
    * release: lower ``kp`` by ``release_rate_per_s`` until the criterion reports the
      separation (-1), then stop there: the object is free and the tongs, still squeezed by
      their spring, stay in the hand. It never goes below the gain that held the tool.
    """

    name = "instinct"

    def __init__(self, thresholds: Thresholds, config: InstinctToolConfig | None = None) -> None:
        self.config = config or InstinctToolConfig()
        self.hinst = HinstController(thresholds, self.config.hinst)
        self.criterion = PressureAngleCriterion(self.config.criterion)
        self.reset()

    def reset(self) -> None:
        self.hinst.reset()
        self.criterion.reset(stiff=True)
        self._phase: ToolPhase | None = None
        self.kp = self.hinst.kp
        self.kp_tool: float | None = None  # the gain that held the tool
        self.kp_contact: float | None = None
        self.kp_release: float | None = None
        self._left_stop = False
        self._done = False
        self.events: list[tuple[float, str, int]] = []  # (t, phase, criterion output)
        self.last_output = 0

    def update(self, reading: ToolReading) -> GripCommand:
        c = self.config
        phase = reading.phase
        if phase is not self._phase:
            self._enter(phase)
        out = self.criterion.update(reading.pressure_sum_v, reading.angle_sum_rad)
        self.last_output = out
        if out:
            self.events.append((reading.t_s, phase.value, out))
        if phase in (ToolPhase.APPROACH, ToolPhase.GRASP_TOOL):
            hphase = Phase.APPROACH if phase is ToolPhase.APPROACH else Phase.GRASP
            cmd = self.hinst.update(
                TactileReading(reading.t_s, reading.pressure_v, reading.interface_v, hphase)
            )
            self.kp = cmd.kp_nm_per_rad
            return cmd
        if phase is ToolPhase.CARRY:
            return _command(self.kp, 1.0, stable=True)
        if phase is ToolPhase.SQUEEZE:
            if not self._done:
                if out < 0:
                    self._left_stop = True  # the arms began to close: compliant
                if out > 0 and self._left_stop and self.kp_contact is None:
                    self.kp_contact = self.kp
                target = (
                    c.kp_max_nm_per_rad
                    if self.kp_contact is None
                    else min(c.kp_max_nm_per_rad, self.kp_contact * (1.0 + c.contact_margin))
                )
                self.kp = min(target, self.kp * (1.0 + c.squeeze_rate_per_s * c.tick_s))
                self._done = self.kp_contact is not None and self.kp >= target
            return _command(self.kp, 1.0, stable=self._done)
        if phase in (ToolPhase.LIFT, ToolPhase.MOVE):
            return _command(self.kp, 1.0, stable=True)
        if phase is ToolPhase.RELEASE:
            floor = self.kp_tool if self.kp_tool is not None else 0.0
            if not self._done:
                if out < 0:  # separation: stop opening, hold the tongs with this grip
                    self.kp_release = self.kp
                    self._done = True
                else:
                    self.kp = max(floor, self.kp * (1.0 - c.release_rate_per_s * c.tick_s))
                    self._done = self.kp <= floor
            return _command(self.kp, 1.0, stable=True, released=self._done)
        return _command(self.kp, 1.0, stable=True, released=True)  # hold

    def _enter(self, phase: ToolPhase) -> None:
        if self.kp_tool is None and self._phase is ToolPhase.GRASP_TOOL:
            self.kp_tool = self.hinst.kp  # the Hinst grip that holds the tool
            self.kp = self.kp_tool
        self._phase = phase
        self._done = False
        if phase is ToolPhase.SQUEEZE:
            # the fingers press on the tongs at their open stop: a stiff start; the arms leaving
            # the stop (-1) comes before the pads meeting the object (+1)
            self.criterion.reset(stiff=True)
            self._left_stop = False
            self.kp_contact = None
        elif phase is ToolPhase.RELEASE:
            self.criterion.reset(stiff=True)  # the object is pinched: stiff


# -- the episode -------------------------------------------------------------------------------
@dataclass(frozen=True)
class TongsTaskConfig:
    """Geometry and timing of the task (metres, seconds, radians)."""

    tick_s: float = 0.02
    rack_hinge_m: tuple[float, float, float] = (-0.22, 0.0, 0.33)
    object_xy_m: tuple[float, float] = (0.0, 0.0)
    tray_xy_m: tuple[float, float] = (0.22, 0.0)
    position_jitter_m: float = 0.004  # the object's start position varies this much per seed
    grasp_below_hinge_m: float = 0.045  # the thumb and middle finger; index above, ring below
    finger_spread_m: float = 0.028
    tip_depth_m: float = 0.08  # fingertip centres in front of the palm (hand x)
    open_clearance_m: float = 0.02  # closure 0: this far outside the resting arms, each side
    close_depth_m: float = 0.03  # closure 1: this far inside the fully closed arms, each side
    approach_distance_m: float = 0.10
    settle_s: float = 0.2
    approach_s: float = 0.6
    grasp_timeout_s: float = 2.5
    grasp_settle_s: float = 0.3
    rack_hold_s: float = 0.4
    rack_clear_m: float = 0.03
    rack_clear_s: float = 0.4
    carry_s: float = 1.4
    above_object_m: float = 0.06
    straddle_gap_m: float = 0.006  # the object this far from the thumb-side pad before closing
    lower_s: float = 0.7
    squeeze_timeout_s: float = 4.0
    lift_height_m: float = 0.10
    lift_s: float = 1.0
    move_s: float = 1.4
    place_clearance_m: float = 0.004  # lower until the object's bottom is this far above the tray
    place_s: float = 0.7
    release_timeout_s: float = 3.0
    hold_s: float = 0.4
    retreat_height_m: float = 0.06
    retreat_s: float = 0.6
    in_hand_distance_m: float = 0.04
    lost_distance_m: float = 0.03  # the object moved this far in the tongs: dropped
    picked_rise_m: float = 0.05
    # where the robot puts its hand/tool differs from the ideal by these (world frame, metres):
    # taught from a demonstration, they are the errors of the key points seen by the camera
    grasp_error_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    object_error_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    tray_error_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    tongs: TongsConfig | None = None  # default TongsConfig()
    tray: TrayConfig | None = None  # default TrayConfig()
    sensor: SensorConfig = SensorConfig()


@dataclass
class TongsResult:
    object: str
    policy: str
    seed: int
    picked_tongs: bool
    picked_object: bool
    released: bool
    failure: str | None
    duration_s: float
    kp_tool_nm_per_rad: float | None = None
    kp_contact_nm_per_rad: float | None = None
    kp_release_nm_per_rad: float | None = None
    peak_pad_force_n: float = 0.0
    events: list[tuple[float, str, int]] = field(default_factory=list)

    @property
    def success(self) -> bool:
        return self.released and self.failure is None

    @property
    def steps(self) -> tuple[bool, bool, bool]:
        return (self.picked_tongs, self.picked_object, self.released)

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["success"] = self.success
        return d


TRACE_COLUMNS = (
    "t_s",
    "phase",
    "pressure_sum_v",
    "angle_sum_rad",
    "ratio_v_per_rad",
    "criterion",
    "closure",
    "kp_nm_per_rad",
    "tip_gap_m",
    "tip_contact",
    "pad_force_n",
    "tongs_in_hand",
    "hand_force_n",
    "object_z_m",
)


def _min_jerk(s: float) -> float:
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10.0 + s * (-15.0 + 6.0 * s))


@dataclass(frozen=True)
class ToolPostures:
    """Finger postures for the tongs pinch on a grid of closures (0 open .. 1 closed)."""

    postures: tuple[tuple[float, ...], ...]
    closing_sign: tuple[float, ...]  # per joint: +1/-1 its closing sense, 0 for posture joints
    touch_closure: float  # the fingertips reach the resting tongs here

    def q(self, closure: float) -> list[float]:
        n = len(self.postures) - 1
        s = min(max(closure, 0.0), 1.0) * n
        i = min(int(s), n - 1)
        f = s - i
        a, b = self.postures[i], self.postures[i + 1]
        return [x + f * (y - x) for x, y in zip(a, b, strict=True)]


_POSTURE_JOINTS = (True, False, False, False) * 3 + (True, True, False, False)


@lru_cache(maxsize=16)
def tool_postures(
    touch_span_mm: int,
    open_travel_mm: int,
    close_travel_mm: int,
    depth_mm: int,
    spread_mm: int,
    anvil_gap_mm: int = 1,
    steps: int = 50,
) -> ToolPostures:
    """Postures of the side pinch of the tongs (millimetres).

    ``touch_span``: fingertip-centre span (finger row to thumb) that just touches the resting
    tongs. Closure moves the finger row from ``open_travel`` outside that to ``close_travel``
    inside it; the thumb comes in with them and stops ``anvil_gap`` short of its touch
    position: an anvil. The fingers are the squeezing side: from the inverse kinematics of the
    touch posture they close along the Jacobian-transpose direction ``J^T z`` of their flexion
    joints (z: the hand's squeeze axis), so the joint torques that ``kp`` bounds push the
    fingertips straight along the squeeze axis and do not drag them along the tongs; their
    abduction joints keep the touch pre-shape. (The Allegro thumb opposes with its rotation
    joints, which the hand holds stiffly whatever ``kp``; its flexion joints hardly push along
    the squeeze axis in this pinch, lever 1.7 cm against the fingers' 10 cm, so it is the
    anvil the fingers squeeze against.)
    """
    from hinst.grasp import _posture
    from hinst.sim.hand_model import HandGeometry, _finger_frames

    g = HandGeometry()
    ref, _ = _posture(touch_span_mm, depth_mm, spread_mm, False)
    ref_q = np.array(ref)
    rates = np.zeros(16)  # finger joints' change per metre of fingertip travel
    for k, finger in enumerate(g.fingers[:3]):
        sl = slice(4 * k, 4 * k + 4)
        pos, axes, tip = _finger_frames(finger, ref_q[sl])
        J = np.cross(axes, tip - pos).T  # (3, 4)
        closing = np.array([0.0, 0.0, -1.0])  # the finger row closes towards -z (the thumb)
        d = (J.T @ closing) * ~np.array(_POSTURE_JOINTS[sl])
        rates[sl] = d / float(closing @ J @ d)
    lo, hi = g.lower, g.upper
    total = (open_travel_mm + close_travel_mm) / 1000
    postures = []
    for s in np.linspace(0.0, 1.0, steps + 1):
        travel = s * total - open_travel_mm / 1000  # finger row: < 0 outside, > 0 inside
        q = np.clip(ref_q + rates * travel, lo, hi)
        thumb_out_mm = max(-travel * 1000, anvil_gap_mm)
        thumb, _ = _posture(round(touch_span_mm + 2 * thumb_out_mm), depth_mm, spread_mm, False)
        q[12:] = thumb[12:]
        postures.append(tuple(float(v) for v in q))
    sign = np.sign(rates)
    sign[14:] = np.sign(np.array(postures[-1][14:]) - np.array(postures[0][14:]))
    return ToolPostures(
        postures=tuple(postures),
        closing_sign=tuple(float(v) for v in sign),
        touch_closure=open_travel_mm / (open_travel_mm + close_travel_mm),
    )


class TongsEpisode(TickLoop):
    """One run of the tongs task with ``policy`` on ``spec`` (default: the lemon)."""

    def __init__(
        self,
        policy: ToolPolicy,
        spec: ObjectSpec | None = None,
        seed: int = 0,
        config: TongsTaskConfig | None = None,
        world=None,
        trace: bool = True,
        criterion: CriterionConfig | None = None,
    ) -> None:
        self.policy = policy
        self.criterion_config = criterion or CriterionConfig()
        self.spec = spec or lemon()
        self.seed = int(seed)
        self.config = config or TongsTaskConfig()
        self.rng = np.random.default_rng(self.seed)
        self._own_world = world is None
        self._world = world
        self.trace_on = trace
        self.rows: list[tuple] = []

    # -- set-up --------------------------------------------------------------------------------
    def _build(self) -> None:
        from hinst.grasp import hand_orientation
        from hinst.sim.bodies import build_object
        from hinst.sim.hand import SimHand
        from hinst.sim.hand_model import TIP_RADIUS_M
        from hinst.sim.tools import Rack, Tongs, TongsConfig, TrayConfig, build_tray
        from hinst.sim.world import World

        c = self.config
        self.world = w = self._world or World()
        w.reset()
        tc = c.tongs or TongsConfig()
        self.tray_config = c.tray or TrayConfig()
        jitter = self.rng.uniform(-c.position_jitter_m, c.position_jitter_m, size=2)
        xy = (c.object_xy_m[0] + float(jitter[0]), c.object_xy_m[1] + float(jitter[1]))
        self.obj = build_object(w, self.spec, xy)
        self.tray = build_tray(w, c.tray_xy_m, self.tray_config)
        self.tongs = Tongs(w, c.rack_hinge_m, config=tc)
        self.rack = Rack(self.tongs)
        self.sensor = TactileSensor(c.sensor, seed=int(self.rng.integers(2**31)))
        d = c.grasp_below_hinge_m
        touch_span = tc.outer_width_m(d, tc.open_stop_opening_rad) + 2 * TIP_RADIUS_M
        # the finger row closes arm "b" against the thumb-held arm "a": the whole closing
        # travel of the arms' outer width at the grasp, and close_depth beyond
        closing = tc.outer_width_m(d, tc.open_stop_opening_rad) - tc.outer_width_m(
            d, tc.closed_stop_opening_rad
        )
        self.postures = tool_postures(
            round(touch_span * 1000),
            round(c.open_clearance_m * 1000),
            round((closing + c.close_depth_m) * 1000),
            round(c.tip_depth_m * 1000),
            round(c.finger_spread_m * 1000),
        )
        self.R, quat = hand_orientation(0.0, side=True)
        centre_h = np.array([c.tip_depth_m, 0.0, 0.01])
        pinch = np.array(c.rack_hinge_m) - np.array([0.0, 0.0, d])
        self.palm_grasp = pinch - self.R @ centre_h + np.array(c.grasp_error_m)
        start = self.palm_grasp - c.approach_distance_m * self.R[:, 0]
        q0 = self.postures.q(0.0)
        self.hand = SimHand(w, start, quat, np.array(q0))
        self.hand.set_opposition(3)
        self.q_ref = np.array(q0)
        self._sign = [(k, self.postures.closing_sign[k]) for k in (*range(4), *range(12, 16))]

    # -- ticks ---------------------------------------------------------------------------------
    def _step_tick(self, phase: ToolPhase, mount_at=None) -> GripCommand:
        hand, tongs, w = self.hand, self.tongs, self.world
        fingers = hand.read_fingers()
        p_v, i_v = self.sensor.read(fingers)
        q = hand.joint_angles()
        angles = tuple(float(q[k]) for k in (*range(4), *range(12, 16)))
        angle_sum = sum(s * (float(q[k]) - self.q_ref[k]) for k, s in self._sign)
        reading = ToolReading(self.t, p_v, i_v, angles, angle_sum, phase)
        t0 = time.perf_counter()
        cmd = self.policy.update(reading)
        self.control_s += time.perf_counter() - t0
        hand.set_grip(self.postures.q(cmd.closure), cmd.kp_nm_per_rad)
        n = self._substeps
        on_tongs = 0.0
        for k in range(n):
            if mount_at is not None:
                hand.set_mount(mount_at((k + 1) / n), hand.orientation)
            hand.apply_servo()
            tongs.before_step()
            w.step()
            on_tongs += hand.accumulate_contacts(tongs.body)
        self.hand_force = on_tongs / n
        pad_a, pad_b = tongs.pad_forces_n(self.obj)
        pad_force = pad_a + pad_b
        self.pad_force = pad_force
        self.peak_pad_force = max(self.peak_pad_force, pad_force)
        if self.trace_on:
            own = getattr(self.policy, "criterion", None)
            if isinstance(own, PressureAngleCriterion):
                ratio, out = own.ratio, int(getattr(self.policy, "last_output", 0))
            else:  # a policy without the criterion: an observer computes it for the trace
                obs = self.observer
                if phase is not self._observed_phase and phase in (
                    ToolPhase.SQUEEZE,
                    ToolPhase.RELEASE,
                ):
                    obs.reset(stiff=True)
                self._observed_phase = phase
                out = obs.update(reading.pressure_sum_v, angle_sum)
                ratio = obs.ratio
            self.rows.append(
                (
                    self.t,
                    phase.value,
                    reading.pressure_sum_v,
                    angle_sum,
                    ratio,
                    out,
                    cmd.closure,
                    cmd.kp_nm_per_rad,
                    tongs.pad_gap_m(),
                    pad_a > 0.0 and pad_b > 0.0,
                    pad_force,
                    self._tongs_in_hand(),
                    self.hand_force,
                    w.pose(self.obj)[0][2],
                )
            )
        self.t += self.config.tick_s
        return cmd

    @property
    def _substeps(self) -> int:
        return max(1, round(self.config.tick_s / self.world.config.dt_s))

    def _move(self, phase: ToolPhase, goal, duration_s: float, until=None) -> GripCommand:
        start = self.hand.position_m.copy()
        goal = np.asarray(goal, float)
        n = max(1, round(duration_s / self.config.tick_s))
        cmd = None
        for i in range(n):
            p0, p1 = i / n, (i + 1) / n

            def at(f, p0=p0, p1=p1):
                return start + (goal - start) * _min_jerk(p0 + (p1 - p0) * f)

            cmd = self._step_tick(phase, at)
            if until is not None and until(cmd):
                break
        return cmd

    # -- ground truth ------------------------------------------------------------------------
    def _tongs_in_hand(self) -> bool:
        if self.rack.holding or self.hinge_offset is None:
            return self.hand_force > 0.0
        hinge = np.array(self.tongs.hinge_pose()[0])
        off = hinge - self.hand.position_m
        near = np.linalg.norm(off - self.hinge_offset) < self.config.in_hand_distance_m
        return bool(near and self.hand_force > 0.0)

    def _held_for(self, phase: ToolPhase, duration_s: float) -> bool:
        """Wait; True if the tongs stayed in the hand (allowing 60 ms without touch)."""
        lost = 0
        for _ in range(max(1, round(duration_s / self.config.tick_s))):
            self._step_tick(phase)
            lost = lost + 1 if not self._tongs_in_hand() else 0
            if lost >= 3:
                return False
        return True

    def _pad_faces(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions of the centres of the two pads' inner faces (arm "a", arm "b")."""
        return self.tongs.pad_faces_m()

    def _object_pos(self) -> np.ndarray:
        return np.array(self.world.pose(self.obj)[0])

    # -- the task ------------------------------------------------------------------------------
    def run(self) -> TongsResult:
        self._build()
        self.t = 0.0
        self.control_s = 0.0
        self.hand_force = 0.0
        self.pad_force = 0.0
        self.peak_pad_force = 0.0
        self.hinge_offset: np.ndarray | None = None
        self.policy.reset()
        self.observer = PressureAngleCriterion(self.criterion_config, stiff=True)
        self._observed_phase: ToolPhase | None = None
        try:
            outcome = self._task()
        finally:
            if self._own_world:
                self.world.close()
        picked_tongs, picked_object, released, failure = outcome
        pol = self.policy
        return TongsResult(
            object=self.spec.name,
            policy=getattr(pol, "name", type(pol).__name__),
            seed=self.seed,
            picked_tongs=picked_tongs,
            picked_object=picked_object,
            released=released,
            failure=failure,
            duration_s=round(self.t, 3),
            kp_tool_nm_per_rad=getattr(pol, "kp_tool", None),
            kp_contact_nm_per_rad=getattr(pol, "kp_contact", None),
            kp_release_nm_per_rad=getattr(pol, "kp_release", None),
            peak_pad_force_n=round(self.peak_pad_force, 3),
            events=list(getattr(pol, "events", [])),
        )

    def trace(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows, columns=list(TRACE_COLUMNS))

    def _task(self) -> tuple[bool, bool, bool, str | None]:
        c = self.config
        P = ToolPhase
        # (a) the tongs
        self._wait(P.APPROACH, c.settle_s)
        self._move(P.APPROACH, self.palm_grasp, c.approach_s)
        cmd = self._wait(P.GRASP_TOOL, c.grasp_timeout_s, until=lambda m: m.stable)
        if not cmd.stable:
            return False, False, False, "tongs_not_grasped"
        self._wait(P.GRASP_TOOL, c.grasp_settle_s)
        self.rack.release()
        self.hinge_offset = np.array(self.tongs.hinge_pose()[0]) - self.hand.position_m
        if not self._held_for(P.CARRY, c.rack_hold_s):
            return False, False, False, "tongs_dropped"
        # (b) over the object, lower around it
        # the thumb holds arm "a" still and the fingers close arm "b": put the object near
        # pad "a" (straddle_gap from it), not midway
        pad_a, pad_b = self._pad_faces()
        towards_b = (pad_b - pad_a) / np.linalg.norm(pad_b - pad_a)
        r_obj = self.spec.extents_m[0] / 2
        pads = pad_a + (c.straddle_gap_m + r_obj) * towards_b - self.hand.position_m
        obj0 = self._object_pos()
        up = self.hand.position_m + np.array([0.0, 0.0, c.rack_clear_m])
        self._move(P.CARRY, up, c.rack_clear_s)
        aim = obj0 + np.array(c.object_error_m)  # where the robot believes the tongs go
        above = aim + np.array([0.0, 0.0, c.above_object_m]) - pads
        self._move(P.CARRY, above, c.carry_s)
        self._move(P.CARRY, aim - pads, c.lower_s)
        if not self._tongs_in_hand():
            return True, False, False, "tongs_dropped"
        # (c) squeeze and lift
        self._wait(P.SQUEEZE, c.squeeze_timeout_s, until=lambda m: m.stable)
        lift_goal = self.hand.position_m + np.array([0.0, 0.0, c.lift_height_m])
        self._move(P.LIFT, lift_goal, c.lift_s)
        if not self._tongs_in_hand():
            return True, False, False, "tongs_dropped"
        rise = self._object_pos()[2] - obj0[2]
        if rise < c.picked_rise_m:
            return True, False, False, "object_not_gripped"
        # (d) to the tray, lower, release
        carried = self._object_pos() - self.hand.position_m  # where the tongs hold it

        def lost() -> bool:
            now = self._object_pos() - self.hand.position_m
            return bool(np.linalg.norm(now - carried) > c.lost_distance_m)

        tray_c = self.tray_config
        tray_aim = np.array([*c.tray_xy_m, 0.0]) + np.array(c.tray_error_m)
        over = np.array([tray_aim[0], tray_aim[1], self._object_pos()[2]]) - carried
        self._move(P.MOVE, over, c.move_s)
        place_z = tray_c.floor_top_m + self.spec.extents_m[2] / 2 + c.place_clearance_m
        if self._tongs_in_hand() and not lost():
            place = np.array([tray_aim[0], tray_aim[1], place_z + tray_aim[2]]) - carried
            self._move(P.MOVE, place, c.place_s)
        if not self._tongs_in_hand():
            return True, True, False, "tongs_dropped"
        if lost() or self.pad_force <= 0.0:
            return True, True, False, "object_dropped"
        self._wait(P.RELEASE, c.release_timeout_s, until=lambda m: m.released)
        held = self._held_for(P.HOLD, c.hold_s)
        retreat = self.hand.position_m + np.array([0.0, 0.0, c.retreat_height_m])
        self._move(P.HOLD, retreat, c.retreat_s)
        held = held and self._held_for(P.HOLD, 0.2)
        if not held:
            return True, True, False, "tongs_dropped"
        pos = self._object_pos()
        if pos[2] > place_z + 0.02 or self.pad_force > 0.0:
            return True, True, False, "not_released"
        half = np.array(tray_c.size_m) / 2
        inside = np.all(np.abs(pos[:2] - np.array(c.tray_xy_m)) <= half)
        if not inside or pos[2] < tray_c.floor_top_m:
            return True, True, False, "missed_tray"
        return True, True, True, None


def run_tongs(
    policy: ToolPolicy,
    spec: ObjectSpec | None = None,
    seed: int = 0,
    config: TongsTaskConfig | None = None,
    world=None,
) -> tuple[TongsResult, pd.DataFrame]:
    """Run one tongs episode; returns the result and its per-tick trace."""
    ep = TongsEpisode(policy, spec, seed, config, world=world)
    result = ep.run()
    return result, ep.trace()


def instinct_policy(
    thresholds: Thresholds | None = None, config: InstinctToolConfig | None = None
) -> InstinctToolPolicy:
    """The VHT policy with the calibrated thresholds (``data/thresholds.json``) by default."""
    if thresholds is None:
        from hinst.calibration import load_thresholds

        thresholds = load_thresholds()
    return InstinctToolPolicy(thresholds, config)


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
