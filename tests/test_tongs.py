"""Tool use with tongs (paper Fig. 5B, S6; SPEC 6): the tongs' physics, the pressure/angle
criterion, and the three outcomes of Fig. S6 (success, tongs dropped, not released)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hinst.experiments.tongs import lemon, run_tongs
from hinst.tool_policies import ScriptedToolConfig, ScriptedToolPolicy, ToolLevel, instinct_policy
from hinst.tooluse import (
    CriterionConfig,
    PressureAngleCriterion,
    ToolPhase,
    fit_criterion,
)

pytestmark = pytest.mark.sim


# -- the tongs -------------------------------------------------------------------------------
@pytest.fixture()
def world():
    from hinst.sim.world import World

    w = World()
    yield w
    w.close()


def _steps(world, tongs, n: int, push=None) -> None:
    for _ in range(n):
        tongs.before_step()
        if push is not None:
            push()
        world.step()


def test_tongs_are_kitchen_tongs():
    from hinst.sim.tools import TongsConfig

    c = TongsConfig()
    assert 0.06 <= c.mass_kg <= 0.10
    assert c.arm_length_m == pytest.approx(0.22)
    assert 0.08 < c.pad_gap_m(c.open_stop_opening_rad) < 0.11  # wide open for a lemon
    assert c.pad_gap_m(c.closed_stop_opening_rad) < 0.01  # the pads (almost) meet
    # closing the pads takes a 2-6 N squeeze 4 cm below the hinge
    full = c.spring_torque_nm(c.closed_stop_opening_rad) / 0.04
    assert 2.0 <= full <= 6.0


def test_spring_opens_the_tongs_at_rest(world):
    from hinst.sim.tools import Rack, Tongs

    tongs = Tongs(world, (0.0, 0.0, 0.3), opening_rad=0.15)
    Rack(tongs)
    assert tongs.pad_gap_m() < 0.04
    _steps(world, tongs, 100)
    c = tongs.config
    assert tongs.opening_rad() == pytest.approx(c.open_stop_opening_rad, abs=0.01)
    assert tongs.pad_gap_m() > 0.09
    # and it stays there (stable explicit torques)
    _steps(world, tongs, 200)
    assert tongs.opening_rad() == pytest.approx(c.open_stop_opening_rad, abs=0.01)


def test_squeezing_the_arms_closes_the_tips(world):
    import pybullet as p

    from hinst.sim.tools import Rack, Tongs

    tongs = Tongs(world, (0.0, 0.0, 0.3))
    Rack(tongs)
    gaps = {}
    for force in (1.0, 5.0):
        state = {"f": force}

        def push(state=state):
            # press arm "b" towards arm "a", 4 cm below the hinge, on its outer face
            ls = p.getLinkState(tongs.body, tongs.arm_link, physicsClientId=world.client)
            at, _ = p.multiplyTransforms(ls[4], ls[5], [-0.0105, 0, -0.04], [0, 0, 0, 1])
            inward = np.array(p.getMatrixFromQuaternion(ls[5])).reshape(3, 3)[:, 0]
            p.applyExternalForce(
                tongs.body,
                tongs.arm_link,
                list(state["f"] * inward),
                at,
                p.WORLD_FRAME,
                physicsClientId=world.client,
            )

        _steps(world, tongs, 200, push)
        gaps[force] = tongs.pad_gap_m()
    assert gaps[1.0] > 0.09  # below the spring's preload: still open
    assert gaps[5.0] < 0.01  # the tips closed


def test_every_link_of_the_tongs_falls_with_g(world):
    from hinst.sim.tools import Rack, Tongs

    tongs = Tongs(world, (0.0, 0.0, 0.5))
    rack = Rack(tongs)
    _steps(world, tongs, 20)
    z0 = tongs.hinge_pose()[0][2]
    rack.release()
    _steps(world, tongs, 40)  # 0.2 s of free fall
    drop = z0 - tongs.hinge_pose()[0][2]
    assert drop == pytest.approx(0.5 * 9.81 * 0.2**2, rel=0.05)
    assert tongs.opening_rad() == pytest.approx(tongs.config.open_stop_opening_rad, abs=0.02)


# -- the criterion on synthetic curves ----------------------------------------------------------
def _knee(n: int = 60, knee: int = 30, soft: float = 0.8, hard: float = 30.0):
    """Closing at 0.01 rad/tick on a soft load, then blocked: angle stalls, pressure climbs."""
    angle = np.empty(n)
    pressure = np.empty(n)
    a, p = 0.0, 2.0
    for k in range(n):
        if k < knee:
            a += 0.01
            p += soft * 0.01
        else:
            a += 0.0003
            p += hard * 0.003 / 3.0  # 0.03 V/tick on a nearly still hand
        angle[k], pressure[k] = a, p
    return pressure, angle


def _outputs(pressure, angle, stiff: bool = False, config: CriterionConfig | None = None):
    crit = PressureAngleCriterion(config, stiff=stiff)
    return [crit.update(p, a) for p, a in zip(pressure, angle, strict=True)]


def test_criterion_reports_plus_one_at_the_knee():
    pressure, angle = _knee()
    out = _outputs(pressure, angle)
    hits = [k for k, o in enumerate(out) if o != 0]
    assert [out[k] for k in hits] == [1]
    c = CriterionConfig()  # as soon as the window has seen the knee and the change is confirmed
    assert 30 <= hits[0] <= 30 + c.window_ticks + c.confirm_ticks


def test_criterion_reports_minus_one_at_the_reverse():
    # releasing: the pressure falls on a still hand, then the fingers open with the tool
    pressure, angle = _knee()
    out = _outputs(pressure[::-1], angle[::-1], stiff=True)
    hits = [k for k, o in enumerate(out) if o != 0]
    assert [out[k] for k in hits] == [-1]
    c = CriterionConfig()
    assert 30 <= hits[0] <= 30 + c.window_ticks + c.confirm_ticks


def test_criterion_is_quiet_on_a_soft_load_and_on_a_still_hand():
    n = 80
    angle = np.linspace(0.0, 0.8, n)
    assert set(_outputs(2.0 + 0.8 * angle, angle)) == {0}  # compliant all the way
    rng = np.random.default_rng(0)
    noise = 2.1 + rng.normal(0.0, 0.0004, n)  # a held tool: sensor noise only
    assert set(_outputs(noise, np.full(n, 0.5), stiff=True)) == {0}
    assert set(_outputs(noise, np.full(n, 0.5), stiff=False)) == {0}


def test_criterion_config_is_checked():
    with pytest.raises(ValueError, match="fall_v_per_rad"):
        CriterionConfig(rise_v_per_rad=1.0, fall_v_per_rad=2.0)
    with pytest.raises(ValueError, match="angle_floor"):
        CriterionConfig(angle_floor_rad=0.0)


def _synthetic_run(knee: int = 40, n: int = 100) -> pd.DataFrame:
    """A recorded squeeze then release with the knee at ``knee`` ticks (ground truth)."""
    p_sq, a_sq = _knee(n, knee)
    p_rel, a_rel = p_sq[::-1], a_sq[::-1]
    contact = np.r_[np.arange(n) >= knee, np.arange(n) < n - knee]
    gap = np.r_[0.09 - 0.001 * np.minimum(np.arange(n), knee), np.zeros(n)]
    gap[n:] = gap[:n][::-1]
    return pd.DataFrame(
        {
            "phase": [ToolPhase.SQUEEZE.value] * n + [ToolPhase.RELEASE.value] * n,
            "pressure_sum_v": np.r_[p_sq, p_rel],
            "angle_sum_rad": np.r_[a_sq, a_rel],
            "kp_nm_per_rad": np.r_[np.linspace(0.1, 1.0, n), np.linspace(1.0, 0.1, n)],
            "closure": 1.0,
            "tip_contact": contact,
            "tip_gap_m": gap,
        }
    )


def test_fit_puts_the_thresholds_between_soft_and_stiff():
    fit = fit_criterion([_synthetic_run(40), _synthetic_run(50)])
    c = fit.config
    assert 0.8 / 1.4 < c.fall_v_per_rad <= c.rise_v_per_rad < 0.09 / 0.0043
    assert fit.rise_samples["0"] > 0 and fit.rise_samples["1"] > 0
    pressure, angle = _knee()
    assert 1 in _outputs(pressure, angle, config=c)


# -- the task ------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def instinct_runs():
    return [run_tongs(instinct_policy(), lemon(), seed=seed) for seed in range(4)]


def test_instinct_picks_the_lemon_every_time_with_the_tongs_kept(instinct_runs):
    """Grasping the tongs and picking the lemon with them works in every run (the release:
    below)."""
    steps = [r.steps for r, _ in instinct_runs]
    assert all(s[:2] == (True, True) for s in steps), steps
    assert all(r.failure in (None, "not_released") for r, _ in instinct_runs)
    for r, _ in instinct_runs:  # firm but gentle on the tool
        assert r.kp_tool_nm_per_rad < r.kp_contact_nm_per_rad


def test_instinct_releases_the_lemon_with_the_tongs_kept(instinct_runs):
    """The paper's release: open until the separation inflection, keep the tongs. (A gap until
    2026-12-18: the criterion started the release assuming the pinch stiff, and the fingers'
    angle change with little fall of pressure as the tongs turned in the hand read as the
    separation at its first chance, with the pads still squeezing: 1 of seeds 0-7 released
    (0 with the criterion's fit before).
    It now reads the load first, ``reset(stiff=None)``.)"""
    released = [r for r, _ in instinct_runs if r.success]
    # the paper's instinct releases the object: in most runs at least
    assert len(released) > len(instinct_runs) / 2, [r.failure for r, _ in instinct_runs]
    for r in released:  # the release stops at the criterion
        assert r.kp_release_nm_per_rad is not None
    _, trace = next((r, t) for r, t in instinct_runs if r.success)
    # on release, the separation inflection is reported close to the real separation
    t = trace.t_s
    release = trace[trace.phase == ToolPhase.RELEASE.value]
    minus = release.index[release.criterion == -1]
    assert len(minus) == 1
    parted = release.index[~release.tip_contact][0]
    assert abs(t[minus[0]] - t[parted]) <= 0.2
    assert trace.tongs_in_hand.iloc[minus[0] :].all()


def test_the_trace_shows_the_contact_inflection_before_the_lift(instinct_runs):
    _, trace = instinct_runs[0]
    assert {"ratio_v_per_rad", "criterion", "tip_gap_m", "tip_contact", "tongs_in_hand"} <= set(
        trace.columns
    )
    first_lift = trace.index[trace.phase == ToolPhase.LIFT.value][0]
    squeeze = trace.loc[:first_lift]
    plus = squeeze.index[(squeeze.criterion == 1) & (squeeze.phase == ToolPhase.SQUEEZE.value)]
    assert len(plus) == 1
    onset = squeeze.index[squeeze.tip_contact][0]  # both pads on the lemon (ground truth)
    t = trace.t_s
    assert 0.0 <= t[plus[0]] - t[onset] <= 0.3
    # the ratio jumps at the knee: compliant before, stiff after
    before = trace.ratio_v_per_rad.iloc[onset - 8 : onset - 2]
    after = trace.ratio_v_per_rad.iloc[plus[0] : plus[0] + 5]
    assert before.max() < after.max() / 2


def test_scripted_opening_fully_at_release_drops_the_tongs():
    policy = ScriptedToolPolicy(ScriptedToolConfig(release=ToolLevel(0.0, 0.08)))
    result, trace = run_tongs(policy, lemon(), seed=0)
    assert result.steps == (True, True, False)
    assert result.failure == "tongs_dropped"
    assert not trace.tongs_in_hand.iloc[-1]


def test_scripted_never_opening_enough_does_not_release():
    policy = ScriptedToolPolicy(ScriptedToolConfig(release=ToolLevel(1.0, 1.0)))
    result, trace = run_tongs(policy, lemon(), seed=0)
    assert result.steps == (True, True, False)
    assert result.failure == "not_released"
    assert trace.tip_contact.iloc[-1] and trace.tongs_in_hand.iloc[-1]


def test_gripping_the_tongs_too_tightly_hinders_picking_the_object():
    # paper: "too tight that would hinder grabbing the bread in the subsequent step"
    policy = ScriptedToolPolicy(ScriptedToolConfig(grasp=ToolLevel(1.0, 0.5)))
    result, trace = run_tongs(policy, lemon(), seed=0)
    assert result.picked_tongs and not result.picked_object
    assert result.failure == "object_not_gripped"
    carry = trace[trace.phase == ToolPhase.CARRY.value]
    assert carry.tip_gap_m.iloc[-1] < 2 * lemon().size_m[0]  # narrower than the lemon


def test_same_seed_same_run():
    a, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=3)
    b, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=3)
    assert a.to_dict() == b.to_dict()
    c, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=4)  # and the seed matters
    assert c.to_dict() != a.to_dict()


@pytest.mark.slow
def test_calibration_runs_give_the_default_thresholds():
    from hinst.experiments.criterion_calibration import calibrate_criterion

    fit = calibrate_criterion()
    default = CriterionConfig()
    assert fit.config.rise_v_per_rad == pytest.approx(default.rise_v_per_rad, rel=0.02)
    assert fit.config.fall_v_per_rad == pytest.approx(default.fall_v_per_rad, rel=0.02)


def test_the_robot_aims_the_tongs_where_its_camera_sees_the_lemon(monkeypatch):
    """The tongs scene plans from its RGB-D frame: the lemon is located a few millimetres
    from where it is (the judge records how far), and if the camera saw it 5 cm away the
    pads would come down there and grip nothing."""
    import dataclasses

    from hinst.experiments.tongs import TongsEpisode

    result, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=0)
    assert set(result.locating_error_mm) == {"squeeze", "release", "pads"}
    assert 0.0 < result.locating_error_mm["squeeze"] < 10.0

    look = TongsEpisode.look

    def seen_elsewhere(self):
        obj, tray = look(self)
        x, y, z = obj.position_world_m
        return dataclasses.replace(obj, position_world_m=(x, y + 0.05, z)), tray

    monkeypatch.setattr(TongsEpisode, "look", seen_elsewhere)
    moved, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=0)
    assert moved.picked_tongs and not moved.picked_object, moved.failure
    assert moved.failure == "object_not_gripped"


def test_pad_b_follows_from_the_fingertips_on_its_arm():
    """Tips one radius outside arm "b"'s outer face, at three depths, give the arm's angle
    and so its pad, whatever the closing axis's direction and the hinge's place."""
    import math

    from hinst.experiments.tongs_sensing import pad_from_fingertips
    from hinst.hand_model import TIP_RADIUS_M
    from hinst.sim.tools import TongsConfig

    tc = TongsConfig()
    hinge = np.array([0.1, -0.05, 0.3])
    u = np.array([math.cos(0.4), math.sin(0.4), 0.0])  # the closing axis, a to b
    w = tc.hinge_gap_m + tc.arm_thickness_m
    below = 0.045
    for h_b, h_a in ((0.26, 0.21), (0.2, 0.25)):

        def on_arm(depth, h, side):
            return (
                hinge
                + side * (w * math.cos(h) + depth * math.sin(h) + TIP_RADIUS_M) * u
                - [
                    0.0,
                    0.0,
                    depth,
                ]
            )

        row = np.array([on_arm(d, h_b, 1.0) for d in (0.017, below, 0.074)])
        thumb = on_arm(below, h_a, -1.0)
        x, z = tc.pad_face_local_m()
        expect = hinge - (x * math.cos(h_b) + z * math.sin(h_b)) * u
        expect[2] = hinge[2] + z * math.cos(h_b) - x * math.sin(h_b)
        got = pad_from_fingertips(thumb, row, tc, below)
        assert np.allclose(got, expect, atol=1e-4), (got - expect) * 1000
        # the gap between the pads at this arm's angle is the tongs' own
        assert abs((got - hinge) @ u - tc.pad_gap_m(2 * h_b) / 2) < 1e-4


def test_the_robot_senses_the_pads_it_holds_within_a_centimetre():
    result, _ = run_tongs(ScriptedToolPolicy(), lemon(), seed=1)
    assert 0.0 < result.locating_error_mm["pads"] < 10.0, result.locating_error_mm


def test_from_an_unknown_load_the_first_reading_sets_the_state_without_a_report():
    """After reset(stiff=None) a compliant reading is not a separation and a stiff one not a
    contact; a change from the state so read is reported."""
    c = CriterionConfig(window_ticks=2, settle_ticks=0, confirm_ticks=2)
    crit = PressureAngleCriterion(c, stiff=None)
    outs = []
    angle, pressure = 0.0, 1.0
    for _ in range(8):  # the fingers open, the pressure barely changes: compliant
        angle -= 0.01
        outs.append(crit.update(pressure, angle))
    assert outs == [0] * 8 and not crit.stiff
    for _ in range(6):  # the angle stops, the pressure rises: stiff, a contact from compliant
        pressure += 0.05
        outs.append(crit.update(pressure, angle))
    assert 1 in outs[8:] and crit.stiff
    crit.reset(stiff=None)
    outs = [crit.update(1.0 + 0.05 * k, 0.0) for k in range(8)]  # stiff read: no report
    assert outs == [0] * 8 and crit.stiff
    outs = [crit.update(1.4, -0.01 * k) for k in range(1, 9)]  # then compliant: a separation
    assert -1 in outs
