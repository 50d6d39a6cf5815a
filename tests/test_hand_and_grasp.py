"""The hand model's kinematics (pure numpy) agree with pybullet, and grasp plans reach."""

from __future__ import annotations

import inspect

import numpy as np
import pytest

from hinst.geometry import matrix_from_quaternion
from hinst.grasp import choose_grasp, hand_orientation, matrix_to_quaternion, seen_on_the_table
from hinst.hand_model import (
    HandGeometry,
    finger_ik,
    finger_jacobian,
    forward_kinematics,
    self_motion_mix,
)
from hinst.perception import Located


def test_allegro_dimensions_and_limits():
    g = HandGeometry()
    assert len(g.joint_names) == 16
    assert g.lower[1] == pytest.approx(-0.196) and g.upper[1] == pytest.approx(1.61)
    assert g.lower[12] == pytest.approx(0.263) and g.upper[15] == pytest.approx(1.719)
    tips = forward_kinematics(g, np.zeros(16))
    # straight middle finger: 0.0164 + 0.054 + 0.0384 + 0.0267 (+ mount offset) along +z
    assert tips[1][2] == pytest.approx(0.0007 + 0.0164 + 0.054 + 0.0384 + 0.0267, abs=1e-6)
    assert tips[0][1] > 0 > tips[2][1]  # index at +y, ring at -y


@pytest.mark.sim
def test_forward_kinematics_matches_pybullet():
    import pybullet as p

    from hinst.sim.hand import SimHand
    from hinst.sim.world import World

    g = HandGeometry()
    q = np.random.default_rng(0).uniform(g.lower, g.upper)
    with World() as w:
        hand = SimHand(w, np.zeros(3), (0, 0, 0, 1), q)
        for k, link in enumerate(hand.tip_links):
            ls = p.getLinkState(
                hand.body, link, computeForwardKinematics=1, physicsClientId=w.client
            )
            R = np.array(p.getMatrixFromQuaternion(ls[5])).reshape(3, 3)
            tip = np.array(ls[4]) + R[:, 2] * g.fingers[k].tip_offset_m
            assert np.allclose(tip, forward_kinematics(g, q)[k], atol=1e-5)


def test_finger_ik_reaches_a_pinch_target():
    g = HandGeometry()
    q, err = finger_ik(g.fingers[1], np.array([0.08, 0.0, 0.05]), np.array([0, 0.9, 0.6, 0.5]))
    assert err < 1e-3
    assert np.all(q >= g.lower[4:8] - 1e-9) and np.all(q <= g.upper[4:8] + 1e-9)


def test_the_servo_keeps_the_fingertips_part_of_an_error_and_damps_its_self_motion():
    # a finger's three flexion joints (j1-j3) are redundant in its plane: one joint motion
    # leaves the fingertip where it is, and a stalled fingertip would only wipe with it
    finger = HandGeometry().fingers[1]
    q = np.array([0.0, 0.9, 0.6, 0.5])
    flex = [1, 2, 3]
    J = finger_jacobian(finger, q)[:, flex]
    self_motion = np.linalg.svd(J)[2][-1]  # J @ self_motion = 0
    assert np.linalg.norm(J @ self_motion) < 1e-9
    mix = self_motion_mix(finger, q, flex, gain=0.1)
    assert np.allclose(mix @ self_motion, 0.1 * self_motion)
    error = np.array([0.3, -0.2, 0.4])
    assert np.allclose(J @ (mix @ error), J @ error)  # the fingertip is driven as before
    assert np.allclose(self_motion_mix(finger, q, flex, gain=1.0), np.eye(3))
    # the thumb's two flexion joints are not redundant: nothing changes
    thumb = HandGeometry().fingers[3]
    assert np.allclose(
        self_motion_mix(thumb, np.array([1.3, 0.5, 0.5, 0.5]), [2, 3], 0.1), np.eye(2)
    )


@pytest.mark.sim
def test_the_hand_servo_drives_a_fingers_self_motion_only_weakly():
    import pybullet as p

    from hinst.sim.hand import HandConfig, SimHand
    from hinst.sim.world import World

    finger = HandGeometry().fingers[1]  # the middle finger: joints 4-7, flexion 5-7
    q0 = np.array([0.0, 0.9, 0.6, 0.5] * 3 + [1.3, 0.5, 0.5, 0.5])
    self_motion = np.linalg.svd(finger_jacobian(finger, q0[4:8])[:, [1, 2, 3]])[2][-1]
    target = q0.copy()
    target[5:8] += 0.3 * self_motion  # a target the fingertip need not move for
    moved = {}
    for gain in (1.0, 0.1):
        with World() as w:
            hand = SimHand(
                w,
                np.array([0.0, 0.0, 0.5]),
                (0, 0, 0, 1),
                q0,
                config=HandConfig(self_motion_gain=gain),
            )
            hand.set_grip(target, 0.3)
            for _ in range(60):  # 0.3 s
                hand.apply_servo()
                w.step()
            q = np.array(
                [p.getJointState(hand.body, j, physicsClientId=w.client)[0] for j in hand.joints]
            )
            moved[gain] = float((q[5:8] - q0[5:8]) @ self_motion)
    assert moved[1.0] > 0.2  # the plain joint servo goes most of the way
    assert moved[0.1] < 0.5 * moved[1.0], moved


def test_quaternion_round_trip_and_palm_down():
    R, quat = hand_orientation(0.3)
    assert R[:, 0] == pytest.approx([0, 0, -1])  # palm normal down
    assert np.allclose(R.T @ R, np.eye(3))
    assert matrix_to_quaternion(np.eye(3)) == pytest.approx((0, 0, 0, 1))


def view(
    length, width, height, yaw=0.0, shape="lump", flat_top=True, xy=(0.0, 0.0), round_=False
) -> Located:
    """What a camera might report of an object (the planner's only input)."""
    return Located(
        body_id=1,
        position_world_m=(xy[0], xy[1], height / 2),
        pixel=(0, 0),
        extents_m=(length, width, height),
        shape_class=shape,
        n_points=500,
        yaw_rad=yaw,
        top_z_m=height,
        flat_top=flat_top,
        round_footprint=round_,
    )


def test_the_planner_reads_only_what_the_camera_saw():
    params = inspect.signature(choose_grasp).parameters
    assert list(params)[0] == "view" and params["view"].annotation in (Located, "Located")
    assert "spec" not in params and not any(
        "ObjectSpec" in str(p.annotation) for p in params.values()
    )


def test_the_robot_sees_whether_an_object_is_still_on_its_table():
    # the retry loop's stop, from the camera alone: its footprint's centre within the square
    # top of the table, not past an edge
    assert seen_on_the_table(view(0.06, 0.06, 0.06))
    assert seen_on_the_table(view(0.06, 0.06, 0.06, xy=(0.44, -0.44)))
    assert not seen_on_the_table(view(0.06, 0.06, 0.06, xy=(0.47, 0.0)))
    assert not seen_on_the_table(view(0.06, 0.06, 0.06, xy=(0.0, -0.46)))


def test_a_pinch_squeezes_across_the_narrow_side():
    grasp = choose_grasp(view(0.063, 0.041, 0.105, yaw=0.0))  # a milk box, length along x
    assert grasp.kind == "pinch" and grasp.width_m == pytest.approx(0.041)
    assert abs(np.sin(grasp.yaw_rad)) == pytest.approx(1.0)  # squeeze along y
    assert grasp.reach_error_m < 0.002


def test_round_things_are_held_below_the_equator():
    grasp = choose_grasp(view(0.067, 0.067, 0.067, flat_top=False))  # a tennis ball
    assert grasp.contact_height_m < 0.067 / 2


def test_a_standing_box_too_long_to_reach_round_is_taken_from_above():
    can = choose_grasp(view(0.066, 0.066, 0.115, shape="cup"))
    assert can.side and can.kind == "wrap"
    cereal = choose_grasp(view(0.19, 0.06, 0.27, shape="cup"))  # the palm would stop 9.5 cm out
    assert not cereal.side and cereal.kind == "wrap"
    assert abs(np.sin(cereal.yaw_rad)) == pytest.approx(1.0)  # squeezed across its 6 cm


def test_a_wrap_the_fingers_cannot_close_round_the_object_becomes_a_pinch():
    # a lip balm standing (15 mm across, 7 cm tall): cup-shaped and tall, so the rule says a wrap
    # from the side, but held against the palm it lies closer than the bent fingers reach
    # (their closed posture 14 mm short of its targets; 0 of 10 held-out trials lifted)
    from hinst.grasp import GraspConfig, grasp_kind

    c = GraspConfig()
    balm = view(0.016, 0.016, 0.072, shape="cup", round_=True)
    assert grasp_kind(balm, c) == "wrap"
    g = choose_grasp(balm, c)
    assert g.kind == "fingertip" and g.side and g.reach_error_m <= c.wrap_max_reach_miss_m
    assert g.fingers_used == (False, True, False, True)
    # a glue stick (29 mm) and a can are still wrapped: the fingers reach round them
    for width_m in (0.029, 0.066):
        wrap = choose_grasp(view(width_m, width_m, 0.11, shape="cup", round_=True), c)
        assert wrap.kind == "wrap" and wrap.reach_error_m <= c.wrap_max_reach_miss_m
    # a wider pinch for a thing between: a 4 cm bottle wrap is kept, a 2.4 cm one pinched
    assert choose_grasp(view(0.024, 0.024, 0.1, shape="cup", round_=True), c).kind in (
        "wrap",
        "fingertip",
    )


def test_a_wrap_from_above_holds_a_box_above_its_centre_of_mass():
    gloves = choose_grasp(view(0.2, 0.1, 0.03))  # wider than the pinch serves: a wrap
    assert gloves.kind == "wrap" and gloves.contact_height_m > 0.6 * 0.03
    case = choose_grasp(view(0.054, 0.045, 0.022))  # a pinch across its side, at half height
    assert case.kind == "pinch" and case.contact_height_m <= 0.5 * 0.022 + 0.0025


def test_a_fingertip_pinch_holds_a_standing_thing_above_its_centre_of_mass():
    # two contacts let the object swing about the line through them: a C cell (26 x 50 mm)
    # pinched at half its height tipped and slipped out; above its centre of mass it hangs
    from dataclasses import replace

    from hinst.grasp import GraspConfig

    c = GraspConfig()
    cell = view(0.028, 0.028, 0.054)
    g = choose_grasp(cell, c)
    assert g.kind == "fingertip" and g.fingers_used == (False, True, False, True)
    assert 0.5 * 0.054 + 0.005 < g.contact_height_m <= 0.054 - c.tip_below_top_m + 1e-9
    at_half = choose_grasp(cell, replace(c, fingertip_above_centre=False))
    assert at_half.contact_height_m == pytest.approx(0.5 * 0.054)
    # taller (a 68 mm bottle), 3/4 of the height is under the bound: held there
    bottle = choose_grasp(view(0.03, 0.03, 0.068), c)
    assert bottle.kind == "fingertip"
    assert bottle.contact_height_m == pytest.approx(c.wrap_grasp_height * 0.068)
    # a low thing (a 16 mm bottle cap seen 20 mm tall) is not pinched at its top edge: as low
    # as the pads reach, with the rule or without it
    cap = view(0.03, 0.03, 0.02)
    assert choose_grasp(cap, c).contact_height_m == pytest.approx(c.min_tip_height_m)
    # a precision pinch (fingers along the row oppose the thumb) stays at half the height
    block = choose_grasp(view(0.06, 0.05, 0.054), c)
    assert block.kind == "pinch" and block.contact_height_m <= 0.5 * 0.054 + 0.0025


@pytest.mark.parametrize("diameter_m", [0.022, 0.026, 0.032])  # a grape, a jujube, a strawberry
def test_small_round_things_are_held_as_low_as_the_fingertips_reach(diameter_m):
    from hinst.hand_model import TIP_RADIUS_M

    grasp = choose_grasp(view(diameter_m, diameter_m, diameter_m, flat_top=False))
    assert grasp.kind == "fingertip"
    # the pads clear the table, and the contact is within 2 mm of the equator or below it
    assert TIP_RADIUS_M < grasp.contact_height_m <= max(diameter_m / 2, TIP_RADIUS_M + 0.002)


@pytest.mark.parametrize(("length_m", "overhang_m"), [(0.08, 0.032), (0.15, 0.055)])
def test_a_flat_object_is_pushed_by_the_palm_and_keeps_its_centre_on_the_table(
    length_m, overhang_m
):
    from hinst.grasp import PALM_FACE_X_M, GraspConfig
    from hinst.hand_model import HandGeometry, forward_kinematics

    c = GraspConfig()
    flat = view(length_m, length_m / 2, 0.012, shape="flat", xy=(0.25, 0.0))  # a cable, a phone
    push = choose_grasp(flat, c)
    assert push.kind == "edge" and push.push_to_m is not None
    # the palm's face ends the push where the object's back is: its front then overhangs by
    front = push.push_to_m[0] + PALM_FACE_X_M + length_m
    assert front - c.table_half_m == pytest.approx(overhang_m, abs=1e-6)
    assert front - c.table_half_m < length_m / 2  # its centre of mass stays on the table
    # only the palm meets it: the three fingers' tips are not in front of the palm's face
    tips = forward_kinematics(HandGeometry(), np.array(push.q_open))
    assert (tips[:3, 0] <= PALM_FACE_X_M).all()


@pytest.mark.parametrize(
    ("seen", "kind"),
    [
        (view(0.06, 0.05, 0.04), "pinch"),
        (view(0.026, 0.026, 0.026, flat_top=False), "fingertip"),  # a grape
        (view(0.13, 0.03, 0.03, flat_top=False), "pinch"),  # a thick rod: every finger along it
        # a marker: no thicker than a fingertip, long enough to overhang: a stick, taken at the
        # table's edge; too short for that (8 cm), it is pinched where it lies
        (view(0.13, 0.018, 0.018, flat_top=False), "edge"),
        (view(0.08, 0.015, 0.015), "pinch"),
        (view(0.067, 0.066, 0.12, shape="cup"), "wrap"),  # a can: tall
        (view(0.077, 0.077, 0.091, shape="cup"), "pinch"),  # a paper cup, from the side
        (view(0.2, 0.2, 0.2, flat_top=False), "wrap"),  # a 20 cm ball
        (view(0.15, 0.075, 0.008, shape="flat"), "edge"),  # a phone
        # a cereal box fallen on its broad face: too wide to straddle from above (19 cm), thin
        # enough to pinch across its 6 cm at the table's edge; standing, it is wrapped
        (view(0.28, 0.19, 0.063), "edge"),
        (view(0.195, 0.062, 0.272, shape="cup"), "wrap"),
    ],
)
def test_the_grasp_kind_rule(seen, kind):
    from hinst.grasp import grasp_kind

    assert grasp_kind(seen) == kind


def test_a_retry_chooses_a_firmer_grasp():
    from hinst.grasp import grasp_kind

    mug = view(0.08, 0.08, 0.095, shape="cup")
    assert grasp_kind(mug) == "pinch" and grasp_kind(mug, firmer=True) == "wrap"
    assert grasp_kind(view(0.06, 0.05, 0.04), firmer=True) == "wrap"
    # a 4 cm ball: the index and ring fingers would miss it, so a wrap from above would only
    # press the palm on its top; the retry keeps the pinch (and grips harder)
    ball = view(0.037, 0.036, 0.041, flat_top=False)
    assert grasp_kind(ball) == "pinch" and grasp_kind(ball, firmer=True) == "pinch"


@pytest.mark.parametrize(
    "seen",
    [
        view(0.0375, 0.0359, 0.065, round_=True),  # a standing D cell, as the camera saw it
        view(0.037, 0.036, 0.041, flat_top=False),  # a 4 cm ball
        view(0.05, 0.03, 0.03),  # a 5 x 3 x 3 cm box: a fingertip pinch at first
    ],
)
def test_a_retry_brings_the_fingers_row_in_onto_a_thing_shorter_than_it(seen):
    from hinst.grasp import GraspConfig
    from hinst.hand_model import HandGeometry, forward_kinematics

    c = GraspConfig()
    first = choose_grasp(seen, c)
    again = choose_grasp(seen, c, firmer=True)
    assert first.kind in ("pinch", "fingertip") and not first.side
    assert first.fingers_used == (False, True, False, True)  # the row's tips miss it
    assert again.kind == "pinch" and not again.side
    assert again.fingers_used == (True, True, True, True)
    # the closed index and ring tips lie the narrow spread either side of the middle one
    tips = forward_kinematics(HandGeometry(), np.array(again.q_close))
    for k in (0, 2):
        assert abs(tips[k, 1] - tips[1, 1]) == pytest.approx(c.narrow_spread_m, abs=2e-3)
    tips = forward_kinematics(HandGeometry(), np.array(first.q_close))
    assert abs(tips[0, 1] - tips[1, 1]) == pytest.approx(c.finger_spread_m, abs=2e-3)


@pytest.mark.parametrize(
    ("seen", "kind"),
    [
        (view(0.016, 0.016, 0.016, flat_top=False), "fingertip"),  # a marble: too short still
        (view(0.09, 0.06, 0.034), "wrap"),  # a bar of soap: the row reaches, the retry wraps
    ],
)
def test_a_retry_keeps_the_row_where_bringing_it_in_would_not_help(seen, kind):
    from hinst.grasp import GraspConfig

    again = choose_grasp(seen, GraspConfig(), firmer=True)
    assert again.kind == kind
    if kind == "fingertip":
        assert again.fingers_used == (False, True, False, True)


def test_a_box_pinched_from_above_holds_only_the_stiff_joints_where_the_fingertips_touch():
    from hinst.grasp import POSTURE_JOINTS, GraspConfig, choose_grasp
    from hinst.hand_model import POSTURE_JOINT

    bar = view(0.09, 0.06, 0.034)  # a bar of soap, flat-topped as seen
    plain = choose_grasp(bar, GraspConfig(box_thumb_at_touch=False))
    held = choose_grasp(bar)
    assert held.kind == "pinch" and not held.side
    assert held.thumb_at_touch and not plain.thumb_at_touch
    assert choose_grasp(bar, GraspConfig(posture_at_touch=True)).q_close == held.q_close
    assert POSTURE_JOINTS == (0, 4, 8, 12, 13) and sum(POSTURE_JOINT) == 5
    moved = [i for i in range(16) if abs(plain.q_close[i] - held.q_close[i]) > 1e-9]
    # the thumb's stiff joints turn on past the touch in the plain close target; held, they
    # stay where the fingertips touch, and every flexion joint keeps its target
    assert {12, 13} <= set(moved) <= set(POSTURE_JOINTS)
    assert held.q_open == plain.q_open
    # the thumb's j12 and j13 would turn 0.25 rad or more past the touch of a 6 cm bar
    assert abs(plain.q_close[12] - held.q_close[12]) > 0.2
    assert abs(plain.q_close[13] - held.q_close[13]) > 0.2
    # the last try's thumb_push closes the same pinch with the thumb's full push
    pushed = choose_grasp(bar, thumb_push=True)
    assert not pushed.thumb_at_touch and pushed.q_close == plain.q_close
    assert held.to_json()["thumb_held_at_touch"] is True


@pytest.mark.parametrize(
    ("what", "seen", "firmer"),
    [
        ("a round lump (a mango)", view(0.09, 0.07, 0.07, flat_top=False), False),
        ("a cup, from the side", view(0.08, 0.08, 0.1, shape="cup", round_=True), False),
        ("a wrap from above (gloves)", view(0.2, 0.1, 0.03), False),
        ("a fingertip pinch (a die)", view(0.016, 0.016, 0.016), False),
        ("the retry's wrap of a box", view(0.09, 0.06, 0.034), True),
    ],
)
def test_only_a_box_pinched_from_above_holds_the_thumb_at_the_touch(what, seen, firmer):
    from hinst.grasp import GraspConfig

    g = choose_grasp(seen, firmer=firmer)
    assert not g.thumb_at_touch, what
    # and its close is the one the rule without it plans
    assert g.q_close == choose_grasp(seen, GraspConfig(box_thumb_at_touch=False), firmer).q_close


def test_a_sticks_drag_keeps_the_thumbs_push():
    # a pencil the camera saw flat-topped: the drag from above presses it into the table
    from hinst.grasp import GraspConfig

    c = GraspConfig()
    pencil = view(0.19, 0.012, 0.012, yaw=0.7)
    g = choose_grasp(pencil, c)
    assert g.kind == "edge" and g.drag is not None and not g.thumb_at_touch
    assert g.q_close == choose_grasp(pencil, GraspConfig(box_thumb_at_touch=False)).q_close


def test_a_wrap_from_the_side_closes_on_a_round_objects_far_half_and_pulls_into_the_palm():
    # a power grasp: the fingertips aim beyond the object's axis, so that their contact normals
    # lean towards the palm (a pinch across the axis would leave the palm out of the grip)
    from hinst.grasp import PALM_FACE_X_M, GraspConfig

    c = GraspConfig()
    jar = view(0.07, 0.07, 0.12, shape="cup", flat_top=True, round_=True)
    grasp = choose_grasp(jar, c)
    assert grasp.side and grasp.kind == "wrap"
    axis_x = PALM_FACE_X_M + c.wrap_gap_m + 0.035  # the jar's axis in the hand frame
    tips = forward_kinematics(HandGeometry(), np.array(grasp.q_close))
    assert (tips[:, 0] > axis_x + 0.01).all()
    # the palm is placed for the jar's axis, not for the fingertips
    R, _ = hand_orientation(grasp.yaw_rad, side=True)
    axis_in_hand = R.T @ (np.array([0.0, 0.0, grasp.contact_height_m]) - grasp.palm_position_m)
    assert axis_in_hand[0] == pytest.approx(axis_x, abs=1e-6)
    # a box's flat side gives no such pull: its wrap closes on the axis, as a pinch does
    carton = choose_grasp(view(0.07, 0.07, 0.12, shape="cup", flat_top=True), c)
    tips = forward_kinematics(HandGeometry(), np.array(carton.q_close))
    assert carton.kind == "wrap" and abs(tips[1, 0] - axis_x) < 0.002


def test_letting_go_of_a_round_objects_far_half_the_tips_open_beyond_it():
    # opening straight back to the pre-shape, the thumb behind a wrapped bottle's far half drew
    # it along, and the hand backing off dragged it 9 cm (catalog medicine_bottle_large, seed
    # 0). Letting go, every tip's centre opens beyond the far side (aimed a pad beyond it; the
    # fingers reach 5 mm beyond at this span) and wider than the pre-shape; a box's wrap and a
    # pinch let go to their pre-shape
    from hinst.grasp import PALM_FACE_X_M, GraspConfig

    c = GraspConfig()
    bottle = choose_grasp(view(0.07, 0.07, 0.12, shape="cup", flat_top=True, round_=True), c)
    far_side_x = PALM_FACE_X_M + c.wrap_gap_m + 0.07
    tips = forward_kinematics(HandGeometry(), np.array(bottle.q_release))
    assert (tips[:, 0] > far_side_x).all(), tips
    open_tips = forward_kinematics(HandGeometry(), np.array(bottle.q_open))
    assert tips[1, 2] - tips[3, 2] > open_tips[1, 2] - open_tips[3, 2]
    carton = choose_grasp(view(0.07, 0.07, 0.12, shape="cup", flat_top=True), c)
    pinch = choose_grasp(view(0.06, 0.04, 0.05), c)
    assert carton.q_release is None and pinch.q_release is None


@pytest.mark.parametrize(
    ("seen", "strip"),
    [
        (view(0.31, 0.035, 0.010, yaw=0.9, shape="flat"), True),  # a 30 cm ruler, as seen
        (view(0.21, 0.045, 0.017, yaw=0.4), True),  # a 21 cm x 4.3 cm x 13 mm box, as seen
        (view(0.15, 0.075, 0.008, yaw=0.4, shape="flat"), False),  # a phone: 2 cm overhang
        (view(0.17, 0.045, 0.026, yaw=0.4), False),  # a remote: higher than a pad
        (view(0.09, 0.035, 0.010, yaw=0.4, shape="flat"), False),  # too short to overhang
    ],
)
def test_a_long_narrow_low_strip_is_dragged_to_the_edge_like_a_stick(seen, strip):
    # pushed broadside by the palm, a strip overhangs by the rule's share of its width, too
    # little for the thumb's pad below it: it is dragged and turned to overhang along its length
    from hinst.grasp import GraspConfig, is_a_stick

    c = GraspConfig()
    assert is_a_stick(seen, c) is strip
    first = choose_grasp(seen, c)
    if strip:
        assert first.kind == "edge" and first.drag is not None and first.push_to_m is not None
    else:
        assert first.drag is None
    assert is_a_stick(seen, GraspConfig(stick_edge=False)) is False


def test_a_stick_is_dragged_to_the_edge_turned_along_it_then_pinched_at_its_middle_height():
    # a pen as the camera sees it (14.3 cm, 15 mm thick, flat-topped as often as round), its
    # axis at 0.9 rad: a pinch from above at its centre turns it by -0.9 rad about the pinch
    # centre and drags it until its front end is as far past the edge as the palm would push
    from hinst.geometry import pivoted
    from hinst.grasp import GraspConfig, is_a_stick

    c = GraspConfig()
    length = 0.143
    pen = view(length, 0.015, 0.015, yaw=0.9, xy=(0.02, -0.01))
    assert is_a_stick(pen, c)
    drag = choose_grasp(pen, c)
    assert drag.kind == "edge" and drag.push_to_m is not None and drag.drag is not None
    centre, turn = drag.drag
    assert turn == pytest.approx(-0.9) and centre[:2] == pytest.approx((0.02, -0.01))
    assert sum(drag.fingers_used[:3]) == 3  # the pinch from above: every finger along it
    turned = pivoted(np.array(drag.palm_position_m), np.array(centre), (0, 0, 1), turn)
    moved = drag.push_to_m[0] - turned[0]
    assert drag.push_to_m[1] == pytest.approx(turned[1])
    front = 0.02 + length / 2 + moved  # once turned along +x, then dragged
    assert front - c.table_half_m == pytest.approx(c.edge_overhang_m + c.push_extra_m)
    # once over and along the edge's normal: the pinch of the overhang's middle at its middle
    # height, from beyond the edge across its axis, the middle finger and the thumb
    x = c.table_half_m + 0.055 - length / 2
    over = view(length, 0.015, 0.015, yaw=0.05, xy=(x, 0.0))
    pinch = choose_grasp(over, c)
    assert pinch.kind == "edge" and pinch.push_to_m is None and pinch.drag is None
    assert pinch.side and pinch.fingers_used == (False, True, False, True)
    assert pinch.contact_height_m == pytest.approx(0.0075)
    R = matrix_from_quaternion(pinch.palm_orientation_xyzw)
    assert R[:, 2] @ np.array([-np.sin(0.05), np.cos(0.05), 0.0]) == pytest.approx(1.0)
    tip = np.array(pinch.palm_position_m) + R @ np.array([c.tip_depth_m, 0.0, 0.0])
    assert tip[0] > c.table_half_m + 0.012  # the fingertips beyond the edge, clear of it
    assert pinch.hang_m > 0.10 and pinch.pivot_m[0] == pytest.approx(x - length / 2, abs=1e-3)
    # not aligned (30 degrees), the stick is dragged again
    assert choose_grasp(view(length, 0.015, 0.015, yaw=0.52, xy=(x, 0.0)), c).drag is not None


def test_an_edge_grasp_retry_pushes_more_of_a_long_object_over_the_edge():
    # a 23.5 cm, 450 g hardback hung from a 4.5 cm overhang and slipped or dropped; the retry
    # pushes it out as far as the rule allows (40 % of its length, less 1 cm)
    from hinst.grasp import GraspConfig

    c = GraspConfig()
    overhang = 0.045
    x = c.table_half_m + overhang - 0.235 / 2
    book = view(0.235, 0.155, 0.025, shape="flat", xy=(x, 0.0))
    first = choose_grasp(book, c)
    assert first.kind == "edge" and first.push_to_m is None  # enough overhangs for a first try
    retry = choose_grasp(book, c, firmer=True)
    assert retry.kind == "edge" and retry.push_to_m is not None  # pushed further
    # a short one (a coiled cable) already overhangs all the rule allows: the retry is the same
    cable = view(0.084, 0.083, 0.018, shape="flat", xy=(c.table_half_m + 0.034 - 0.042, 0.0))
    assert choose_grasp(cable, c, firmer=True) == choose_grasp(cable, c)


@pytest.mark.parametrize(("thickness_m", "span_m"), [(0.005, 0.005), (0.012, 0.012), (0.03, 0.024)])
def test_the_edge_pinch_squeezes_a_thin_thing_a_pads_width_past_its_touch(thickness_m, span_m):
    # the grip is the gain times how far the joints are short of their targets: with the pads
    # touching as the target, a 5 mm cork coaster was squeezed 5 mm past the touch and its
    # touch faded (3 of 10 not lifted); the target lies at least a pad's diameter past it
    from hinst.grasp import GraspConfig
    from hinst.hand_model import TIP_RADIUS_M, HandGeometry, forward_kinematics

    c = GraspConfig()
    overhang = 0.045
    length = 0.12
    seen = view(
        length, 0.09, thickness_m, shape="flat", xy=(c.table_half_m + overhang - length / 2, 0.0)
    )
    g = choose_grasp(seen, c)
    assert g.kind == "edge" and g.push_to_m is None  # the pinch of the overhang
    tips = forward_kinematics(HandGeometry(), np.array(g.q_close))
    span = tips[1, 2] - tips[3, 2]  # the middle finger's and the thumb's along the squeeze axis
    assert span == pytest.approx(span_m, abs=0.0015)
    assert thickness_m + 2 * TIP_RADIUS_M - span >= c.edge_min_squeeze_m - 0.0015  # past the touch


@pytest.mark.parametrize(
    "seen",
    [
        view(0.104, 0.102, 0.103, shape="cup"),  # a 10 cm paper box, from the side
        view(0.07, 0.05, 0.04),  # a pinch from above
        view(0.10, 0.10, 0.10, flat_top=False),  # a ball wrapped from above
    ],
)
def test_the_open_hand_straddles_the_object(seen):
    # the pre-shaped middle fingertip and thumb lie outside the object's outline across the
    # squeeze axis (its half-width above the contact and a pad): the thumb opens less far
    # than the fingers, and on a 10 cm box from the side it lay 5 mm inside it and landed on
    # the face towards the palm
    from hinst.geometry import matrix_from_quaternion
    from hinst.grasp import TIP_RADIUS_M

    g = choose_grasp(seen)
    R = matrix_from_quaternion(g.palm_orientation_xyzw)
    tips = (
        np.array(g.palm_position_m) + forward_kinematics(HandGeometry(), np.array(g.q_open)) @ R.T
    )
    axis = R[:, 2]  # the squeeze axis in the world
    centre = np.array([seen.position_world_m[0], seen.position_world_m[1], g.contact_height_m])
    across = (tips - centre) @ axis
    half = seen.extents_m[1] / 2 if seen.flat_top else seen.extents_m[2] / 2
    middle, thumb = across[1], across[3]
    assert middle > half + TIP_RADIUS_M and -thumb > half + TIP_RADIUS_M, (g.kind, across)


@pytest.mark.parametrize("width_m, height_m", [(0.076, 0.11), (0.082, 0.095), (0.06, 0.08)])
def test_a_cup_is_pinched_from_the_side_a_wraps_gap_from_the_palm(width_m, height_m):
    # pinched at the fingertips' full depth (its near side 3 cm from the palm), a 250 g glass
    # slid in the hand as its weight came on and was set down elsewhere
    # (benchmarks/side_pinch_depth.py): the pinch holds a cup where the palm would stop it
    from dataclasses import replace

    from hinst.geometry import matrix_from_quaternion
    from hinst.grasp import PALM_FACE_X_M, GraspConfig
    from hinst.hand_model import TIP_RADIUS_M

    c = GraspConfig()
    seen = view(width_m, width_m, height_m, shape="cup", round_=True)

    def gap(config):
        g = choose_grasp(seen, config)
        assert g.kind == "pinch" and g.side
        normal = matrix_from_quaternion(g.palm_orientation_xyzw)[:, 0]
        target = np.array([0.0, 0.0, g.contact_height_m])
        depth = float((target - np.array(g.palm_position_m)) @ normal)
        return depth - PALM_FACE_X_M - width_m / 2, g.reach_error_m

    near, miss = gap(c)
    assert near == pytest.approx(c.wrap_gap_m, abs=5e-4)
    assert miss < 0.5 * TIP_RADIUS_M  # the bent fingers still close on it
    far, _ = gap(replace(c, side_pinch_at_palm=False))
    assert far == pytest.approx(c.tip_depth_m - PALM_FACE_X_M - width_m / 2, abs=5e-4)
