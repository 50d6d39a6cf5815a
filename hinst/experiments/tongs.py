"""The tongs task (paper "Robotic Skill Learning", Fig. 2B, 5B, S6; SPEC sections 4, 6, 7): pick
up the tongs, pick up an object with them, release it onto a tray and keep the tongs.

A scripted episode on the episode core (:mod:`hinst.experiments.episode`) with a pluggable finger
policy (:mod:`hinst.tool_policies`: tick interface ``update(reading: ToolReading) ->
GripCommand``). The task layer moves the hand's mount along minimum-jerk segments; the policy
decides grip gain ``kp`` and finger ``closure`` every 20 ms. Steps:

(a) approach the tongs hanging on the rack from the side and pinch their arms 4.5 cm below the
    hinge (palm vertical, index finger on top: index, middle and ring on one arm, the thumb on
    the other); once the policy calls the grasp stable the rack lets go, and the hand holds
    them for a moment (``picked_tongs``);
(b) carry them over the object and lower them until the pads straddle it at mid-height;
(c) squeeze until the pads hold it, lift 10 cm (``picked_object``);
(d) move over the tray, lower, open to release the object while keeping the tongs, hold, and
    raise the hand (``released``: the object rests on the tray and the tongs are still held).

The finger postures are :func:`hinst.tool_postures.tool_postures`. The steps are methods
(:meth:`TongsEpisode.take_tongs`, :meth:`~TongsEpisode.pick_with_tongs`,
:meth:`~TongsEpisode.move_over`, :meth:`~TongsEpisode.release_onto`) that take where the robot
believes the object and the tray are; :meth:`TongsEpisode.in_world` runs them in another
episode's world with its hand (the room's breakfast, :mod:`hinst.experiments.service`). Here
in the tongs scene the robot first looks at the table (:meth:`TongsEpisode.look`: one RGB-D
frame with the camera's depth noise) and aims where it locates the object and the tray, with the
object's width and height as the camera sees them; the truth only judges (and records how far
off the locating was).

Outcomes are judged from the simulation only: the tongs are *in the hand* while the hand touches
them and their hinge stays within 4 cm of where the grasp put it; the object is *picked* if it
rose 5 cm with the tongs; it is *released* if it rests on the tray floor, touching neither pad.
Failure names: ``tongs_not_grasped`` (no stable grasp in time), ``tongs_dropped``,
``object_crushed`` (the pads' squeeze, half their summed normal force, passed the object's damage
limit: a crushed object was not picked), ``object_not_gripped`` (not lifted), ``object_dropped``
(lost on the way), ``not_released`` (still in the tongs), ``missed_tray``, ``not_seen`` (the
camera found no pixel of the object, the tray or pad "a").
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from hinst.experiments.episode import Episode
from hinst.experiments.tongs_sensing import pads_sensed
from hinst.grasp import half_extent_along_x, hand_orientation
from hinst.hand_model import TIP_RADIUS_M, forward_kinematics
from hinst.instinct import GripCommand
from hinst.objects import ObjectSpec, practice_objects
from hinst.perception import (
    DepthNoise,
    Located,
    LocateError,
    add_depth_noise,
    locate_object,
)
from hinst.sensor import SensorConfig, TactileSensor
from hinst.tool_policies import ToolPolicy
from hinst.tool_postures import tool_postures
from hinst.tooluse import CriterionConfig, PressureAngleCriterion, ToolPhase, ToolReading

if TYPE_CHECKING:
    from hinst.sim.tools import TongsConfig, TrayConfig

FAILURE_MODES = (
    "tongs_not_grasped",
    "tongs_dropped",
    "object_crushed",
    "object_not_gripped",
    "object_dropped",
    "not_released",
    "missed_tray",
    "not_seen",
)


def lemon() -> ObjectSpec:
    """The lemon of the paper's teaching experiment (``data/practice_objects.yaml``)."""
    return practice_objects()["lemon"]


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
    # the robot's RGB-D camera, which locates the object and the tray before the task
    camera_position_m: tuple[float, float, float] = (-0.5, 0.0, 0.9)
    camera_target_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    depth_noise: DepthNoise = DepthNoise()
    top_quantile: float = 0.99  # the object's top: this quantile of its points' heights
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
    peak_dent_m: float = 0.0  # the deepest a pad pressed into the object
    # how far (mm) the camera located the object ("squeeze") and the tray ("release") from
    # where they were, on the table's plane, and the pads' faces ("pads", the farther one):
    # recorded by the judge, never used by the robot
    locating_error_mm: dict[str, float] = field(default_factory=dict)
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
    "deformation_m",
    "tongs_in_hand",
    "hand_force_n",
    "object_z_m",
)


class TongsEpisode(Episode):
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
        self.controller = policy  # the episode core drives "the controller"
        self.criterion_config = criterion or CriterionConfig()
        self.spec = spec or lemon()
        self.seed = int(seed)
        self.config = config or TongsTaskConfig()
        self.tick_s = self.config.tick_s
        self.rng = np.random.default_rng(self.seed)
        self._own_world = world is None
        self._world = world
        self.trace_on = trace
        self.rows: list[tuple] = []
        # where the robot's RGB-D camera is and looks (world, metres): the scene's; a room
        # that runs the steps sets its own camera's pose before each
        self.camera_pose_m = (self.config.camera_position_m, self.config.camera_target_m)

    # -- set-up --------------------------------------------------------------------------------
    def _build(self) -> None:
        from hinst.sim.bodies import build_object
        from hinst.sim.hand import SimHand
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
        self.target = self.tongs.body
        self.rack = Rack(self.tongs)
        self.sensor = TactileSensor(c.sensor, seed=int(self.rng.integers(2**31)))
        # the tongs' grasp is planned for the holder's known place (a fixture of the scene:
        # the room, where the holder may be anywhere, plans it for the hinge its camera sees)
        start, quat = self._tool_grasp(np.array(c.rack_hinge_m))
        self.hand = SimHand(w, start, quat, np.array(self.q_ref))
        self.hand.set_opposition(3)

    def _tool_grasp(self, hinge_aim_m: np.ndarray) -> tuple[np.ndarray, tuple]:
        """The tongs' grasp for a hinge the robot believes at ``hinge_aim_m``: the finger
        postures, the palm's grasp pose and the approach start (returned with the palm's
        orientation)."""
        c = self.config
        tc = self.tongs.config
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
        pinch = np.asarray(hinge_aim_m, float) - np.array([0.0, 0.0, d])
        self.palm_grasp = pinch - self.pinch_offset_m()
        self.q_ref = np.array(self.postures.q(0.0))
        self._sign = [(k, self.postures.closing_sign[k]) for k in (*range(4), *range(12, 16))]
        return self.palm_grasp - c.approach_distance_m * self.R[:, 0], quat

    def _begin(self) -> None:
        """The bookkeeping a run starts with (the clock, the judge's records, the policy)."""
        self.start_clock()
        self.events: list[tuple[float, str, int]] = []
        self.hand_force = 0.0
        self.pad_force = 0.0
        self.peak_pad_force = 0.0
        self.peak_dent = 0.0
        self.crushed = False
        self.locating_error_mm: dict[str, float] = {}
        self.hinge_offset: np.ndarray | None = None
        self.policy.reset()
        self.observer = PressureAngleCriterion(self.criterion_config, stiff=True)
        self._observed_phase: ToolPhase | None = None

    @classmethod
    def in_world(
        cls,
        policy: ToolPolicy,
        spec: ObjectSpec,
        world,
        hand,
        sensor: TactileSensor,
        tongs,
        rack,
        obj: int,
        tray_config: TrayConfig,
        hinge_aim_m: np.ndarray,
        config: TongsTaskConfig | None = None,
        seed: int = 0,
    ) -> TongsEpisode:
        """The task's steps in a world someone else built (the room): its hand (wherever it
        is), its sensor, its tongs on their rack and its object; the tongs' grasp is planned
        for the hinge the robot believes at ``hinge_aim_m``. Call :meth:`go_to_tongs`, then the
        steps."""
        ep = cls(policy, spec, seed, config, world=world)
        ep.world, ep.hand, ep.sensor = world, hand, sensor
        ep.tongs, ep.rack, ep.obj, ep.target = tongs, rack, obj, tongs.body
        ep.tray_config = tray_config
        ep._start, ep._quat = ep._tool_grasp(hinge_aim_m)
        ep._begin()
        return ep

    def pinch_offset_m(self) -> np.ndarray:
        """Where the fingers pinch the tongs' arms, relative to the palm (world frame)."""
        return self.R @ np.array([self.config.tip_depth_m, 0.0, 0.01])

    def go_to_tongs(self, clear_m: float = 0.1) -> None:
        """From wherever the hand is: up by ``clear_m``, the wrist turned for the tongs' grasp,
        over to the approach start, fingers open."""
        P = ToolPhase
        self.move(P.APPROACH, self.hand.position_m + np.array([0.0, 0.0, clear_m]), 0.5, False)
        self.turn(P.APPROACH, self._quat, 0.5)
        self.hand.set_opposition(3)
        above = self._start + np.array([0.0, 0.0, clear_m])
        self.move(P.APPROACH, above, 1.0, gated=False)
        self.move(P.APPROACH, self._start, 0.4, gated=False)

    # -- the tick (see hinst.experiments.episode) ----------------------------------------------
    def reading(self, phase, pressure_v, interface_v) -> ToolReading:
        q = self.hand.joint_angles()
        angles = tuple(float(q[k]) for k in (*range(4), *range(12, 16)))
        angle_sum = sum(s * (float(q[k]) - self.q_ref[k]) for k, s in self._sign)
        self._reading = ToolReading(self.t, pressure_v, interface_v, angles, angle_sum, phase)
        return self._reading

    def finger_targets(self, closure: float) -> list[float]:
        return self.postures.q(closure)

    def before_physics_step(self) -> None:
        self.tongs.before_step()

    def after_tick(self, phase, fingers, pressure_v, interface_v, cmd: GripCommand) -> None:
        tongs, w = self.tongs, self.world
        self.hand_force = self.force_on_target_n
        pad_a, pad_b, dent = tongs.pad_contacts(self.obj)
        pad_force = pad_a + pad_b
        self.pad_force = pad_force
        self.peak_pad_force = max(self.peak_pad_force, pad_force)
        self.peak_dent = max(self.peak_dent, dent)
        # the judge: the pads squeeze the object with half their summed normal force
        crush = self.spec.crush_force_n
        if crush is not None and pad_force / 2.0 > crush:
            self.crushed = True
        reading = self._reading
        # the pressure/angle criterion, observed for the trace and the events (the instinct
        # policy runs its own copy on the same readings)
        obs = self.observer
        if phase is not self._observed_phase and phase in (ToolPhase.SQUEEZE, ToolPhase.RELEASE):
            # as the instinct's copy: the tongs at their stop (squeeze), not known (release)
            obs.reset(stiff=True if phase is ToolPhase.SQUEEZE else None)
        self._observed_phase = phase
        out = obs.update(reading.pressure_sum_v, reading.angle_sum_rad)
        if out:
            self.events.append((reading.t_s, phase.value, out))
        if self.trace_on:
            self.rows.append(
                (
                    self.t,
                    phase.value,
                    reading.pressure_sum_v,
                    reading.angle_sum_rad,
                    obs.ratio,
                    out,
                    cmd.closure,
                    cmd.kp_nm_per_rad,
                    tongs.pad_gap_m(),
                    pad_a > 0.0 and pad_b > 0.0,
                    pad_force,
                    dent,
                    self.tongs_in_hand(),
                    self.hand_force,
                    w.pose(self.obj)[0][2],
                )
            )

    def _go(self, phase: ToolPhase, goal, duration_s: float) -> GripCommand:
        """An ungated move: the tool policy decides the grip, the arm follows its path."""
        return self.move(phase, goal, duration_s, gated=False, whole_ticks=True)

    # -- ground truth ------------------------------------------------------------------------
    def tongs_in_hand(self) -> bool:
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
            self.step_tick(phase)
            lost = lost + 1 if not self.tongs_in_hand() else 0
            if lost >= 3:
                return False
        return True

    def sense_pads(self) -> tuple[np.ndarray, np.ndarray]:
        """Where the robot believes the centres of the pads' inner faces are (arm "a", arm
        "b"), from its fingertips' places (the hand's pose and its joint readings through the
        hand's kinematics) and one RGB-D frame (:func:`~hinst.experiments.tongs_sensing.
        pads_sensed`). The judge records the farther face's error
        (``locating_error_mm["pads"]``)."""
        c = self.config
        q = self.hand.joint_angles()
        tips = self.hand.position_m + forward_kinematics(self.hand.geometry, q) @ self.R.T
        frame = self._frame(links=True)
        pads = pads_sensed(
            tips,
            frame,
            self.tongs.body,
            self.tongs.pad_links,
            self.tongs.config,
            c.grasp_below_hinge_m,
        )
        true = self.tongs.pad_faces_m()
        off = max(float(np.linalg.norm(s - t)) for s, t in zip(pads, true, strict=True))
        self.locating_error_mm["pads"] = round(1000 * off, 1)
        return pads

    def _object_pos(self) -> np.ndarray:
        return np.array(self.world.pose(self.obj)[0])

    # -- the task ------------------------------------------------------------------------------
    def result(self, outcome: tuple[bool, bool, bool, str | None]) -> TongsResult:
        """The run's result for ``outcome`` (picked the tongs, the object, released, failure)."""
        picked_tongs, picked_object, released, failure = outcome
        learned = self.policy.experience()
        return TongsResult(
            object=self.spec.name,
            policy=self.policy.name,
            seed=self.seed,
            picked_tongs=picked_tongs,
            picked_object=picked_object,
            released=released,
            failure=failure,
            duration_s=round(self.t, 3),
            kp_tool_nm_per_rad=learned.get("kp_tool_nm_per_rad"),
            kp_contact_nm_per_rad=learned.get("kp_contact_nm_per_rad"),
            kp_release_nm_per_rad=learned.get("kp_release_nm_per_rad"),
            peak_pad_force_n=round(self.peak_pad_force, 3),
            peak_dent_m=round(self.peak_dent, 5),
            locating_error_mm=dict(self.locating_error_mm),
            events=list(self.events),
        )

    def run(self) -> TongsResult:
        self._build()
        self._begin()
        try:
            outcome = self._task()
        finally:
            if self._own_world:
                self.world.close()
        return self.result(outcome)

    def trace(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows, columns=list(TRACE_COLUMNS))

    def _frame(self, links: bool = False):
        """One RGB-D frame from the robot's camera (``camera_pose_m``), with its depth noise."""
        from hinst.sim.rgbd import RGBDCamera, render

        position, target = self.camera_pose_m
        camera = RGBDCamera(position_m=tuple(position), target_m=tuple(target))
        frame = render(self.world, camera, links=links)
        return add_depth_noise(frame, self.config.depth_noise, self.rng)

    def look(self) -> tuple[Located, Located]:
        """The object and the tray located in one RGB-D frame from the robot's camera, with
        the camera's depth noise; the judge records how far off each is (on the table's
        plane, ``locating_error_mm``)."""
        c = self.config
        frame = self._frame()
        seen = (
            locate_object(frame, self.obj, name=self.spec.name, top_quantile=c.top_quantile),
            locate_object(frame, self.tray, name="tray", top_quantile=c.top_quantile),
        )
        for key, body, loc in (("squeeze", self.obj, seen[0]), ("release", self.tray, seen[1])):
            off = np.array(loc.position_world_m[:2]) - np.array(self.world.pose(body)[0][:2])
            self.locating_error_mm[key] = round(1000 * float(np.linalg.norm(off)), 1)
        return seen

    def _task(self) -> tuple[bool, bool, bool, str | None]:
        """The whole task in the tongs scene: (picked the tongs, picked the object, released it,
        the failure). The robot aims at the object and the tray where its camera locates them,
        with the object's half width across the pads and its height as seen."""
        c = self.config
        self.wait(ToolPhase.APPROACH, c.settle_s)
        try:
            obj, tray = self.look()
        except LocateError:
            return False, False, False, "not_seen"
        failure = self.take_tongs()
        if failure:
            return False, False, False, failure
        failure = self.pick_with_tongs(np.array(obj.position_world_m), half_extent_along_x(obj))
        if failure:
            return True, False, False, failure
        tray_aim = np.array([tray.position_world_m[0], tray.position_world_m[1], 0.0])
        # the object stands on the table, whose top is z = 0: its height is its top's
        failure = self.release_onto(tray_aim, obj.top_z_m, c.tray_xy_m)
        if failure:
            return True, failure != "object_crushed", False, failure
        return True, True, True, None

    # -- the task's steps (the room's breakfast runs them one by one) ------------------------
    def take_tongs(self) -> str | None:
        """(a) From the approach start, pinch the tongs' arms on the rack until the policy calls
        the grasp stable; the rack lets go; hold them. None, or the failure."""
        c = self.config
        P = ToolPhase
        self._go(P.APPROACH, self.palm_grasp, c.approach_s)
        cmd = self.wait(P.GRASP_TOOL, c.grasp_timeout_s, until=lambda m: m.stable)
        if not cmd.stable:
            return "tongs_not_grasped"
        self.wait(P.GRASP_TOOL, c.grasp_settle_s)
        self.rack.release()
        self.hinge_offset = np.array(self.tongs.hinge_pose()[0]) - self.hand.position_m
        if not self._held_for(P.CARRY, c.rack_hold_s):
            return "tongs_dropped"
        return None

    def pick_with_tongs(self, aim_m: np.ndarray, half_width_m: float) -> str | None:
        """(b, c) Carry the tongs over ``aim_m`` (where the robot believes the object's centre
        is; ``half_width_m``: its half width between the pads), lower them around it, squeeze
        and lift. None, or the failure (judged from the simulation)."""
        c = self.config
        P = ToolPhase
        # the thumb holds arm "a" still and the fingers close arm "b": put the object near
        # pad "a" (straddle_gap from it), not midway
        try:
            pad_a, pad_b = self.sense_pads()
        except LocateError:
            return "not_seen"
        towards_b = (pad_b - pad_a) / np.linalg.norm(pad_b - pad_a)
        pads = pad_a + (c.straddle_gap_m + half_width_m) * towards_b - self.hand.position_m
        self._obj0 = self._object_pos()  # the judge's reference for the rise
        up = self.hand.position_m + np.array([0.0, 0.0, c.rack_clear_m])
        self._go(P.CARRY, up, c.rack_clear_s)
        above = aim_m + np.array([0.0, 0.0, c.above_object_m]) - pads
        self._go(P.CARRY, above, c.carry_s)
        self._go(P.CARRY, aim_m - pads, c.lower_s)
        if not self.tongs_in_hand():
            return "tongs_dropped"
        self.wait(P.SQUEEZE, c.squeeze_timeout_s, until=lambda m: m.stable)
        lift_goal = self.hand.position_m + np.array([0.0, 0.0, c.lift_height_m])
        self._go(P.LIFT, lift_goal, c.lift_s)
        if self.crushed:
            return "object_crushed"
        if not self.tongs_in_hand():
            return "tongs_dropped"
        if self._object_pos()[2] - self._obj0[2] < c.picked_rise_m:
            return "object_not_gripped"
        # where the robot believes the object hangs in the tongs: where it aimed it (the judge
        # keeps where it truly hangs)
        self.carried = pads
        self._carried_true = self._object_pos() - self.hand.position_m
        return None

    def carried_lost(self) -> bool:
        """The judge: the object moved more than ``lost_distance_m`` in the tongs."""
        now = self._object_pos() - self.hand.position_m
        return bool(np.linalg.norm(now - self._carried_true) > self.config.lost_distance_m)

    def move_over(self, xy_m: np.ndarray, duration_s: float | None = None) -> None:
        """Carry the tongs (and what they hold) until it hangs over ``xy_m``, at this height."""
        c = self.config
        z = self.hand.position_m[2] + self.carried[2]
        over = np.array([xy_m[0], xy_m[1], z]) - self.carried
        self._go(ToolPhase.MOVE, over, c.move_s if duration_s is None else duration_s)

    def release_onto(
        self, tray_aim_m: np.ndarray, object_height_m: float, tray_xy_m: tuple[float, float]
    ) -> str | None:
        """(d) Over the tray the robot aims at (``tray_aim_m``: its centre, floor at
        ``tray_aim_m[2]`` above the tray's own), lower the object (``object_height_m`` tall the
        robot believes) onto it, release it with the policy's rule while keeping the tongs,
        and raise the hand. None, or the failure; judged against the true tray at
        ``tray_xy_m``."""
        c = self.config
        P = ToolPhase
        self.move_over(tray_aim_m[:2])
        tray_c = self.tray_config
        place_z = tray_c.floor_top_m + object_height_m / 2 + c.place_clearance_m
        if self.tongs_in_hand() and not self.carried_lost():
            place = np.array([tray_aim_m[0], tray_aim_m[1], place_z + tray_aim_m[2]])
            self._go(P.MOVE, place - self.carried, c.place_s)
        if self.crushed:
            return "object_crushed"
        if not self.tongs_in_hand():
            return "tongs_dropped"
        if self.carried_lost() or self.pad_force <= 0.0:
            return "object_dropped"
        self.wait(P.RELEASE, c.release_timeout_s, until=lambda m: m.released)
        held = self._held_for(P.HOLD, c.hold_s)
        retreat = self.hand.position_m + np.array([0.0, 0.0, c.retreat_height_m])
        self._go(P.HOLD, retreat, c.retreat_s)
        held = held and self._held_for(P.HOLD, 0.2)
        if self.crushed:
            return "object_crushed"
        if not held:
            return "tongs_dropped"
        pos = self._object_pos()
        true_z = tray_c.floor_top_m + self.spec.extents_m[2] / 2
        if pos[2] > true_z + c.place_clearance_m + 0.02 or self.pad_force > 0.0:
            return "not_released"
        half = np.array(tray_c.size_m) / 2
        inside = np.all(np.abs(pos[:2] - np.array(tray_xy_m)) <= half)
        if not inside or pos[2] < tray_c.floor_top_m:
            return "missed_tray"
        return None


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
