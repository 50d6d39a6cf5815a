"""The fixed-force pickup in pybullet: outcomes judged from the simulation; trace signals."""

from __future__ import annotations

import math

import pytest

from hinst.controllers import make_controller
from hinst.experiments.pickup import run_pickup
from hinst.fixed_grip import FixedForceConfig, FixedForceController
from hinst.objects import object_from_dict

pytestmark = pytest.mark.sim


def fixed(kp: float = 0.3) -> FixedForceController:
    return FixedForceController(FixedForceConfig(kp))


def test_same_seed_same_result_different_seed_differs(catalog):
    a, _ = run_pickup(catalog["tennis_ball"], fixed(), seed=4)
    b, _ = run_pickup(catalog["tennis_ball"], fixed(), seed=4)
    c, _ = run_pickup(catalog["tennis_ball"], fixed(), seed=5)
    assert a.to_dict() == b.to_dict()
    assert a.peak_grip_force_n != c.peak_grip_force_n


def test_fixed_grip_picks_up_a_tennis_ball(catalog):
    r, trace = run_pickup(catalog["tennis_ball"], fixed(), seed=0, trace=True)
    assert r.success and r.failure is None and r.retries == 0
    assert 4.0 < r.duration_s < 9.0
    assert r.tries[0].lift_m > 0.08
    assert set(trace.finger) == {"index", "middle", "ring", "thumb"}


def test_too_weak_a_grip_does_not_lift_a_heavy_slippery_object(catalog):
    r, _ = run_pickup(catalog["metal_ball"], fixed(0.05), seed=0)
    assert not r.success and r.failure in ("not_lifted", "slipped")
    assert r.peak_grip_force_n < r.min_grip_force_n


def test_too_strong_a_grip_crushes_a_fragile_object(catalog):
    r, _ = run_pickup(catalog["paper_cup_empty"], fixed(1.5), seed=0)
    assert r.failure == "crushed"
    assert r.peak_grip_force_n / 2 > catalog["paper_cup_empty"].crush_force_n


def test_a_new_yaml_object_runs(tmp_path):
    spec = object_from_dict(
        {
            "name": "mug",
            "shape": "cylinder",
            "size_m": [0.04, 0.09],
            "mass_kg": 0.25,
            "friction": 0.4,
            "stiffness_n_per_m": 3000,
            "crush_force_n": 15,
        }
    )
    r, _ = run_pickup(spec, fixed(0.6), seed=1)
    # a 250 g mug needs 3.1 N of squeeze (m g / mu); the fixed grip at 0.6 N m/rad holds it
    # without reaching its 15 N limit
    assert r.object == "mug" and r.success, r.failure
    assert r.min_grip_force_n / 2 < r.peak_grip_force_n / 2 < 15
    assert r.grasp["shape_class"] in ("lump", "cup") and r.grasp["type"] in ("pinch", "wrap")
    assert r.min_grip_force_n == pytest.approx(0.25 * 9.81 / 0.4, rel=1e-3)


def test_trace_signals_at_contact_slip_and_release(water_cup_run):
    result, trace = water_cup_run
    thumb = trace[trace.finger == "thumb"].reset_index(drop=True)
    base_p = thumb.pressure_v.iloc[:5].mean()
    base_i = thumb.interface_v.iloc[:5].mean()
    grasp = thumb[thumb.phase == "grasp"]
    # contact: both channels up
    assert grasp.pressure_v.max() > base_p + 0.05
    assert grasp.interface_v.max() > base_i + 0.1
    # slip while lifting the water-filled cup: fast fingertip sliding, interface spikes
    lift = trace[trace.phase == "lift"]
    assert lift.slip_speed_m_s.max() > 0.02
    t_slip = lift.loc[lift.slip_speed_m_s.idxmax(), "t_s"]
    near = trace[(trace.t_s > t_slip - 0.1) & (trace.t_s < t_slip + 0.1)]
    assert near.interface_v.max() > near.interface_v.min() + 0.1
    # release: back to baseline
    end = thumb.iloc[-5:]
    assert end.pressure_v.mean() == pytest.approx(base_p, abs=0.01)
    assert end.interface_v.mean() == pytest.approx(base_i, abs=0.03)


class _OpensInTheCarry(FixedForceController):
    """The fixed grip, but it believes the object gone as soon as the carry starts (and opens,
    as a controller does when it feels the object leave)."""

    def update(self, reading):
        from hinst.instinct import Phase

        cmd = super().update(reading)
        if reading.phase is Phase.CARRY:
            return cmd._replace(failed=True, closure=0.0)
        return cmd


def test_a_loss_the_robot_feels_in_the_carry_is_a_drop_in_the_carry(catalog):
    r, _ = run_pickup(catalog["tennis_ball"], _OpensInTheCarry(FixedForceConfig(0.3)), seed=0)
    first = r.tries[0]
    assert first.lift_m > 0.08  # it was lifted, then lost while being carried
    assert first.outcome == "dropped" and first.phase_lost == "carry"


class _NeverStableInTheLift(FixedForceController):
    """The fixed grip, but it never calls the grasp stable once the lift has begun."""

    def update(self, reading):
        from hinst.instinct import Phase

        cmd = super().update(reading)
        return cmd._replace(stable=False) if reading.phase is Phase.LIFT else cmd


def test_a_lift_that_waits_out_its_time_for_a_stable_grip_is_a_failure_the_robot_feels(catalog):
    # the gated lift makes no progress; after max_wait_s the robot gives up on the grasp and
    # retries, instead of "carrying" from where its arm stopped
    r, _ = run_pickup(catalog["tennis_ball"], _NeverStableInTheLift(FixedForceConfig(0.3)), seed=0)
    first = r.tries[0]
    assert first.perceived_failure and first.phase_lost == "lift"
    assert first.outcome == "not_lifted" and first.lift_m < 0.01
    assert len(r.tries) > 1 and not r.success


def test_a_ball_set_rolling_on_the_table_comes_to_rest():
    # the table's rolling resistance (1 mm times the ball's friction): without it a tennis ball
    # set off at 0.3 m/s rolled on at that speed
    from hinst.objects import load_catalog
    from hinst.sim.bodies import build_object
    from hinst.sim.world import World

    spec = load_catalog()["tennis_ball"]
    with World() as w:
        ball = build_object(w, spec, (0.0, -0.3), 0.0)
        r = spec.extents_m[0] / 2
        w.set_velocity(ball, (0.0, 0.3, 0.0), (-0.3 / r, 0.0, 0.0))  # rolling, not sliding
        for _ in range(round(3.0 / w.config.dt_s)):
            w.step()
        (vx, vy, vz), _ = w.velocity(ball)
        (x, y, z), _ = w.pose(ball)
    assert abs(vy) < 0.02 and z > 0  # at rest, still on the table
    assert 0.0 < y + 0.3 < 0.45  # it rolled a little way, then stopped


class _OpensMidCarry(FixedForceController):
    """The fixed grip that lets the object go half-way through the carry (at full speed)."""

    def reset(self) -> None:
        super().reset()
        self._carry_ticks = 0

    def update(self, reading):
        from hinst.instinct import Phase

        cmd = super().update(reading)
        if reading.phase is Phase.CARRY:
            self._carry_ticks += 1
            if self._carry_ticks > 30:
                return cmd._replace(failed=True, closure=0.0)
        return cmd


def test_a_retry_waits_until_the_dropped_object_lies_still_before_it_plans(catalog):
    # the tennis ball falls from 10 cm and rolls; each look is recorded with the ball's true
    # speed at that moment: the retry is planned from a frame of a ball at rest, not from the
    # first frame after the drop (the ball is set rolling again as the hand has moved out of
    # the camera's view, which takes a second: so the first look comes while it rolls)
    from hinst.experiments.pickup import PickupEpisode

    looks: list[tuple[int, float]] = []

    class Recorded(PickupEpisode):
        def locate(self):
            (vx, vy, _), _ = self.world.velocity(self.obj)
            looks.append((getattr(self, "attempt", 0), math.hypot(vx, vy)))
            return super().locate()

        def _out_of_view(self):
            super()._out_of_view()
            r = self.spec.extents_m[0] / 2
            self.world.set_velocity(self.obj, (0.0, 0.3, 0.0), (-0.3 / r, 0.0, 0.0))

    ep = Recorded(catalog["tennis_ball"], _OpensMidCarry(FixedForceConfig(0.3)), seed=0)
    r = ep.run()
    assert len(r.tries) > 1
    retry_looks = [v for a, v in looks if a == 1]
    assert retry_looks[0] > 0.005, looks  # at the first look it still rolled
    assert retry_looks[-1] < 0.001, looks  # the grasp was planned once it lay still


def test_the_hand_lets_go_of_a_bottle_it_wrapped_from_the_side(catalog):
    # the thumb lay behind the bottle's far half; opening straight back to the pre-shape it
    # drew the bottle after it, and the hand backing off dragged it 9 cm (seed 0): judged
    # not released. Where the bottle stands once the hand has gone is the judge's
    r, _ = run_pickup(catalog["medicine_bottle_large"], make_controller("hinst"), seed=0)
    assert r.tries[0].grasp["type"] == "wrap" and r.tries[0].grasp["from_side"]
    assert r.success, r.failure


def test_no_retry_is_made_on_an_old_view_of_an_object_the_camera_no_longer_sees(catalog):
    # a paperback lifted by its overhang pivoted on the table's edge and slid off as the hand
    # backed away (data/new_objects, seed 9); the next look found nothing, and the retry was
    # planned on the last view and closed on empty air. Here the ball is taken out of the
    # camera's field once the hand is out of the way
    from hinst.experiments.pickup import PickupEpisode

    class Gone(PickupEpisode):
        def _out_of_view(self):
            super()._out_of_view()
            self.world.set_pose(self.obj, (0.0, 5.0, 0.05))

    r = Gone(catalog["tennis_ball"], _OpensMidCarry(FixedForceConfig(0.3)), seed=0).run()
    assert len(r.tries) == 1, [t.outcome for t in r.tries]
    assert r.failure == r.tries[0].outcome != "success"


def test_a_retry_looks_past_the_hand_and_plans_from_where_the_object_now_lies():
    # a 26 mm, 2 g ball (hinst objects --generate, seed 0: gen_015) squeezed out of the first
    # fingertip pinch rolls 3 cm; the hand hovering over it hid it from the camera, and the
    # retry was planned from the last view, 3 cm off (it closed on nothing). Each look is
    # recorded with where the ball truly lies. The solver iterates as it did before a light
    # body got more iterations (50): then the first pinch squeezes the ball out
    from hinst.experiments.pickup import PickupEpisode
    from hinst.perception import LocateError
    from hinst.sim.world import PhysicsConfig, World

    spec = object_from_dict(
        {
            "name": "small_light_ball",
            "shape": "sphere",
            "size_m": [0.0129],
            "mass_kg": 0.002,
            "friction": 0.694,
            "stiffness_n_per_m": 5283.0,
        }
    )
    looks: list[tuple[int, float | None]] = []

    class Recorded(PickupEpisode):
        def locate(self):
            truth = self.world.pose(self.obj)[0]
            try:
                seen = super().locate()
            except LocateError:
                looks.append((getattr(self, "attempt", 0), None))
                raise
            off = math.dist(seen.position_world_m[:2], truth[:2])
            looks.append((getattr(self, "attempt", 0), off))
            return seen

    with World(PhysicsConfig(max_solver_iterations=50)) as w:
        r = Recorded(spec, make_controller("hinst"), seed=0, world=w).run()
    assert len(r.tries) > 1
    retry_looks = [off for attempt, off in looks if attempt > 0]
    assert retry_looks and all(off is not None and off < 0.01 for off in retry_looks), looks


def test_the_hand_goes_over_a_tall_object_on_its_way_out_of_view():
    # a 27 cm standing cereal box (data/new_objects) the first wrap did not lift (seed 3): with
    # the hand moved aside at 30 cm and brought back straight across to the new approach, the
    # hanging fingers knocked it onto its broad face; the hand rises over its top first and
    # comes back at that height, and every look before the retries sees it standing
    from hinst.experiments.pickup import PickupEpisode
    from hinst.objects import load_objects
    from hinst.paths import NEW_OBJECTS

    spec = {s.name: s for s in load_objects(NEW_OBJECTS)[0]}["cereal_box"]
    heights: list[tuple[int, float]] = []

    class Recorded(PickupEpisode):
        def locate(self):
            seen = super().locate()
            heights.append((getattr(self, "attempt", 0), seen.extents_m[2]))
            return seen

    r = Recorded(spec, make_controller("hinst"), seed=3).run()
    assert len(r.tries) > 1
    retry_heights = [h for attempt, h in heights if attempt > 0]
    assert retry_heights and min(retry_heights) > 0.25, heights


def _judged(spec, xy, moves, settle_steps=0, hand_m=(1.0, 1.0, 0.5)):
    """The judge's outcome with the object set down at ``xy`` (its set-down point), then after
    each of ``moves`` (position, orientation) in turn; each judgement after ``settle_steps``
    physics steps. A fixed 4 cm box centred at ``hand_m`` stands in for the retreated hand."""
    from types import SimpleNamespace

    import numpy as np

    from hinst.experiments.pickup import PickupConfig, PickupEpisode
    from hinst.sim.bodies import build_object
    from hinst.sim.world import World

    with World() as w:
        body = build_object(w, spec, xy, 0.0)
        hand = SimpleNamespace(body=w.add_box((0.02, 0.02, 0.02), hand_m))
        ep = SimpleNamespace(world=w, obj=body, spec=spec, config=PickupConfig(), hand=hand)
        placed = np.array(w.pose(body)[0])
        outcomes = []
        for pose in [None, *moves]:
            if pose is not None:
                w.set_pose(body, *pose)
            for _ in range(settle_steps):
                w.step()
            outcomes.append(PickupEpisode._judge_placement(ep, placed, placed))
    return outcomes


def test_a_book_set_down_on_its_edge_is_toppled_and_one_pressed_by_the_hand_not_released():
    # a paperback (17.8 x 10.8 x 2 cm) knocked onto its long edge by a failed attempt and then
    # set down so was judged "not_released" (its centre 5 cm up, more than its lying 1 cm + 3)
    from hinst.objects import ObjectSpec

    book = ObjectSpec("book", "box", (0.178, 0.108, 0.02), mass_kg=0.25, friction=0.5)
    on_its_edge = (0.7071, 0.0, 0.0, 0.7071)  # about x: its 10.8 cm side upright
    assert _judged(book, (0.0, 0.0), [((0.0, 0.0, 0.055), on_its_edge)], settle_steps=120) == [
        "success",
        "toppled",
    ]
    # lying where it was set down, but the hand (a fixed box) presses 1 mm into it
    assert _judged(book, (0.0, 0.0), [], settle_steps=60, hand_m=(0.0, 0.0, 0.039)) == [
        "not_released"
    ]


def test_a_held_object_must_be_clear_of_the_table():
    # a notebook pinched at its edge and tilted in the hand rose 6 cm at its centre with its
    # far end on the table, bearing a third of its weight, and was carried so (catalog, seed
    # 9); the hold now counts only an object the table no longer bears on
    from types import SimpleNamespace

    from hinst.experiments.pickup import PickupEpisode
    from hinst.objects import ObjectSpec
    from hinst.sim.bodies import build_object
    from hinst.sim.world import World

    book = ObjectSpec("book", "box", (0.21, 0.148, 0.01), mass_kg=0.16, friction=0.5)
    with World() as w:
        body = build_object(w, book, (0.0, 0.0), 0.0)
        ep = SimpleNamespace(world=w, obj=body)
        tilted = (0.0, -0.2588, 0.0, 0.9659)  # 30 degrees about y: one end down
        w.set_pose(body, (0.0, 0.0, 0.052), tilted)  # its lower end just on the table
        for _ in range(3):
            w.step()
        assert PickupEpisode._touches_the_table(ep)
        w.set_pose(body, (0.0, 0.0, 0.2), tilted)  # lifted clear
        w.step()
        assert not PickupEpisode._touches_the_table(ep)


def test_an_object_that_fell_off_the_table_is_judged_so_not_toppled(catalog):
    # an object picked at the table's edge is set down overhanging it; one that then fell off
    # (a phone, lying 16 cm below the table's top) was judged "toppled" by its tilt
    on_edge = (0.0, 0.7071, 0.0, 0.7071)
    below, turned_over = ((0.6, 0.0, -0.16), on_edge), ((0.0, 0.0, 0.03), on_edge)
    assert _judged(catalog["notebook"], (0.0, 0.0), [below, turned_over]) == [
        "success",
        "fell_off_table",
        "toppled",
    ]
    # a ball never topples, and the place was read before the retreat: one that rolled off the
    # table after the hand let go (ping-pong, seed 1: 1.8 m down) was judged a success
    rolled_off = ((0.0, 0.64, -1.77), (0.0, 0.0, 0.0, 1.0))
    assert _judged(catalog["ping_pong_ball"], (0.0, 0.3), [rolled_off]) == [
        "success",
        "fell_off_table",
    ]


def test_an_object_never_lifted_that_ended_off_the_table_is_judged_so_not_not_lifted():
    # the held-out shoe box (seed 0) fell off the table as the palm pushed it to the edge; the
    # attempt never lifted it, and the judge called that "not_lifted"
    from hinst import paths
    from hinst.objects import load_object_file

    box = load_object_file(paths.NEW_OBJECTS / "shoe_box.yaml")
    result, _ = run_pickup(box, make_controller("hinst"), seed=0)
    assert result.failure == "fell_off_table"
    assert result.tries[0].outcome == "fell_off_table" and result.tries[0].lift_m < 0.02
    assert result.retries == 0  # an object off the table ends the episode


def test_the_set_down_point_stays_on_the_table_for_an_object_that_rolled_far(catalog):
    # a retry carried a ping-pong ball that had rolled to y = 0.35 m another 0.25 m along +y
    # and set it down past the table's edge (0.45 m) in the air (seed 1): it fell to the floor
    from types import SimpleNamespace

    from hinst.experiments.pickup import PickupConfig, PickupEpisode

    c = PickupConfig()
    edge = c.grasp.table_half_m
    for seen_y in (0.0, 0.05, 0.1, 0.2, 0.35, 0.42):
        view = SimpleNamespace(position_world_m=(0.0, seen_y, 0.02))
        carry = PickupEpisode._carry_y_m(SimpleNamespace(config=c, view=view))
        assert abs(carry) == c.carry_distance_m
        assert abs(seen_y + carry) <= edge - c.place_margin_m, (seen_y, carry)
    # an object where it starts is carried along +y, as always
    start = SimpleNamespace(config=c, view=SimpleNamespace(position_world_m=(0.0, 0.0, 0.02)))
    assert PickupEpisode._carry_y_m(start) > 0


def test_a_lowering_is_transport_until_it_nears_its_goal():
    # Episode.move(far=(phase, d)): ticks ending farther than d from the goal run in ``phase``
    # (the place's lowering: a negative change up there is a slip, not a touchdown)
    from types import SimpleNamespace

    import numpy as np

    from hinst.experiments.episode import Episode
    from hinst.instinct import GraspState, GripCommand, Phase

    class Recorded(Episode):
        def __init__(self):
            self.hand = SimpleNamespace(position_m=np.array([0.0, 0.0, 0.10]))
            self.seen: list[tuple[Phase, float]] = []

        def step_tick(self, phase, mount_at=None, orient_at=None):
            self.hand.position_m = np.array(mount_at(1.0))
            self.seen.append((phase, float(self.hand.position_m[2])))
            return GripCommand(0.1, 1.0, GraspState.STABLE, stable=True)

    ep = Recorded()
    ep.move(Phase.PLACE, (0.0, 0.0, 0.0), 0.8, gated=False, far=(Phase.CARRY, 0.04))
    phases = [ph for ph, _ in ep.seen]
    assert phases[0] is Phase.CARRY and phases[-1] is Phase.PLACE
    switch = phases.index(Phase.PLACE)
    assert all(ph is Phase.PLACE for ph in phases[switch:])  # one switch, then place
    assert all(z > 0.04 for ph, z in ep.seen if ph is Phase.CARRY)
    assert all(z <= 0.04 + 1e-12 for ph, z in ep.seen if ph is Phase.PLACE)


def test_a_gated_move_held_by_an_unstable_grasp_resumes_after_the_stable_wait():
    # Episode.move(gated=True) makes no progress while the grasp is not stable; with
    # resume_after_stable_s it resumes only once the grasp has been stable that long (the
    # fingertip pinch's lift: Hinst's 0.4 s reference window), and a stable start moves at once
    from types import SimpleNamespace

    import numpy as np

    from hinst.experiments.episode import Episode
    from hinst.instinct import GraspState, GripCommand, Phase

    class Scripted(Episode):
        def __init__(self, stable: list[bool], resume_s: float):
            self.hand = SimpleNamespace(position_m=np.array([0.0, 0.0, 0.0]))
            self.script = iter(stable)
            self.resume_after_stable_s = resume_s
            self.z: list[float] = []

        def step_tick(self, phase, mount_at=None, orient_at=None):
            self.hand.position_m = np.array(mount_at(1.0))
            self.z.append(float(self.hand.position_m[2]))
            ok = next(self.script, True)
            state = GraspState.STABLE if ok else GraspState.UNSTABLE
            return GripCommand(0.1, 1.0, state, stable=ok)

    # stable 3 ticks, unstable 2, then stable: the move stops while unstable, then waits
    script = [True] * 3 + [False] * 2 + [True] * 100

    def resumed_after(resume_s: float) -> int:
        # ticks from the first stable reading after the unstable ones (made on tick 5) to the
        # first tick that moves again
        ep = Scripted(script, resume_s)
        ep.move(Phase.LIFT, (0.0, 0.0, 0.01), 0.4)
        moved = [k for k in range(1, len(ep.z)) if ep.z[k] > ep.z[k - 1]]
        assert moved[:4] == [1, 2, 3, moved[3]] and moved[3] > 4  # held from tick 4 on
        return moved[3] - 5

    assert resumed_after(0.0) == 1  # on the next tick
    assert resumed_after(0.2) == 10  # after 10 stable readings (0.2 s)
    ep = Scripted([True] * 100, 0.4)
    ep.move(Phase.LIFT, (0.0, 0.0, 0.01), 0.4)
    assert ep.z[0] > 0.0  # a stable start moves at once
    assert ep.z[-1] == 0.01 and len(ep.z) == 20


def test_an_edge_grasped_book_is_let_go_at_the_table_and_not_dragged_off(catalog):
    # the notebook, picked at the table's edge with the thumb under it: the arm's acceleration
    # as it started down took load off the thumb, which the touch read as the touchdown, and
    # the hand let go 9 cm above the table (seed 0); set down lower, it lies on the thumb, which
    # backing off dragged over the table's edge (seed 1). Seed 0 now ends its hold with its far
    # end on the table (not held); seed 3 checks the set-down height instead
    from hinst.controllers import make_controller
    from hinst.experiments.pickup import PickupEpisode
    from hinst.instinct import Phase

    heights: list[float] = []

    class Recorded(PickupEpisode):
        def after_tick(self, phase, fingers, pv, iv, cmd):
            super().after_tick(phase, fingers, pv, iv, cmd)
            if phase is Phase.RELEASE and not heights:
                heights.append(self.world.pose(self.obj)[0][2] - self.watch.z_start_m)

    r = Recorded(catalog["notebook"], make_controller("hinst"), seed=3).run()
    assert r.grasp["type"] == "edge" and r.success, r.failure
    assert heights and heights[0] < 0.02, heights
    r = run_pickup(catalog["notebook"], make_controller("hinst"), seed=1)[0]
    assert r.tries[-1].grasp["type"] == "edge" and r.success, r.failure


def test_a_pivot_turns_the_hand_about_an_axis_through_a_point():
    # Episode.move(pivot=(centre, axis, angle)): the hand's position and orientation turn
    # together (a rigid turn of whatever it holds), its distance to the centre unchanged
    from types import SimpleNamespace

    import numpy as np

    from hinst.experiments.episode import Episode
    from hinst.geometry import matrix_from_quaternion, pivoted
    from hinst.instinct import GraspState, GripCommand, Phase

    class Recorded(Episode):
        def __init__(self):
            self.hand = SimpleNamespace(
                position_m=np.array([0.55, 0.0, 0.0]), orientation=(0.0, 0.0, 0.0, 1.0)
            )
            self.seen: list[tuple[np.ndarray, tuple]] = []

        def step_tick(self, phase, mount_at=None, orient_at=None):
            self.hand.position_m = np.array(mount_at(1.0))
            self.hand.orientation = orient_at(1.0)
            self.seen.append((self.hand.position_m, self.hand.orientation))
            return GripCommand(0.1, 1.0, GraspState.STABLE, stable=True)

    centre, axis = np.array([0.35, 0.0, 0.0]), (0.0, -1.0, 0.0)
    ep = Recorded()
    goal = pivoted(ep.hand.position_m, centre, axis, math.pi / 2)
    ep.move(Phase.LIFT, goal, 1.0, gated=False, pivot=(centre, axis, math.pi / 2))
    assert np.allclose(goal, [0.35, 0.0, 0.20])  # +x rises about -y
    assert np.allclose(ep.hand.position_m, goal)
    assert all(abs(np.linalg.norm(p - centre) - 0.20) < 1e-9 for p, _ in ep.seen)
    R = matrix_from_quaternion(ep.hand.orientation)
    assert np.allclose(R @ [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], atol=1e-9)  # turned with it


def test_only_an_edge_grasp_of_an_object_reaching_beyond_the_lift_is_tipped_up():
    # the rule: the edge grasp's object is tipped up if it reaches further beyond the pinch
    # than the lift's height (else it clears the table however it swings in the pinch)
    from types import SimpleNamespace

    from hinst.experiments.pickup import PickupConfig, PickupEpisode

    c = PickupConfig()
    ep = SimpleNamespace(config=c)
    book = SimpleNamespace(pivot_m=(0.26, 0.0, 0.0), hang_m=0.21)
    coil = SimpleNamespace(pivot_m=(0.40, 0.0, 0.0), hang_m=0.07)
    pinch = SimpleNamespace(pivot_m=None, hang_m=0.0)
    assert PickupEpisode._tips_up(ep, book)
    assert not PickupEpisode._tips_up(ep, coil)
    assert not PickupEpisode._tips_up(ep, pinch)
    flat = SimpleNamespace(config=PickupConfig(tip_up_rad=0.0))
    assert not PickupEpisode._tips_up(flat, book)


def test_an_edge_grasped_book_is_tipped_up_to_hang_clear_and_set_down_lying(catalog):
    # lifted level by its edge the notebook swung down about the pinch and was lost (seed 0:
    # 50 degrees, its far end on the table); tipped up about its far edge it hangs from the
    # pinch clear of the table through the hold, and is set down lying where it was meant to
    from hinst.experiments.pickup import PickupEpisode
    from hinst.instinct import Phase

    held: list[tuple[float, bool]] = []

    class Recorded(PickupEpisode):
        def after_tick(self, phase, fingers, pv, iv, cmd):
            super().after_tick(phase, fingers, pv, iv, cmd)
            if phase is Phase.HOLD:
                x_axis_z = abs(float(self.world.rotation(self.obj)[2, 0]))
                held.append((x_axis_z, self._touches_the_table()))

    r = Recorded(catalog["notebook"], make_controller("hinst"), seed=0).run()
    assert r.tries[-1].grasp["type"] == "edge" and r.success, r.failure
    assert r.tries[-1].tipped_up and r.to_dict()["tries"][-1]["tipped_up"] is True
    assert held and all(not touching for _, touching in held)
    assert min(z for z, _ in held) > math.sin(math.radians(60)), held  # hangs, not level


def test_a_pen_is_dragged_to_the_edge_and_picked_there_at_its_middle_height():
    # a pen (data/new_objects: 11 mm thick, 12 g) pinched from above where it lay was never
    # lifted (0 of 10 held-out trials): the 12 mm fingertips meet it 7 mm above its axis, and
    # their contacts press it into the table. Dragged to the edge, turned along the table's
    # normal, it is pinched beyond the edge at its middle height, tipped up and carried
    from hinst.experiments.pickup import PickupEpisode
    from hinst.instinct import Phase
    from hinst.objects import load_objects
    from hinst.paths import NEW_OBJECTS

    pen = next(s for s in load_objects(NEW_OBJECTS)[0] if s.name == "pen")
    seen: dict[str, list] = {"dragged": [], "hold": []}

    class Recorded(PickupEpisode):
        def _drag(self, grasp, goal, first):
            super()._drag(grasp, goal, first)
            x, y, _ = self.world.pose(self.obj)[0]
            seen["dragged"].append((x, abs(float(self.world.rotation(self.obj)[1, 2]))))

        def after_tick(self, phase, fingers, pv, iv, cmd):
            super().after_tick(phase, fingers, pv, iv, cmd)
            if phase is Phase.HOLD:
                seen["hold"].append(self._touches_the_table())

    r = Recorded(pen, make_controller("hinst"), seed=2).run()
    assert r.success and r.retries == 0, (r.failure, r.retries)
    assert r.tries[0].grasp["type"] == "edge" and r.tries[0].tipped_up
    # turned from 66 degrees to lie along +x, its front end past the edge (centre 7 cm back)
    x, across = seen["dragged"][0]
    assert x > 0.45 - 0.0715 + 0.03 and across < math.sin(math.radians(10)), seen["dragged"]
    assert seen["hold"] and not any(seen["hold"])  # clear of the table through the hold


def test_a_light_body_is_solved_with_more_iterations_the_lighter_it_is():
    # the solver converges worse the larger the mass ratio of the bodies in contact: a body
    # lighter than the hand's distal link (16.8 g) gets 50 iterations times the ratio, up to 300
    import pybullet as p

    from hinst.objects import object_from_dict
    from hinst.sim.bodies import build_object
    from hinst.sim.world import PHYSICS_PRESETS, World

    def iterations(w: World) -> int:
        return p.getPhysicsEngineParameters(physicsClientId=w.client)["numSolverIterations"]

    def box(mass_kg: float):
        return object_from_dict(
            {
                "name": "b",
                "shape": "box",
                "size_m": [0.05, 0.04, 0.03],
                "mass_kg": mass_kg,
                "friction": 0.5,
            }
        )

    with World() as w:
        assert iterations(w) == 50
        heavy = build_object(w, box(0.1), (0.0, 0.0), 0.0)
        assert iterations(w) == 50
        w.set_mass(heavy, 0.004)
        assert iterations(w) == 210  # 16.8 / 4 x 50
        w.reset()
        assert iterations(w) == 50
        build_object(w, box(0.002), (0.0, 0.0), 0.0)
        assert iterations(w) == 300  # 420, capped
    with World(PHYSICS_PRESETS["v1"]) as w:  # the first version's engine: no such rule
        build_object(w, box(0.002), (0.0, 0.0), 0.0)
        assert iterations(w) == 50


def test_a_2_gram_box_is_held_when_the_solver_iterates_for_its_mass_ratio():
    # hinst objects --generate 20 --seed 0, gen_005: a 13 x 5 x 2.5 cm box of 2 g. With 50
    # iterations the fingers' 2-10 N shot it up between them during the lift (0 of 9 trials of
    # the three 2 g objects); solved with 300 it is lifted and held
    from hinst.generate import generate_objects
    from hinst.sim.world import PhysicsConfig, World

    spec = generate_objects(20, seed=0)[5]
    assert spec.mass_kg == 0.002 and spec.shape == "box"
    with World() as w:
        r, _ = run_pickup(spec, make_controller("hinst"), seed=0, world=w)
    assert r.success and r.retries == 0, (r.failure, r.retries)
    with World(PhysicsConfig(max_solver_iterations=50)) as w:
        r, _ = run_pickup(spec, make_controller("hinst"), seed=0, world=w)
    assert not r.success and r.failure == "slipped", r.failure


def test_the_push_fault_records_the_grip_the_shove_met(catalog):
    # the push study splits its trials by the friction the grip could oppose the shove with: the
    # grip in the tick before the shove, not the peak over the whole pickup
    from dataclasses import replace

    from hinst.experiments.pickup import PickupConfig, PickupEpisode

    pushed = PickupEpisode(
        catalog["can"],
        make_controller("hinst"),
        seed=0,
        config=replace(PickupConfig(), push_force_n=3.0),
    ).run()
    assert pushed.push_grip_force_n is not None
    assert 0.5 < pushed.push_grip_force_n <= pushed.peak_grip_force_n
    assert pushed.to_dict()["push_grip_force_n"] == pushed.push_grip_force_n
    calm = PickupEpisode(catalog["can"], make_controller("hinst"), seed=0).run()
    assert calm.push_grip_force_n is None


@pytest.mark.parametrize(
    ("shape", "size_m", "kinds", "held"),
    [
        # a bar of soap: a box pinched from above with the thumb held at the touch; the retry's
        # wrap; the last try the first pinch with the thumb's full push
        ("box", [0.09, 0.06, 0.03], ["pinch", "wrap", "pinch"], [True, False, False]),
        # an orange: a round lump keeps the thumb's push, and both retries the firmer wrap
        ("sphere", [0.037], ["pinch", "wrap", "wrap"], [False, False, False]),
    ],
)
def test_the_last_try_after_a_box_pinch_held_at_the_touch_closes_with_the_thumbs_push(
    monkeypatch, shape, size_m, kinds, held
):
    from hinst.experiments.pickup import PickupEpisode, TryRecord

    spec = object_from_dict(
        {"name": shape, "shape": shape, "size_m": size_m, "mass_kg": 0.1, "friction": 0.5}
    )
    ep = PickupEpisode(spec, make_controller("hinst"), seed=0)
    tried = []

    def fails(grasp):  # every try fails as the robot would see it: nothing in the hand
        tried.append(grasp)
        return TryRecord(0.1, "not_lifted", True, "lift", 0.0, 0.0)

    monkeypatch.setattr(ep, "_attempt", fails)
    for step in ("_over", "_reapproach"):  # the hand still moves out of the camera's view
        monkeypatch.setattr(ep, step, lambda *args, **kwargs: None)
    try:
        result = ep.run()
    finally:
        ep.world.close()
    assert [g.kind for g in tried] == kinds
    assert [g.thumb_at_touch for g in tried] == held
    assert result.retries == 2 and not result.success
