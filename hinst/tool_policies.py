"""Finger policies for tool use (paper "The Characteristic Criterion of Executing Operation",
Fig. 2B, 5B, S6; SPEC 6 and 7): the tick interface ``update(reading: ToolReading) ->
GripCommand`` that the tongs episode drives. Pure Python (no simulator).

* :class:`ScriptedToolPolicy`: fixed grip levels per phase and no touch (a vision-only
  follower, VT);
* :class:`InstinctToolPolicy`: the interactive instinct with the pressure/angle criterion (VHT):
  a Hinst grasp of the tool, then squeeze to the contact inflection and release to the
  separation inflection.

The finger targets of a tool pinch lie deep beyond the closed tool, so ``kp`` is the knob:
about 0.1 N m/rad holds the tongs open at their stop, 0.2 closes them on a lemon, 0.9 holds it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from hinst.calibration import load_thresholds
from hinst.cognition import Thresholds
from hinst.instinct import (
    GraspState,
    GripCommand,
    HinstConfig,
    HinstController,
    Phase,
    TactileReading,
)
from hinst.tooluse import CriterionConfig, PressureAngleCriterion, ToolPhase, ToolReading


class ToolPolicy(Protocol):
    """What the tongs episode needs of a finger policy: ``reset()`` before a run, ``update()``
    every tick, and ``experience()`` after it: the grips it found (``kp_tool_nm_per_rad``,
    ``kp_contact_nm_per_rad``, ``kp_release_nm_per_rad``; absent when it found none)."""

    name: str

    def reset(self) -> None: ...
    def update(self, reading: ToolReading) -> GripCommand: ...
    def experience(self) -> dict[str, float]: ...


def experience_of(kp_tool, kp_contact, kp_release) -> dict[str, float]:
    """The grips a run found, leaving out those it did not."""
    found = {
        "kp_tool_nm_per_rad": kp_tool,
        "kp_contact_nm_per_rad": kp_contact,
        "kp_release_nm_per_rad": kp_release,
    }
    return {k: float(v) for k, v in found.items() if v is not None}


def tool_command(kp: float, closure: float, stable: bool, released: bool = False) -> GripCommand:
    """A tool policy's command: gain, closure, and whether its phase is done / released."""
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
        return tool_command(
            self._now.kp_nm_per_rad,
            self._now.closure,
            stable=finished,
            released=phase is ToolPhase.RELEASE and finished,
        )

    def experience(self) -> dict[str, float]:
        return {}  # fixed levels: it finds nothing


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


@dataclass(frozen=True)
class ToolUseExperience:
    """What using the tool on an object taught (a VHT skill's interaction experience, read back
    from its file): the grip that held the tool, the grip at which the tool met the object (the
    contact inflection), the grip at the separation inflection. A policy with it knows that the
    object is held *through* the tool and where to start squeezing; one without it (a VT skill)
    has only its own Hinst grasp of the tool."""

    kp_tool_nm_per_rad: float
    kp_contact_nm_per_rad: float
    kp_release_nm_per_rad: float | None = None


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
      the spring; the margin is what carries the object's weight by friction at the pads.
      This needs to know that the object is held through the tool: in teaching (VHT) the
      human's forceful gesture shows it, in practice (VHP) a skill's :class:`ToolUseExperience`
      (``tool_use``), whose contact grip is also where the squeeze starts (at half of it).
      Without either (``squeeze_through_tool=False``: VHP of a VT skill) the squeeze is the
      instinct's grasp of the tool alone: the tool is held stably and nothing closes it;
    * lift, move: hold that grip;
    * release: lower ``kp`` by ``release_rate_per_s`` until the criterion reports the
      separation (-1), then stop there: the object is free and the tongs, still squeezed by
      their spring, stay in the hand. It never goes below the gain that held the tool. The
      criterion starts the release not knowing the load (``reset(stiff=None)``): a separation
      is reported only after it has read the pinch as stiff; if it never does, the release
      opens down to the gain that held the tool.
    """

    name = "instinct"

    def __init__(
        self,
        thresholds: Thresholds,
        config: InstinctToolConfig | None = None,
        tool_use: ToolUseExperience | None = None,
        squeeze_through_tool: bool = True,
    ) -> None:
        self.config = config or InstinctToolConfig()
        self.tool_use = tool_use
        self.squeeze_through_tool = squeeze_through_tool or tool_use is not None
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
            return tool_command(self.kp, 1.0, stable=True)
        if phase is ToolPhase.SQUEEZE and not self.squeeze_through_tool:
            self._since += c.tick_s  # hold the tool as the instinct found it; nothing more
            return tool_command(self.kp, 1.0, stable=self._since >= 0.5)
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
            return tool_command(self.kp, 1.0, stable=self._done)
        if phase in (ToolPhase.LIFT, ToolPhase.MOVE):
            return tool_command(self.kp, 1.0, stable=True)
        if phase is ToolPhase.RELEASE:
            floor = self.kp_tool if self.kp_tool is not None else 0.0
            if not self._done:
                if out < 0:  # separation: stop opening, hold the tongs with this grip
                    self.kp_release = self.kp
                    self._done = True
                else:
                    self.kp = max(floor, self.kp * (1.0 - c.release_rate_per_s * c.tick_s))
                    self._done = self.kp <= floor
            return tool_command(self.kp, 1.0, stable=True, released=self._done)
        return tool_command(self.kp, 1.0, stable=True, released=True)  # hold

    def experience(self) -> dict[str, float]:
        return experience_of(self.kp_tool, self.kp_contact, self.kp_release)

    def _enter(self, phase: ToolPhase) -> None:
        if self.kp_tool is None and self._phase is ToolPhase.GRASP_TOOL:
            self.kp_tool = self.hinst.kp  # the Hinst grip that holds the tool
            self.kp = self.kp_tool
        self._phase = phase
        self._done = False
        self._since = 0.0
        if phase is ToolPhase.SQUEEZE and self.tool_use is not None:
            # start where the experience says the tool meets the object (half way there)
            self.kp = max(self.kp, 0.5 * self.tool_use.kp_contact_nm_per_rad)
        if phase is ToolPhase.SQUEEZE:
            # the fingers press on the tongs at their open stop: a stiff start; the arms leaving
            # the stop (-1) comes before the pads meeting the object (+1)
            self.criterion.reset(stiff=True)
            self._left_stop = False
            self.kp_contact = None
        elif phase is ToolPhase.RELEASE:
            # the object is pinched, but whether the fingers meet it as stiff is read, not
            # assumed: as the grip eases, the tongs can turn in the hand, the fingers' angle
            # changing with little fall of pressure, a compliant reading while the pads still
            # squeeze; assumed stiff, that read as the separation at the first chance and the
            # release stopped with the object held (traced: 1 of seeds 0-7 released)
            self.criterion.reset(stiff=None)


# -- the episode -------------------------------------------------------------------------------


def instinct_policy(
    thresholds: Thresholds | None = None,
    config: InstinctToolConfig | None = None,
    tool_use: ToolUseExperience | None = None,
    squeeze_through_tool: bool = True,
) -> InstinctToolPolicy:
    """The VHT policy with the calibrated thresholds (``data/thresholds.json``) by default."""
    if thresholds is None:
        thresholds = load_thresholds()
    return InstinctToolPolicy(thresholds, config, tool_use, squeeze_through_tool)
