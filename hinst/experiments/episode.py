"""The one episode core: the 50 Hz tick and the arm's motions, shared by every episode (the
pickup, the tongs task, the room's service).

A tick (paper Fig. 3A, "the closed-loop control operates at a frequency of 50 Hz"):

1. **sense**: each fingertip's normal force and slip speed over the last tick, through the
   tactile sensor model, into volts;
2. **decide**: the controller (or tool policy) gets what the robot senses and returns a
   :class:`hinst.instinct.GripCommand`, the only thing an episode reads from it;
3. **apply**: the command's closure picks the finger targets, its gain ``kp`` the grip;
4. **physics**: the tick's physics steps (four at 200 Hz), the hand's mount moved along the
   current motion each step, the hand's normal force on the episode's *target* body summed.

Motions (:meth:`Episode.move`, :meth:`Episode.wait`, :meth:`Episode.open_and_rise`) move the mount
along minimum-jerk paths; a *gated* move waits while the controller does not call the grasp
stable ("moving with tactile feedback").

:class:`ObjectWatch` is the judge's per-tick look at the ground truth of one held object (grip
force, crushing, contact lost, how far it moved in the hand, how high it rose). Only the judge
reads it; what the robot does depends on the command alone.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from hinst.geometry import (
    axis_angle_matrix,
    matrix_from_quaternion,
    matrix_to_quaternion,
    min_jerk,
    slerp,
)
from hinst.instinct import GripCommand


class Episode:
    """Base of every episode: needs ``world``, ``hand``, ``sensor``, ``controller`` (anything with
    ``update(reading) -> GripCommand``) and ``target`` (the body whose grip force is summed);
    subclasses say how a reading is made and where a closure puts the fingers, and may watch
    each tick."""

    tick_s: float = 0.02
    max_wait_s: float = 4.0
    # a gated move held by a grasp that was not stable resumes once it has been stable this
    # long (0: at once); a move that starts with a stable grasp starts at once
    resume_after_stable_s: float = 0.0

    def start_clock(self) -> None:
        self.t = 0.0
        self.tick = 0
        self.control_s = 0.0
        self.sensor_s = 0.0
        self.force_on_target_n = 0.0

    # -- what a subclass provides --------------------------------------------------------------
    def reading(self, phase, pressure_v, interface_v):
        """The controller's input for this tick (e.g. a :class:`TactileReading`)."""
        raise NotImplementedError

    def finger_targets(self, closure: float) -> list[float]:
        """The 16 joint targets for a finger closure (0 open .. 1 closed)."""
        raise NotImplementedError

    def before_physics_step(self) -> None:
        """Called before every physics step (e.g. a tool's spring torques)."""

    def after_tick(self, phase, fingers, pressure_v, interface_v, cmd: GripCommand) -> None:
        """Called once a tick, after the physics (bookkeeping, the judge's watch, traces)."""

    # -- the tick ------------------------------------------------------------------------------
    @property
    def substeps(self) -> int:
        return max(1, round(self.tick_s / self.world.config.dt_s))

    def step_tick(
        self,
        phase,
        mount_at: Callable[[float], tuple] | None = None,
        orient_at: Callable[[float], tuple] | None = None,
    ) -> GripCommand:
        """One 20 ms tick: sense, decide, apply, physics; ``mount_at(substep_fraction)`` moves
        the hand during the tick (and ``orient_at(substep_fraction)`` turns it)."""
        hand = self.hand
        fingers = hand.read_fingers()
        t0 = time.perf_counter()
        p_v, i_v = self.sensor.read(fingers)
        t1 = time.perf_counter()
        cmd = self.controller.update(self.reading(phase, p_v, i_v))
        self.sensor_s += t1 - t0  # the simulated sensor hardware
        self.control_s += time.perf_counter() - t1  # sensor reading to command
        hand.set_grip(self.finger_targets(cmd.closure), cmd.kp_nm_per_rad)
        n = self.substeps
        world, target = self.world, self.target
        force = 0.0
        for k in range(n):
            if mount_at is not None:
                f = (k + 1) / n
                hand.set_mount(mount_at(f), hand.orientation if orient_at is None else orient_at(f))
            hand.apply_servo()
            self.before_physics_step()
            world.step()
            force += hand.accumulate_contacts(target)
        self.force_on_target_n = force / n
        self.after_tick(phase, fingers, p_v, i_v, cmd)
        self.t += self.tick_s
        self.tick += 1
        return cmd

    # -- motions -------------------------------------------------------------------------------
    def wait(self, phase, duration_s: float, until=None) -> GripCommand:
        """Tick in ``phase`` for ``duration_s`` (at least one tick), or until ``until(cmd)``."""
        cmd = None
        for _ in range(max(1, round(duration_s / self.tick_s))):
            cmd = self.step_tick(phase)
            if until is not None and until(cmd):
                break
        return cmd

    def move(
        self,
        phase,
        goal,
        duration_s: float,
        gated: bool = True,
        until=None,
        on_progress: Callable[[float, float], None] | None = None,
        whole_ticks: bool = False,
        far: tuple[object, float] | None = None,
        pivot: tuple[Any, Any, float] | None = None,
    ) -> GripCommand:
        """Move the mount to ``goal`` along a minimum-jerk path in ``duration_s``; a gated move
        makes no progress while the last command was not stable (at most ``max_wait_s`` of
        waiting in all), and, once held so, until the grasp has been stable for
        ``resume_after_stable_s``. Stops early when ``until(cmd)`` is true.
        ``on_progress(p0, p1)`` is called before each tick with the path fraction it covers.
        ``whole_ticks``: an ungated move in exactly ``round(duration_s / tick_s)`` ticks, tick
        ``i`` ending at fraction ``(i + 1) / n`` (else each moving tick adds
        ``tick_s / duration_s``). ``far``:
        ``(phase, distance_m)``, a tick that ends farther than ``distance_m`` from the goal runs
        in that phase instead (a lowering that is transport until it nears the surface).
        ``pivot``: ``(centre_m, axis, angle_rad)``: instead of the straight line, turn the hand
        (its position and orientation, and so whatever it holds rigidly) by ``angle_rad`` about
        the world ``axis`` through ``centre_m``; ``goal`` is where that ends (``pivoted``).
        Returns the last command; ``move_stalled`` says afterwards whether a gated move ran out
        of waiting short of its goal (the robot knows: its arm did not get there)."""
        start = self.hand.position_m.copy()
        orient = None
        if pivot is not None:
            centre, axis, angle = np.asarray(pivot[0], float), np.asarray(pivot[1], float), pivot[2]
            r0 = matrix_from_quaternion(self.hand.orientation)
            arm = start - centre
            # a path fraction and its rotation: a physics step's position and turn share it
            turned = [None, None]

            def rotation(m):
                if turned[0] != m:
                    turned[0], turned[1] = m, axis_angle_matrix(axis, angle * m)
                return turned[1]

            def orient(f, p0, p1):
                return matrix_to_quaternion(rotation(min_jerk(p0 + (p1 - p0) * f)) @ r0)

        goal = np.asarray(goal, float)
        sx, sy, sz = (float(v) for v in start)  # plain floats: this runs every physics step
        dx, dy, dz = (float(v) for v in goal - start)
        progress = 0.0
        step = self.tick_s / duration_s
        n = max(1, round(duration_s / self.tick_s))
        cmd = None
        budget = n if whole_ticks else round((duration_s + self.max_wait_s) / self.tick_s)
        length = math.sqrt(dx * dx + dy * dy + dz * dz)
        self.move_stalled = False
        resume_ticks = round(self.resume_after_stable_s / self.tick_s)
        stable_run = resume_ticks  # a move starts at once if the grasp is stable
        for i in range(budget):
            if cmd is not None:
                stable_run = stable_run + 1 if cmd.stable else 0
            moving = not gated or cmd is None or (cmd.stable and stable_run >= resume_ticks)
            p0 = progress
            if whole_ticks:
                p0, p1 = i / n, (i + 1) / n
            else:
                p1 = min(1.0, progress + step) if moving else progress

            def at(f, p0=p0, p1=p1):
                m = min_jerk(p0 + (p1 - p0) * f)
                if orient is not None:
                    return tuple(centre + rotation(m) @ arm)
                return (sx + dx * m, sy + dy * m, sz + dz * m)

            if on_progress is not None:
                on_progress(p0, p1)
            tick_phase = phase
            if far is not None and (1.0 - min_jerk(p1)) * length > far[1]:
                tick_phase = far[0]
            turn = None if orient is None else (lambda f, p0=p0, p1=p1: orient(f, p0, p1))
            cmd = self.step_tick(tick_phase, at, turn)
            progress = p1
            if until is not None and until(cmd):
                return cmd
            if progress >= 1.0:
                return cmd
        self.move_stalled = progress < 1.0
        return cmd

    def turn(self, phase, orientation_xyzw, duration_s: float) -> None:
        """Turn the wrist in place to ``orientation_xyzw`` along a slerp (in the air)."""
        q0 = np.array(self.hand.orientation)
        q1 = np.array(orientation_xyzw)
        if float(abs(np.dot(q0, q1))) > 1.0 - 1e-9:
            return
        n = max(1, round(duration_s / self.tick_s))
        here = self.hand.position_m.copy()
        for k in range(1, n + 1):
            self.hand.orientation = tuple(float(v) for v in slerp(q0, q1, k / n))
            self.step_tick(phase, lambda f, h=here: h)

    def open_and_rise(
        self, phase, direction, distance_m: float, duration_s: float, open_s: float = 0.2
    ) -> None:
        """Let go (``open_s`` in ``phase``, which opens the hand), then back off along
        ``direction`` by ``distance_m``."""
        self.wait(phase, open_s)
        back = self.hand.position_m + distance_m * np.asarray(direction, float)
        self.move(phase, back, duration_s, gated=False)


class ObjectWatch:
    """The ground truth of one manipulated object, tick by tick, for the judge.

    ``grip_n``: the hand's summed normal force on it this tick (mean over the physics steps);
    ``peak_grip_n``; ``peak_dent_m``: the deepest a fingertip pressed into it (a compliant
    object's dent); ``crushed``: the squeeze (half the summed opposed forces) exceeded
    ``crush_force_n``; ``untouched_ticks``: ticks in a row with no hand contact; ``rise_m`` /
    ``max_rise_m``: height above where it started; ``offset_m``: its centre relative to the
    palm (in the palm's frame), against ``reference_offset_m`` set when the grasp was made.
    """

    def __init__(self, world, body: int, crush_force_n: float | None) -> None:
        self.world = world
        self.body = body
        self.crush_force_n = crush_force_n
        self.grip_n = 0.0
        self.peak_grip_n = 0.0
        self.peak_dent_m = 0.0
        self.crushed = False
        self.reset_attempt(0.0)

    def reset_attempt(self, z_start_m: float) -> None:
        self.attempt_peak_grip_n = 0.0
        self.z_start_m = z_start_m
        self.max_rise_m = 0.0
        self.untouched_ticks = 0
        self.reference_offset_m: np.ndarray | None = None
        self._reference_turn: np.ndarray | None = None

    def in_hand(self, palm_m: np.ndarray, palm_xyzw) -> tuple[np.ndarray, np.ndarray]:
        """Where the object sits in the hand now: its offset to the palm and its rotation, both
        in the palm's frame."""
        turn = matrix_from_quaternion(palm_xyzw).T @ self.world.rotation(self.body)
        return self.offset(palm_m, palm_xyzw), turn

    def sitting_at(self, palm_m: np.ndarray, palm_xyzw) -> np.ndarray:
        """Where the object's centre would be with the palm at ``palm_m``, turned so, and the
        object sitting in it as when the grasp was made."""
        return palm_m + matrix_from_quaternion(palm_xyzw) @ self.reference_offset_m

    def grasp_made(self, palm_m: np.ndarray, palm_xyzw) -> None:
        """Remember where the object sits in the hand now (its offset and turn to the palm)."""
        self.reference_offset_m, self._reference_turn = self.in_hand(palm_m, palm_xyzw)

    def motion_since(self, then, palm_m: np.ndarray, palm_xyzw) -> tuple[float, float]:
        """How far (m) and by what angle (degrees) the object has moved in the hand since
        ``then`` (an :meth:`in_hand` of earlier)."""
        offset, turn = self.in_hand(palm_m, palm_xyzw)
        slide = float(np.linalg.norm(offset - then[0]))
        rel = then[1].T @ turn
        cos = max(-1.0, min(1.0, (float(np.trace(rel)) - 1.0) / 2.0))
        return slide, math.degrees(math.acos(cos))

    def in_hand_motion(self, palm_m: np.ndarray, palm_xyzw) -> tuple[float, float]:
        """How far (m) and by what angle (degrees) the object has moved in the hand since
        :meth:`grasp_made`: a steady grasp neither creeps nor twists."""
        then = (self.reference_offset_m, self._reference_turn)
        return self.motion_since(then, palm_m, palm_xyzw)

    def on_tick(self, grip_n: float, dent_m: float = 0.0) -> None:
        self.grip_n = grip_n
        if grip_n > self.peak_grip_n:
            self.peak_grip_n = grip_n
        if dent_m > self.peak_dent_m:
            self.peak_dent_m = dent_m
        crush = self.crush_force_n
        if crush is not None and grip_n / 2.0 > crush:
            self.crushed = True
        self.attempt_peak_grip_n = max(self.attempt_peak_grip_n, grip_n)

    def position(self) -> np.ndarray:
        return np.array(self.world.pose(self.body)[0])

    def offset(self, palm_m: np.ndarray, palm_xyzw) -> np.ndarray:
        """The object's centre from the palm, in the palm's frame."""
        return matrix_from_quaternion(palm_xyzw).T @ (self.position() - palm_m)

    def held_check(self, palm_m: np.ndarray, palm_xyzw, lost_distance_m: float) -> tuple[bool, int]:
        """Update the rise and the untouched count; returns (moved more than
        ``lost_distance_m`` in the hand, ticks in a row without contact)."""
        off = self.offset(palm_m, palm_xyzw)
        rise = self.world.pose(self.body)[0][2] - self.z_start_m
        self.max_rise_m = max(self.max_rise_m, rise)
        self.untouched_ticks = self.untouched_ticks + 1 if self.grip_n <= 0.0 else 0
        far = np.linalg.norm(off - self.reference_offset_m) > lost_distance_m
        return bool(far), self.untouched_ticks
