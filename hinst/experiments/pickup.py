"""One pick-up episode (paper Fig. 4; "Grasping Experiment"): approach, close, lift 10 cm, carry
sideways, hold, set down, release, retreat, with any grip controller.

The task layer here moves the hand's mount along minimum-jerk segments; the controller decides
the grip every 20 ms from the fingertip sensors. A controller's ``stable`` flag gates the arm:
while the grasp is not stable the arm waits ("moving with tactile feedback"); the fixed-force
baseline always reports stable once it has closed.

Outcome (decided from the simulation, never from the controller's belief):

* ``crushed``: the squeeze on the object exceeded its ``crush_force_n`` at any time. The grip
  force ``F`` is the sum of the hand's normal forces on the object (mean over a 20 ms tick); in
  the opposed grasp (fingers against thumb) the squeeze pressing the two sides together is F / 2.
* ``not_lifted``: the grasp never became stable, or the object never rose 2 cm.
* ``slipped``: it rose but slid out (or ended the hold less than 5 cm up, or touching the
  table) while lifting, holding or lowering.
* ``dropped``: it was lost while being carried sideways, or set down more than 4 cm from the
  set-down point (it moved in the hand, or was dragged on release).
* ``toppled``: set down on another face (fell over, or was stood on its edge).
* ``not_released``: still in the hand after the retreat: it presses on the hand, or its centre is
  higher than it could rest on any face.
* ``fell_off_table``: set down, then its centre lay below the table's top (it fell off the
  table, or hangs from its edge: an object picked at the edge is set down overhanging it); or,
  never lifted, it ended an attempt more than 2 cm below the table's top (the edge grasp's
  push tipped it over the edge, or a failed grasp knocked it off).
* success: none of these, and it rests on the table within 4 cm of the set-down point.

"Lost" means the hand no longer touches the object for 60 ms (three ticks), or its centre moved
more than 6 cm from where the hand carries it (its offset to the palm when the grasp was made);
an object that slides a little and is caught again is still held. Hinst retries after a failure
it perceives itself (unexpected no contact, or no stable grasp in time), up to ``max_tries``
attempts; a crushed object ends the episode (the judge's), and so does a retry whose camera,
with the hand moved out of its way, no longer sees the object on the table
(:func:`hinst.grasp.seen_on_the_table`; no attempt is made on an old view). Whether to retry is
the robot's decision, from what it sees: no true pose enters it.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from hinst.controllers import GripController
from hinst.experiments.episode import Episode, ObjectWatch
from hinst.geometry import pivoted
from hinst.grasp import Grasp, GraspConfig, choose_grasp, seen_on_the_table
from hinst.instinct import GripCommand, Phase, TactileReading
from hinst.objects import ObjectSpec
from hinst.perception import DepthNoise, Located, LocateError, add_depth_noise, locate_object
from hinst.sensor import SensorConfig, TactileSensor

FAILURE_MODES = (
    "not_lifted",
    "slipped",
    "dropped",
    "crushed",
    "disturbed",
    "toppled",
    "not_released",
    "fell_off_table",
)


TIP_AXIS = (0.0, -1.0, 0.0)  # the edge grasp tips up about the table's edge (along y), +x rising


@dataclass(frozen=True)
class PickupConfig:
    """The task's timing and geometry (seconds, metres)."""

    tick_s: float = 0.02
    settle_s: float = 0.2
    approach_s: float = 0.7
    grasp_timeout_s: float = 2.5
    max_wait_s: float = 4.0  # a gated move may wait this long in all for a stable grasp
    # the fingertip pinch's gated moves (the lift, the carry), once held by a grasp that was not
    # stable, resume only when it has been stable this long: Hinst's reference window reaches
    # 0.4 s back (as settle_after_grasp_s), and until it is past the grip raise that made the
    # grasp stable, the pressure reads as rising and hides a slip from the vote (see
    # hinst.experiments.episode.Episode.move); 0: at once, as every other grasp kind
    fingertip_resume_after_stable_s: float = 0.4
    settle_after_grasp_s: float = 0.4  # hold still once stable, so the 0.4 s reference is of it
    lift_height_m: float = 0.10
    # an object pinched at its edge (the edge grasp) that reaches further beyond the pinch than
    # the lift's height (``Grasp.hang_m``, perceived) is first tipped up about its far edge on
    # the table, the hand turning with it, until it hangs from the pinch (tip_up_rad), in
    # tip_up_s; and tipped back down about its lower edge once set down, before the release. A
    # pinch holds no torque about its own line (two opposed fingertips on a book's edge): lifted
    # level, a book swung down about it (the notebook, seed 0, 50 degrees), and at 10 cm its far
    # end stayed on the table (seed 9). A shorter object clears the table however it swings
    tip_up_rad: float = math.pi / 2
    tip_up_s: float = 1.5
    liftoff_height_m: float = 0.015  # the first of it slowly, while the weight comes on the grip
    liftoff_s: float = 0.6
    lift_s: float = 0.7
    carry_distance_m: float = 0.25
    # the set-down point stays this far inside the table's far edge (about the largest object's
    # half-length and the place tolerance): a retry of an object that rolled far along +y
    # carries it along -y instead, rather than setting it down past the edge
    place_margin_m: float = 0.10
    carry_s: float = 1.2  # minimum jerk: peak acceleration 5.77 d / T^2 = 1.0 m/s^2
    hold_s: float = 0.5
    place_s: float = 0.8
    # the place's lowering is transport (Phase.CARRY: a negative change is a slip, answered by a
    # firmer grip) until the palm is within touchdown_window_m of its set-down height; only
    # there is the first negative change the touchdown. Starting down, the arm's acceleration
    # takes load off the grip as a touchdown does (a thumb under an edge-grasped book): with
    # the touchdown read anywhere in the lowering, objects were let go centimetres above the
    # table (README, "Our choices"). The lowering's minimum-jerk path decelerates over its last
    # 4.85 cm, which loads the grip instead
    touchdown_window_m: float = 0.04
    release_timeout_s: float = 1.5
    retreat_s: float = 0.4
    edge_drop_m: float = 0.03  # the edge grasp's retreat first drops this far (see _open_and_rise)
    max_tries: int = 3
    turn_s: float = 0.4  # the wrist turns between grasps in this long
    push_speed_m_s: float = 0.2  # a flat object is pushed to the table's edge at this speed
    position_jitter_m: float = 0.01  # object start position varies this much per trial
    # the RGB-D camera the grasp is planned from (metres): on the robot, 0.9 m above the table
    camera_position_m: tuple[float, float, float] = (-0.5, 0.0, 0.9)
    camera_target_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    depth_noise: DepthNoise = DepthNoise()
    top_quantile: float = 0.99  # the object's top: this quantile of its points' heights
    # before a retry the robot looks until the object lies still (a dropped ball rolls on):
    # frames look_interval_s apart until two place it within still_tolerance_m, up to max_look_s
    look_interval_s: float = 0.2
    still_tolerance_m: float = 0.005
    max_look_s: float = 2.0
    # ...with the hand first out of the camera's line of sight: up to look_clearance_m over the
    # object's top (at least look_height_m above the table), then look_aside_m beyond where
    # the camera last saw it, away from the camera (along +x), each in look_aside_s. Looking
    # past the hand, a retry was planned from the last view of a ball the first attempt had
    # knocked 3 cm away (the hand hid it)
    look_aside_m: float = 0.25
    look_height_m: float = 0.30
    look_clearance_m: float = 0.25
    look_aside_s: float = 0.5
    lost_distance_m: float = 0.06
    lost_ticks: int = 3
    min_lift_m: float = 0.02
    held_lift_m: float = 0.05
    place_tolerance_m: float = 0.04
    push_force_n: float = 0.0  # fault study: shove the object sideways halfway through the carry
    push_duration_s: float = 0.1
    # the disturbance check of public dexterous-grasp benchmarks (DexGraspBench / BODex: a force
    # of 10 N per kg of its mass m (10 m newtons), about its weight, along +x, -x, +y, -y, +z,
    # -z in turn, failed if the object moves more than 5 cm or turns more than 15 degrees;
    # data/sources/hand_and_benchmarks.md): after the hold, here with gravity on and on the same
    # grasp, each push for disturb_push_s
    disturb: bool = False
    disturb_force_per_mass_n_per_kg: float = 10.0
    disturb_push_s: float = 1.0
    disturb_limit_m: float = 0.05
    disturb_limit_deg: float = 15.0
    grasp: GraspConfig = GraspConfig()
    sensor: SensorConfig = SensorConfig()

    def __post_init__(self) -> None:
        if self.max_tries < 1:
            raise ValueError("PickupConfig.max_tries must be >= 1")


@dataclass
class TryRecord:
    kp_initial_nm_per_rad: float
    outcome: str  # "success" or a failure mode
    perceived_failure: bool
    phase_lost: str | None
    peak_grip_force_n: float
    lift_m: float
    hold_slide_m: float | None = None  # the object's move in the hand, grasp to end of hold
    hold_turn_deg: float | None = None  # ... and its turn (ground truth; None if not held)
    grasp: dict = field(default_factory=dict)  # the grasp used: type, shape class, extents seen
    tipped_up: bool = False  # an edge grasp's object tipped up to hang (PickupConfig.tip_up_rad)


@dataclass
class PickupResult:
    object: str
    controller: str
    seed: int
    success: bool
    failure: str | None
    duration_s: float
    peak_grip_force_n: float
    retries: int
    min_grip_force_n: float
    tries: list[TryRecord] = field(default_factory=list)
    peak_dent_m: float = 0.0  # the deepest a fingertip pressed into the object
    crush_force_n: float | None = None  # the object's damage limit (for the squeeze ratio)
    # the push fault: the hand's summed normal force on the object in the tick before the shove
    # (the trial's last push, a retry's if a retry's carry reached it; None if no carry did)
    push_grip_force_n: float | None = None

    @property
    def grasp(self) -> dict:
        """The last attempt's grasp: type, shape class and the extents the camera saw."""
        return self.tries[-1].grasp if self.tries else {}

    @property
    def hold_slide_m(self) -> float | None:
        return self.tries[-1].hold_slide_m if self.tries else None

    @property
    def hold_turn_deg(self) -> float | None:
        return self.tries[-1].hold_turn_deg if self.tries else None

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["tries"] = [asdict(t) for t in self.tries]
        d["grasp"] = self.grasp
        return d


class Trace:
    """Per-tick record, four fingers per tick, kept as columns."""

    COLUMNS = (
        "t_s",
        "try",
        "phase",
        "finger",
        "pressure_v",
        "interface_v",
        "normal_force_n",
        "slip_speed_m_s",
        "indentation_m",
        "change",
        "vote",
        "grasp_state",
        "kp_nm_per_rad",
        "closure",
        "grip_force_n",
        "deformation_m",
        "object_z_m",
    )
    FINGERS = ("index", "middle", "ring", "thumb")

    def __init__(self) -> None:
        self.cols: dict[str, list] = {c: [] for c in self.COLUMNS}

    def add(self, t, attempt, phase, p_v, i_v, contacts, cmd, grip, obj_z) -> None:
        c = self.cols
        dent = max(f.indentation_m for f in contacts)  # the object's deepest dent this tick
        for k in range(4):
            c["t_s"].append(t)
            c["try"].append(attempt)
            c["phase"].append(phase.value)
            c["finger"].append(self.FINGERS[k])
            c["pressure_v"].append(p_v[k])
            c["interface_v"].append(i_v[k])
            c["normal_force_n"].append(contacts[k].normal_force_n)
            c["slip_speed_m_s"].append(contacts[k].slip_speed_m_s)
            c["indentation_m"].append(contacts[k].indentation_m)
            c["change"].append(cmd.changes[k])
            c["vote"].append(cmd.vote)
            c["grasp_state"].append(cmd.state.name.lower())
            c["kp_nm_per_rad"].append(cmd.kp_nm_per_rad)
            c["closure"].append(cmd.closure)
            c["grip_force_n"].append(grip)
            c["deformation_m"].append(dent)
            c["object_z_m"].append(obj_z)

    def to_frame(self):
        import pandas as pd

        return pd.DataFrame(self.cols)


class _Video:
    def __init__(self, path: Path, every_ticks: int, size=(480, 360)) -> None:
        import cv2

        self.path = Path(path)
        self.every = every_ticks
        self.size = size
        fps = 1.0 / (0.02 * every_ticks)
        self.writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), fps, size)
        if not self.writer.isOpened():
            raise OSError(f"cannot write video file {path}")

    def frame(self, world, tick: int, target) -> None:
        if tick % self.every:
            return
        from hinst.sim.camera import render_rgb

        rgb = render_rgb(world, target, self.size)
        self.writer.write(rgb[:, :, ::-1].copy())

    def close(self) -> None:
        self.writer.release()


class PickupEpisode(Episode):
    """Runs one pickup of ``spec`` with ``controller``; seeded start pose and sensor noise."""

    def __init__(
        self,
        spec: ObjectSpec,
        controller: GripController,
        seed: int = 0,
        config: PickupConfig | None = None,
        world=None,
        trace: bool = False,
        video: Path | None = None,
        video_every_ticks: int = 3,
    ) -> None:
        from hinst.sim.world import World

        self.spec = spec
        self.controller = controller
        self.seed = int(seed)
        self.config = config or PickupConfig()
        self.tick_s = self.config.tick_s
        self.max_wait_s = self.config.max_wait_s
        self.rng = np.random.default_rng(self.seed)
        self._own_world = world is None
        self.world = world or World()
        self.trace = Trace() if trace else None
        self._video_path = video
        self._video_every = video_every_ticks
        self.video = None
        self._let_go_of: Grasp | None = None  # the grasp the hand is letting go of
        # tipped up (the edge grasp): the object's lower edge from the hand, else None
        self._tip_arm_m: np.ndarray | None = None
        self._tipped = False  # this attempt tipped its object up (the record says so)

    # -- the episode -------------------------------------------------------------------------
    def run(self) -> PickupResult:
        from hinst.sim.bodies import build_object
        from hinst.sim.hand import SimHand

        c = self.config
        rng = self.rng
        w = self.world
        w.reset()
        jitter = rng.uniform(-c.position_jitter_m, c.position_jitter_m, size=2)
        yaw = float(rng.uniform(-math.pi, math.pi)) if self.spec.shape != "sphere" else 0.0
        self.obj = build_object(w, self.spec, (float(jitter[0]), float(jitter[1])), yaw)
        self.target = self.obj
        self.watch = ObjectWatch(w, self.obj, self.spec.crush_force_n)
        self.view: Located | None = None
        sensor_seed = int(rng.integers(2**31))
        self.sensor = TactileSensor(c.sensor, seed=sensor_seed)
        self.controller.reset()
        grasp = self._choose_grasp()
        self._grasp = grasp
        self.hand = SimHand(
            w,
            grasp.palm_backed_off(c.grasp.approach_height_m),
            grasp.palm_orientation_xyzw,
            np.array(grasp.q_open),
        )
        self.video = _Video(self._video_path, self._video_every) if self._video_path else None
        self.start_clock()
        self.attempt = 0
        self._push_grip_n: float | None = None
        try:
            self._settle()
            tries = self._attempts(grasp)
        finally:
            if self.video:
                self.video.close()
            if self._own_world:
                w.close()
        last = tries[-1]
        return PickupResult(
            object=self.spec.name,
            controller=self.controller.name,
            seed=self.seed,
            success=last.outcome == "success",
            failure=None if last.outcome == "success" else last.outcome,
            duration_s=round(self.t, 3),
            peak_grip_force_n=round(self.watch.peak_grip_n, 3),
            retries=len(tries) - 1,
            min_grip_force_n=round(self.spec.min_grip_force_n(), 3),
            tries=tries,
            peak_dent_m=round(self.watch.peak_dent_m, 5),
            crush_force_n=self.spec.crush_force_n,
            push_grip_force_n=self._push_grip_n,
        )

    def _attempts(self, grasp: Grasp) -> list[TryRecord]:
        """Attempt the task until it succeeds, fails unperceived, or the tries run out; after a
        perceived failure the controller retries (Hinst: initial Kp and step +20 %) with the
        firmer grasp (:func:`hinst.grasp.grasp_kind`). If the first try pinched a box from above
        with the thumb held at the touch, the last try closes that pinch with the thumb's full
        push instead (:func:`hinst.grasp.choose_grasp`'s ``thumb_push``): each close holds boxes
        the other drops (a thin long box slips out of the one held at the touch)."""
        tries: list[TryRecord] = []
        first_at_touch = grasp.thumb_at_touch
        while True:
            record = self._attempt(grasp)
            if record.outcome == "not_lifted" and self._object_off_table():
                # never lifted, and it ended the attempt off the table (a box the edge grasp's
                # push tipped over the edge, one knocked off): that is how it was lost
                record = replace(record, outcome="fell_off_table")
            tries.append(record)
            if record.outcome == "success" or not record.perceived_failure:
                break
            if record.outcome == "crushed":  # the judge's: nothing left worth picking
                break
            if len(tries) >= self.config.max_tries:
                break
            self.controller.retry()
            self.attempt += 1
            self._out_of_view()
            self._look_until_still()
            push = first_at_touch and len(tries) + 1 == self.config.max_tries
            try:  # a firmer grasp kind may serve better, or the thumb's push (see above)
                grasp = self._choose_grasp(
                    firmer=not push, thumb_push=push, last_view_if_hidden=False
                )
            except LocateError:
                # the hand is out of the camera's way and the object is not on the table in
                # view (it fell off while the hand backed away): nothing to retry on
                break
            if not seen_on_the_table(self.view, self.config.grasp):
                break  # the camera sees its middle beyond the table's edge
            self._over(grasp)
            self._reapproach(grasp)
        return tries

    def locate(self) -> Located:
        """Visual locating: an RGB-D frame from the robot's camera, with the camera's noise, and
        the object's position, extents, yaw and shape class from its points (the segmentation
        mask names the object's pixels: the stand-in for the paper's VLM)."""
        from hinst.sim.rgbd import RGBDCamera, render

        c = self.config
        camera = RGBDCamera(position_m=c.camera_position_m, target_m=c.camera_target_m)
        frame = add_depth_noise(render(self.world, camera), c.depth_noise, self.rng)
        return locate_object(frame, self.obj, name=self.spec.name, top_quantile=c.top_quantile)

    def _out_of_view(self) -> None:
        """Move the hand out of the camera's line of sight to the object: straight up to
        ``look_clearance_m`` over its top as last seen (so it passes over it), then beyond
        where the camera last saw it, on the side away from the camera (``look_aside_m`` along
        +x; the camera looks down from -x)."""
        c = self.config
        x, y = self.view.position_world_m[0], self.view.position_world_m[1]
        z = max(c.look_height_m, self.view.extents_m[2] + c.look_clearance_m)
        up = self.hand.position_m.copy()
        up[2] = max(up[2], z)
        self.move(Phase.APPROACH, up, c.look_aside_s, gated=False)
        self.move(
            Phase.APPROACH, np.array([x + c.look_aside_m, y, up[2]]), c.look_aside_s, gated=False
        )

    def _over(self, grasp: Grasp) -> None:
        """From out of the camera's view, at the same height, over the start of ``grasp``'s
        approach (so that :meth:`_reapproach` comes down to it, not across the object)."""
        start = grasp.palm_backed_off(self.config.grasp.approach_height_m)
        goal = np.array([start[0], start[1], max(self.hand.position_m[2], start[2])])
        self.move(Phase.APPROACH, goal, self.config.look_aside_s, gated=False)

    def _look_until_still(self) -> None:
        """Frames ``look_interval_s`` apart (the hand keeps still, open) until two of them place
        the object within ``still_tolerance_m`` of each other, or ``max_look_s`` has passed."""
        c = self.config
        try:
            seen = self.locate()
        except LocateError:
            return
        t_end = self.t + c.max_look_s
        while self.t < t_end:
            self.wait(Phase.APPROACH, c.look_interval_s)
            try:
                now = self.locate()
            except LocateError:
                return
            a, b = seen.position_world_m, now.position_world_m
            seen = now
            if math.hypot(a[0] - b[0], a[1] - b[1]) <= c.still_tolerance_m:
                return

    def _choose_grasp(
        self, firmer: bool = False, last_view_if_hidden: bool = True, thumb_push: bool = False
    ) -> Grasp:
        """The grasp for what the camera sees now; if the object is hidden, the grasp for the
        last view (``last_view_if_hidden``, when there is one) or :class:`LocateError`."""
        try:
            self.view = self.locate()
        except LocateError:
            if not last_view_if_hidden or getattr(self, "view", None) is None:
                raise
        return choose_grasp(self.view, self.config.grasp, firmer=firmer, thumb_push=thumb_push)

    # -- the tick (see hinst.experiments.episode) --------------------------------------------
    def reading(self, phase, pressure_v, interface_v) -> TactileReading:
        return TactileReading(self.t, pressure_v, interface_v, phase)

    def finger_targets(self, closure: float) -> list[float]:
        if self._grasp is None:  # parked between tasks: the open fingers stay open
            return list(self._parked_q)
        g = self._grasp
        letting_go = g is self._let_go_of and g.q_release is not None
        qo, qc = (g.q_release if letting_go else g.q_open), g.q_close
        return [a + closure * (b - a) for a, b in zip(qo, qc, strict=True)]

    def after_tick(self, phase, fingers, pressure_v, interface_v, cmd: GripCommand) -> None:
        grip = self.force_on_target_n
        self.watch.on_tick(grip, max(f.indentation_m for f in fingers))
        if self._attempt_kp is None:
            self._attempt_kp = cmd.kp_nm_per_rad
        if self.trace is not None:
            z = self.world.pose(self.obj)[0][2]
            self.trace.add(
                self.t, self.attempt, phase, pressure_v, interface_v, fingers, cmd, grip, z
            )
        if self.video is not None:
            self.video.frame(self.world, self.tick, self._camera_target)

    def _settle(self) -> None:
        c = self.config
        obj = self.world.pose(self.obj)[0]
        self._camera_target = (obj[0], obj[1] + c.carry_distance_m / 2, 0.06)
        self._attempt_kp = None
        for _ in range(round(c.settle_s / c.tick_s)):
            self.step_tick(Phase.APPROACH)

    # -- one attempt -------------------------------------------------------------------------
    def _touches_the_table(self) -> bool:
        """The judge's: the table bears on the object (after the last physics step)."""
        return self.world.bears_on(self.obj, self.world.table)

    def _object_off_table(self) -> bool:
        return self.world.pose(self.obj)[0][2] < -0.02

    def _reapproach(self, grasp: Grasp) -> None:
        """From wherever the hand is, over the top (turning the wrist for the new grasp), to
        the start of the new grasp's approach."""
        c = self.config
        self._grasp = grasp
        lift = np.array([0.0, 0.0, 0.06])
        start = grasp.palm_backed_off(c.grasp.approach_height_m)
        self.move(Phase.RETREAT, self.hand.position_m + lift, 0.3, gated=False)
        self.turn(Phase.APPROACH, grasp.palm_orientation_xyzw, c.turn_s)
        self.move(Phase.APPROACH, start + lift, c.retreat_s, gated=False)
        self.move(Phase.APPROACH, start, 0.3, gated=False)

    def _push_to_edge(self, grasp: Grasp) -> Grasp:
        """A flat object: push it towards the table's edge with the palm (up to twice; a
        stick: drag it there, :meth:`_drag`), look again, and return the grasp for the overhang
        (paper: "flat -> push to the table edge first, then pick")."""
        c = self.config
        for k in range(2):
            if grasp.push_to_m is None:
                break
            self._grasp = grasp
            start = np.array(grasp.palm_position_m)
            goal = np.array([grasp.push_to_m[0], grasp.push_to_m[1], start[2]])
            if grasp.drag is not None:
                self._drag(grasp, goal, first=k == 0)
            else:
                above = start + np.array([0.0, 0.0, 0.06])
                self.move(Phase.APPROACH, above, 0.5, gated=False)
                self.move(Phase.APPROACH, start, 0.4, gated=False)
                distance = float(np.linalg.norm(goal - start))
                self.move(Phase.APPROACH, goal, max(0.3, distance / c.push_speed_m_s), gated=False)
            # out of the camera's way, then look again
            up = self.hand.position_m + np.array([0.0, 0.0, 0.12])
            self.move(Phase.APPROACH, up, 0.4, gated=False)
            aside = self.hand.position_m + np.array([0.1, 0.2, 0.1])
            self.move(Phase.APPROACH, aside, 0.5, gated=False)
            grasp = self._choose_grasp(firmer=self.attempt > 0)  # a retry's: firmer
        if grasp.push_to_m is None:
            self._reapproach(grasp)
        return grasp

    def _drag(self, grasp: Grasp, goal: np.ndarray, first: bool) -> None:
        """A stick: pinch it from above, turn it about the pinch centre and drag it to
        ``goal`` (the palm's), then let go upwards (:func:`hinst.grasp._stick_edge_grasp`). The
        grip is the controller's, as in a carry; a grasp it never calls stable is let go of
        where it is (the robot looks again)."""
        c = self.config
        if not first:  # the hand is aside, where it looked from
            self._over(grasp)
            self._reapproach(grasp)
        self.hand.set_opposition(sum(grasp.fingers_used[:3]))
        self.move(Phase.APPROACH, grasp.palm_position_m, c.approach_s, gated=False)
        cmd = self.wait(Phase.GRASP, c.grasp_timeout_s, until=lambda m: m.stable or m.failed)
        if cmd.stable:
            self.wait(Phase.GRASP, c.settle_after_grasp_s, until=lambda m: m.failed)
            centre, turn = grasp.drag
            about = (np.asarray(centre), (0.0, 0.0, 1.0), turn)
            turned = pivoted(self.hand.position_m, *about)
            self.move(Phase.CARRY, turned, c.grasp.drag_turn_s, gated=False, pivot=about)
            distance = float(np.linalg.norm(goal - turned))
            self.move(Phase.CARRY, goal, max(0.3, distance / c.push_speed_m_s), gated=False)
        self._let_go_of = grasp
        self.open_and_rise(
            Phase.RETREAT, grasp.approach_direction, c.grasp.approach_height_m, c.retreat_s
        )

    def _record(self, outcome: str, perceived: bool, phase_lost: str | None = None) -> TryRecord:
        return TryRecord(
            kp_initial_nm_per_rad=float(self._attempt_kp or 0.0),
            outcome=outcome,
            perceived_failure=perceived,
            phase_lost=phase_lost,
            peak_grip_force_n=round(self.watch.attempt_peak_grip_n, 3),
            lift_m=round(self.watch.max_rise_m, 4),
            hold_slide_m=None if self._hold_motion is None else round(self._hold_motion[0], 5),
            hold_turn_deg=None if self._hold_motion is None else round(self._hold_motion[1], 2),
            grasp=self._grasp.to_json(),
            tipped_up=self._tipped,
        )

    def _watch(self, m: GripCommand, phase: Phase) -> bool:
        """The judge's look at the object while it should be held; the robot acts only on what
        it perceives (``m.failed``); the ground truth is recorded, or ends a crushed episode."""
        hand = self.hand
        far, untouched = self.watch.held_check(
            hand.position_m, hand.orientation, self.config.lost_distance_m
        )
        if self._lost_in is None and (far or untouched >= self.config.lost_ticks):
            self._lost_in = phase.value
        return m.failed or self.watch.crushed

    def _run_stages(self, stages) -> bool:
        """Lift / carry / hold / place stages; True if one ended the attempt (crushed, or the
        controller perceived a failure)."""
        c = self.config
        for phase, goal, dur, extra in stages:
            if goal is None:
                m = self.wait(phase, dur, until=lambda m, ph=phase: self._watch(m, ph))
            elif phase is Phase.PLACE:
                # lower until the touch reports touchdown (or the set-down height is reached);
                # transport until near the set-down height (``touchdown_window_m``)
                m = self.move(
                    phase,
                    goal,
                    dur,
                    gated=False,
                    until=lambda m, ph=phase: self._watch(m, ph) or m.touchdown,
                    far=(Phase.CARRY, c.touchdown_window_m),
                )
            else:
                m = self.move(
                    phase, goal, dur, until=lambda m, ph=phase: self._watch(m, ph), **extra
                )
                if self.move_stalled:
                    # the grip never came stable in ``max_wait_s``: the robot gives up on this
                    # grasp (a perceived failure) rather than carry on from where its arm stopped
                    self._perceived = True
                    if self._lost_in is None:
                        self._lost_in = phase.value
                    return True
            if phase is Phase.HOLD and self._lost_in is None:
                rise = self.world.pose(self.obj)[0][2] - self.watch.z_start_m
                # held means clear of the table: a book pinched at its edge and tilted in the
                # hand can rise 5 cm at its centre with its far end still on the table
                if rise < c.held_lift_m or self._touches_the_table():
                    self._lost_in = "hold"
                else:
                    hand = self.hand
                    self._hold_motion = self.watch.in_hand_motion(hand.position_m, hand.orientation)
                    if c.disturb and not self._disturbance_held():
                        self._lost_in = "disturb"
            if self._ends_attempt(m, phase):
                return True
        return False

    def _ends_attempt(self, m: GripCommand, phase: Phase) -> bool:
        """After a stage: True if it ended the attempt (crushed, or the controller perceived a
        failure), with the failure noted."""
        if self.watch.crushed or m.failed:
            self._perceived = m.failed
            if m.failed and self._lost_in is None:
                # the robot felt it go before the judge's 60 ms had passed: it was lost here
                self._lost_in = phase.value
            return True
        return False

    def _grasp_and_lift(self, grasp: Grasp) -> tuple[TryRecord | None, bool]:
        """Approach, close until the controller calls the grasp stable, settle, lift off and
        lift. Returns (a failure record if the attempt already ended, whether a stage ended
        early); the lift stages leave the object held in the air when neither is set."""
        c = self.config
        self._grasp = grasp
        self.hand.set_opposition(sum(grasp.fingers_used[:3]))
        self.watch.reset_attempt(self.world.pose(self.obj)[0][2])
        self._attempt_kp = None
        self._lost_in: str | None = None
        self._tipped = False
        self._perceived = False
        self._hold_motion: tuple[float, float] | None = None
        # approach: descend with the fingers open
        self.move(Phase.APPROACH, grasp.palm_position_m, c.approach_s, gated=False)
        # grasp: close until the controller calls the grasp stable
        cmd = self.wait(Phase.GRASP, c.grasp_timeout_s, until=lambda m: m.stable or m.failed)
        if self.watch.crushed:
            return self._record("crushed", True, "grasp"), True
        if not cmd.stable:
            self._open_and_rise(grasp)
            return self._record("not_lifted", True, "grasp"), True
        self.wait(Phase.GRASP, c.settle_after_grasp_s, until=lambda m: m.failed)
        self.watch.grasp_made(self.hand.position_m, self.hand.orientation)
        self._palm_at_grasp = self.hand.position_m.copy()
        self._grasp_orientation = self.hand.orientation
        self._tip_arm_m = None
        self._lift_goal = self.hand.position_m + np.array([0.0, 0.0, c.lift_height_m])
        if self._tips_up(grasp):
            # tip it up about its far edge as the camera saw it
            centre = np.asarray(grasp.pivot_m)
            tip = (centre, TIP_AXIS, c.tip_up_rad)
            goal = pivoted(self.hand.position_m, *tip)
            self._tip_arm_m = centre - goal  # where its lower edge is, from the hand, once up
            self._tipped = True
            if self._run_stages(((Phase.LIFT, goal, c.tip_up_s, {"pivot": tip}),)):
                return None, True
        top = self.hand.position_m.copy()
        self._lift_goal = top + np.array([0.0, 0.0, c.lift_height_m])
        liftoff_goal = top + np.array([0.0, 0.0, c.liftoff_height_m])
        # this attempt's gated moves (the lift, the carry): see fingertip_resume_after_stable_s
        fingertip = grasp.kind == "fingertip"
        self.resume_after_stable_s = c.fingertip_resume_after_stable_s if fingertip else 0.0
        stages = (
            (Phase.LIFT, liftoff_goal, c.liftoff_s, {}),
            (Phase.LIFT, self._lift_goal, c.lift_s, {}),
        )
        return None, self._run_stages(stages)

    def _tips_up(self, grasp: Grasp) -> bool:
        """The rule: an edge grasp's object is tipped up if it reaches further beyond the pinch
        than the lift's height (as the camera saw it); a shorter one clears the table however
        it swings in the pinch."""
        c = self.config
        return grasp.pivot_m is not None and grasp.hang_m > c.lift_height_m and c.tip_up_rad != 0

    def _tip_down(self) -> bool:
        """Set down standing on its lower edge, the edge grasp's object is tipped back down
        about that edge (where it was below the hand once tipped up) before the release; True
        if that ended the attempt (as a stage of :meth:`_run_stages` would)."""
        c = self.config
        tip = (self.hand.position_m + self._tip_arm_m, TIP_AXIS, -c.tip_up_rad)
        goal = pivoted(self.hand.position_m, *tip)
        watch = lambda m: self._watch(m, Phase.PLACE)  # noqa: E731
        m = self.move(Phase.PLACE, goal, c.tip_up_s, gated=False, until=watch, pivot=tip)
        if self._ends_attempt(m, Phase.PLACE):
            return True  # still turned: the failure's retreat goes straight up
        self._tip_arm_m = None
        return False

    def _attempt(self, grasp: Grasp) -> TryRecord:
        """(A flat object: push it to the table's edge first.) Approach, grasp, lift, carry
        ``carry_distance_m`` along +y (or -y: :meth:`_carry_y_m`), hold, lower, release."""
        c = self.config
        if grasp.push_to_m is not None:
            grasp = self._push_to_edge(grasp)
            if grasp.push_to_m is not None:  # two pushes did not bring it over the edge
                self._grasp = grasp
                self.watch.reset_attempt(self.world.pose(self.obj)[0][2])
                self._attempt_kp, self._lost_in, self._hold_motion = None, None, None
                self._tipped = False
                return self._record("not_lifted", True, "push")
        record, ended = self._grasp_and_lift(grasp)
        if record is not None:
            return record
        carry_goal = self._lift_goal + np.array([0.0, self._carry_y_m(), 0.0])
        place_goal = carry_goal - np.array([0.0, 0.0, c.lift_height_m - 0.003])
        if not ended:
            stages = (
                (Phase.CARRY, carry_goal, c.carry_s, {"on_progress": self._push}),
                (Phase.HOLD, None, c.hold_s, {}),
                (Phase.PLACE, place_goal, c.place_s, {}),
            )
            if not self._run_stages(stages) and self._tip_arm_m is not None:
                self._tip_down()
        if self.watch.crushed:
            self._open_and_rise(grasp)
            return self._record("crushed", True, self._lost_in)
        if self._perceived or self._lost_in is not None:
            self._open_and_rise(grasp)
            if self.watch.max_rise_m < c.min_lift_m:
                outcome = "not_lifted"
            elif self._lost_in == "carry":
                outcome = "dropped"
            elif self._lost_in == "disturb":
                outcome = "disturbed"
            else:
                outcome = "slipped"
            return self._record(outcome, self._perceived, self._lost_in)
        # release with the controller's own rule, judge where it was set down, then retreat
        self._let_go_of = grasp
        self.wait(Phase.RELEASE, c.release_timeout_s, until=lambda m: m.released)
        placed = np.array(self.world.pose(self.obj)[0])
        self._open_and_rise(grasp)
        # where it would lie, the hand at the planned set-down and turned as at the grasp
        set_down = self._palm_at_grasp + np.array([0.0, carry_goal[1] - self._lift_goal[1], 0.003])
        expected = self.watch.sitting_at(set_down, self._grasp_orientation)
        return self._record(self._judge_placement(placed, expected), False)

    def _carry_y_m(self) -> float:
        """The carry along y: ``carry_distance_m`` along +y, or along -y if that would set the
        object down (where the camera last saw it, plus the carry) less than ``place_margin_m``
        inside the table's edge. The robot knows its table; it reads no object's spec."""
        c = self.config
        seen_y = self.view.position_world_m[1]
        if seen_y + c.carry_distance_m > c.grasp.table_half_m - c.place_margin_m:
            return -c.carry_distance_m
        return c.carry_distance_m

    def _disturbance_held(self) -> bool:
        """The disturbance check: push the held object along six directions in turn; True if
        it moved less than ``disturb_limit_m`` and turned less than ``disturb_limit_deg`` in the
        hand over all of them."""
        c = self.config
        hand = self.hand
        before = self.watch.in_hand(hand.position_m, hand.orientation)
        force = c.disturb_force_per_mass_n_per_kg * self.spec.mass_kg
        steps = max(1, round(c.disturb_push_s / self.world.config.dt_s))
        for axis in range(3):
            for sign in (1.0, -1.0):
                f = [0.0, 0.0, 0.0]
                f[axis] = sign * force
                self.world.push(self.obj, tuple(f), steps)
                m = self.wait(Phase.HOLD, c.disturb_push_s, until=lambda m: m.failed)
                slide, turn = self.watch.motion_since(before, hand.position_m, hand.orientation)
                if m.failed or slide > c.disturb_limit_m or turn > c.disturb_limit_deg:
                    return False
        return True

    def _push(self, p0: float, p1: float) -> None:
        """The push fault: a shove on the object as the carry passes its halfway point."""
        c = self.config
        if c.push_force_n > 0 and p0 < 0.5 <= p1:
            self._push_grip_n = round(self.watch.grip_n, 3)
            steps = round(c.push_duration_s / self.world.config.dt_s)
            self.world.push(self.obj, (c.push_force_n, 0.0, 0.0), steps)

    def _open_and_rise(self, grasp: Grasp) -> None:
        """Let go and back off along the approach. The edge grasp's thumb lies under the
        overhang, which rests on it once set down: the hand first drops ``edge_drop_m`` off it
        in ``retreat_s`` (nothing is below, beyond the table's edge), then backs off. Backing
        off at once dragged a notebook over the edge on the thumb's pad (seed 1); waiting as
        long without the drop also spared it there."""
        c = self.config
        self._let_go_of = grasp
        if self._tip_arm_m is not None:  # tipped up and not back down: straight up, off it
            self._tip_arm_m = None
            self.open_and_rise(
                Phase.RETREAT, (0.0, 0.0, 1.0), c.grasp.approach_height_m, c.retreat_s
            )
            return
        if grasp.kind == "edge":
            self.open_and_rise(Phase.RETREAT, (0.0, 0.0, -1.0), c.edge_drop_m, c.retreat_s)
            back = self.hand.position_m + c.grasp.approach_height_m * np.asarray(
                grasp.approach_direction
            )
            self.move(Phase.RETREAT, back, c.retreat_s, gated=False)
            return
        self.open_and_rise(
            Phase.RETREAT, grasp.approach_direction, c.grasp.approach_height_m, c.retreat_s
        )

    def _judge_placement(self, placed: np.ndarray, expected: np.ndarray) -> str:
        """After the retreat: still held, fallen off the table, fallen over, set down elsewhere,
        or success."""
        c = self.config
        pos = self.world.pose(self.obj)[0]
        # still in the hand: it presses on the hand after the retreat, or its centre is higher
        # than it could rest on any face (a book set down standing on its edge is not "still in
        # the hand" but toppled: its centre is 5 cm up, against a lying book's 1 cm)
        pressed = self.world.bears_on(self.obj, self.hand.body)
        if pressed or pos[2] > max(self.spec.extents_m) / 2 + 0.03:
            return "not_released"
        if pos[2] < 0.0:  # its centre below the table's top
            return "fell_off_table"
        axis_z = self.world.rotation(self.obj)[2, 2]  # the body's z axis against world z
        tilt = math.radians(35)
        if self.spec.shape == "cylinder" and self.spec.lying:
            toppled = abs(axis_z) > math.sin(tilt)  # rolling is fine; standing up is not
        else:
            toppled = self.spec.shape != "sphere" and abs(axis_z) < math.cos(tilt)
        if toppled:
            return "toppled"
        if math.hypot(placed[0] - expected[0], placed[1] - expected[1]) > c.place_tolerance_m:
            return "dropped"
        return "success"


def run_pickup(
    spec: ObjectSpec,
    controller: GripController,
    seed: int = 0,
    config: PickupConfig | None = None,
    trace: bool = False,
    video: Path | None = None,
    world=None,
) -> tuple[PickupResult, Any]:
    """Run one pickup; returns the result and (if ``trace``) the per-tick trace as a DataFrame."""
    ep = PickupEpisode(spec, controller, seed, config, world=world, trace=trace, video=video)
    result = ep.run()
    return result, (ep.trace.to_frame() if ep.trace is not None else None)
