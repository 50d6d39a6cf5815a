"""The Romano et al. 2011 peer controller on synthetic signals (and one simulated pick-up)."""

from __future__ import annotations

import math

import pytest

from hinst.instinct import GraspState, GripCommand, Phase, TactileReading
from hinst.romano import RomanoConfig, RomanoController, chebyshev1_bandpass

P0, I0 = 1.0, 0.6  # pressure and interface baselines (V)
SPAN, F_SAT = 0.8, 8.0  # the pressure layer's transfer curve (V, N)
DT = 0.02
SLIP_STEP = 1.002**20  # target factor per slip tick


def volts(force_n: float) -> float:
    """Pressure volts for a fingertip force (the sensor's curve, without lag or dead zone)."""
    return P0 + SPAN * (1.0 - math.exp(-force_n / F_SAT))


class Feed:
    """Feeds a controller four fingers' forces (index, middle, ring, thumb) tick by tick."""

    def __init__(self, controller: RomanoController | None = None) -> None:
        self.c = controller or RomanoController()
        self.t = 0.0
        self.log: list[GripCommand] = []

    def run(self, phase: Phase, forces, ticks: int = 1) -> GripCommand:
        cmd = None
        for _ in range(ticks):
            p = [volts(f) for f in forces]
            cmd = self.c.update(TactileReading(self.t, p, [I0] * 4, phase))
            self.log.append(cmd)
            self.t += DT
        return cmd

    def approach(self, ticks: int = 20) -> GripCommand:
        return self.run(Phase.APPROACH, [0.0] * 4, ticks)

    def grasp(self, window_each_n: float = 0.75, hold_each_n: float | None = None) -> GripCommand:
        """Approach, close 5 ticks in air, touch (the window force on every finger through the
        0.2 s hardness window), then hold ``hold_each_n`` a finger (the target) until stable."""
        self.approach()
        self.run(Phase.GRASP, [0.0] * 4, 5)
        self.run(Phase.GRASP, [window_each_n] * 4, 10)  # the target is set on the 10th tick
        hold = self.c.target_n / 4 if hold_each_n is None else hold_each_n
        for _ in range(40):
            cmd = self.run(Phase.GRASP, [hold] * 4)
            if self.c.target_n is not None and cmd.stable:
                return cmd
        return cmd


def stable_feed(window_each_n: float = 0.75) -> Feed:
    f = Feed()
    f.grasp(window_each_n)
    f.run(Phase.GRASP, [f.c.target_n / 4] * 4, 20)  # the settle before lifting
    assert f.log[-1].stable
    return f


# -- approach and contact --------------------------------------------------------------------
def test_no_contact_during_approach():
    f = Feed()
    cmd = f.approach()
    assert cmd.state is GraspState.NO_CONTACT
    assert cmd.closure == 0.0 and not cmd.stable and not cmd.failed
    assert cmd.kp_nm_per_rad == pytest.approx(RomanoConfig().kp_initial_nm_per_rad)
    assert f.c.baseline == pytest.approx([P0] * 4)
    assert f.c.grip_force_n == pytest.approx(0.0, abs=1e-12)


def test_force_estimate_inverts_the_transfer_curve():
    f = Feed()
    f.approach()
    forces = [0.3, 1.5, 4.0, 12.0]
    f.run(Phase.GRASP, forces)
    assert f.c.force_n == pytest.approx(forces, rel=1e-9)
    assert f.c.grip_force_n == pytest.approx(sum(forces), rel=1e-9)


def test_force_estimate_uses_the_measured_baseline():
    c = RomanoController()
    offset = 0.013  # this sensor's no-contact level is a little high
    for k in range(10):
        c.update(TactileReading(k * DT, [P0 + offset] * 4, [I0] * 4, Phase.APPROACH))
    assert c.baseline == pytest.approx([P0 + offset] * 4)
    c.update(TactileReading(0.2, [P0 + offset] * 4, [I0] * 4, Phase.GRASP))
    assert c.grip_force_n == pytest.approx(0.0, abs=1e-9) and not c.contact
    c.update(TactileReading(0.22, [volts(2.0) + offset] * 4, [I0] * 4, Phase.GRASP))
    assert c.force_n == pytest.approx([2.0] * 4, rel=1e-9)


def test_closure_ramps_at_2_per_second_while_closing():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 10)
    closures = [m.closure for m in f.log[-10:]]
    assert closures == pytest.approx([0.04 * (k + 1) for k in range(10)])
    assert all(m.state is GraspState.NO_CONTACT for m in f.log[-10:])


def test_contact_needs_more_than_0_1_n_on_a_finger():
    f = Feed()
    f.approach()
    cmd = f.run(Phase.GRASP, [0.09, 0.0, 0.0, 0.09])
    assert cmd.state is GraspState.NO_CONTACT and not f.c.contact
    cmd = f.run(Phase.GRASP, [0.11, 0.0, 0.0, 0.0])
    assert cmd.state is GraspState.UNSTABLE and f.c.contact
    assert not f.c.both_sides  # the thumb does not touch yet
    f.run(Phase.GRASP, [0.11, 0.0, 0.0, 0.11])
    assert f.c.both_sides


def test_closing_harder_once_the_closure_is_complete_without_contact():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 25)  # closure reaches 1 on tick 25
    kp0 = RomanoConfig().kp_initial_nm_per_rad
    assert f.log[-1].closure == pytest.approx(1.0)
    assert all(m.kp_nm_per_rad == pytest.approx(kp0) for m in f.log)
    cmd = f.run(Phase.GRASP, [0.0] * 4, 10)
    assert cmd.closure == 1.0
    assert cmd.kp_nm_per_rad == pytest.approx(kp0 + 10 * 0.5 * DT)  # 0.5 N m/rad per s


# -- load: hardness target, force loop, stable -----------------------------------------------
@pytest.mark.parametrize(
    "peak_each_n, target_n",
    [
        (0.2, 2.4),  # soft: 1.5 x 0.8 N -> the 2.4 N floor
        (0.75, 4.5),  # 1.5 x 3 N
        (0.9, 5.4),
        (2.0, 6.0),  # hard: capped at 6 N
    ],
)
def test_hardness_sets_the_initial_target(peak_each_n, target_n):
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    # the window: 10 ticks of contact, from closure 0.2 (the last without) to 0.6
    f.run(Phase.GRASP, [peak_each_n] * 4, 9)
    assert f.c.target_n is None  # still measuring
    assert all(m.state is GraspState.UNSTABLE for m in f.log[-9:])
    f.run(Phase.GRASP, [peak_each_n] * 4)
    assert f.c.hardness_n_per_closure == pytest.approx(4 * peak_each_n / 0.4)
    assert f.c.target_n == pytest.approx(target_n)


def test_harder_objects_get_a_firmer_target():
    targets = []
    for peak in (0.3, 0.6, 0.9, 1.2):
        f = Feed()
        f.approach()
        f.run(Phase.GRASP, [0.0] * 4, 5)
        f.run(Phase.GRASP, [peak] * 4, 10)
        targets.append(f.c.target_n)
    assert targets == sorted(targets) and targets[0] < targets[-1]
    assert all(2.4 <= t <= 6.0 for t in targets)


def test_force_loop_raises_kp_below_target_and_lowers_it_above():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [0.75] * 4, 10)  # target 4.5 N
    k_i = RomanoConfig().force_integral_gain_nm_per_rad_per_n_s
    kp0 = f.log[-1].kp_nm_per_rad
    for _ in range(5):
        before = f.log[-1].kp_nm_per_rad
        cmd = f.run(Phase.GRASP, [0.5] * 4)  # 2 N, below the target
        assert cmd.kp_nm_per_rad == pytest.approx(before + k_i * (4.5 - 2.0) * DT)
    assert f.log[-1].kp_nm_per_rad > kp0
    for _ in range(5):
        before = f.log[-1].kp_nm_per_rad
        cmd = f.run(Phase.GRASP, [1.75] * 4)  # 7 N, above it
        assert cmd.kp_nm_per_rad == pytest.approx(before + k_i * (4.5 - 7.0) * DT)
    assert not any(m.stable for m in f.log)


def test_force_loop_gain_stays_within_bounds():
    c = RomanoConfig()
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [0.75] * 4, 10)
    f.run(Phase.GRASP, [10.0] * 4, 200)  # far above the target
    assert f.log[-1].kp_nm_per_rad == pytest.approx(c.kp_min_nm_per_rad)
    f.run(Phase.GRASP, [0.2] * 4, 1000)  # far below
    assert f.log[-1].kp_nm_per_rad == pytest.approx(c.kp_max_nm_per_rad)


def test_stable_only_after_the_force_is_held_250_ms():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [0.75] * 4, 10)  # window; the target will be 4.5 N
    held = [f.run(Phase.GRASP, [4.5 / 4] * 4) for _ in range(20)]
    first = next(k for k, m in enumerate(held) if m.stable)
    assert first == 12  # the 13th tick within 10 %: 13 x 20 ms >= 250 ms
    assert all(m.state is GraspState.UNSTABLE for m in held[:first])
    assert held[first].state is GraspState.STABLE


def test_a_force_outside_10_percent_restarts_the_250_ms():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [0.75] * 4, 10)
    f.run(Phase.GRASP, [4.5 / 4] * 4, 10)
    f.run(Phase.GRASP, [4.5 * 1.155 / 4] * 4)  # 15.5 % high
    f.run(Phase.GRASP, [4.4 / 4] * 4, 12)  # 2 % low: inside the band, 12 ticks
    assert not any(m.stable for m in f.log)
    assert f.run(Phase.GRASP, [4.4 / 4] * 4).stable


def test_stable_needs_both_sides():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [1.0, 1.0, 1.0, 0.0], 11)  # the thumb never touches
    f.run(Phase.GRASP, [f.c.target_n / 3, f.c.target_n / 3, f.c.target_n / 3, 0.0], 40)
    assert not any(m.stable for m in f.log)


def test_brief_loss_of_contact_while_grasping_is_ridden_out_a_longer_one_restarts():
    f = Feed()
    f.approach()
    f.run(Phase.GRASP, [0.0] * 4, 5)
    f.run(Phase.GRASP, [0.75] * 4, 10)
    assert f.c.target_n == pytest.approx(4.5)
    f.run(Phase.GRASP, [0.0] * 4, 2)  # 40 ms
    assert f.c.target_n == pytest.approx(4.5)
    f.run(Phase.GRASP, [0.75] * 4)
    f.run(Phase.GRASP, [0.0] * 4, 3)  # 60 ms: it got away
    assert f.c.target_n is None
    assert f.log[-1].kp_nm_per_rad == pytest.approx(RomanoConfig().kp_initial_nm_per_rad)
    assert f.log[-1].state is GraspState.NO_CONTACT


# -- lift-and-hold: slip and drops -----------------------------------------------------------
def test_steady_hold_raises_nothing():
    f = stable_feed()
    target = f.c.target_n
    cmd = f.run(Phase.CARRY, [target / 4] * 4, 50)
    assert f.c.target_n == target
    assert cmd.stable and cmd.state is GraspState.STABLE and not cmd.failed


def test_a_slip_transient_raises_the_target_and_keeps_the_arm_moving():
    f = stable_feed()
    each = f.c.target_n / 4
    f.run(Phase.LIFT, [each] * 4, 150)  # the band-passed contact onset dies away
    target = f.c.target_n
    # a 0.15 N jerk on the index finger: high-pass 0.61 x 0.15 = 0.09 N > 0.048 N
    cmd = f.run(Phase.LIFT, [each + 0.15, each, each, each])
    assert f.c.slip
    assert f.c.target_n == pytest.approx(target * SLIP_STEP)
    assert cmd.stable  # Romano does not stop the arm
    assert cmd.state is GraspState.UNSTABLE
    cmd = f.run(Phase.LIFT, [each] * 4, 3)
    assert f.c.target_n == pytest.approx(target * SLIP_STEP)
    assert cmd.state is GraspState.STABLE


def test_repeated_slip_compounds_about_4_percent_a_tick():
    f = stable_feed()
    each = f.c.target_n / 4
    f.run(Phase.HOLD, [each] * 4, 150)
    target = f.c.target_n
    slips = 0
    for k in range(6):  # a wobble: the index force alternates by 0.15 N
        f.run(Phase.HOLD, [each + (0.15 if k % 2 == 0 else 0.0), each, each, each])
        slips += f.c.slip
    assert slips >= 3
    assert f.c.target_n == pytest.approx(target * SLIP_STEP**slips)
    assert SLIP_STEP - 1 == pytest.approx(0.041, abs=5e-4)


@pytest.mark.parametrize(
    "each_n, threshold_n",
    [(1.0, 0.048), (10.0, 0.07), (40.0, 0.2)],  # clamp(0.007 F, 0.048, 0.2)
)
def test_slip_threshold_scales_with_the_finger_force(each_n, threshold_n):
    a = 1.0 / (1.0 + DT * 2.0 * math.pi * 5.0)  # the high-pass's one-tick step response
    for factor, slips in ((0.9, False), (1.1, True)):
        f = Feed()
        f.approach()
        f.run(Phase.GRASP, [0.0] * 4, 5)
        f.run(Phase.GRASP, [each_n] * 4, 10)
        f.run(Phase.HOLD, [each_n] * 4, 250)  # long enough for the band-pass to settle
        bump = factor * threshold_n / a
        f.run(Phase.HOLD, [each_n, each_n, each_n + bump, each_n])
        assert f.c.slip is slips, (each_n, factor)


def test_slow_large_force_changes_are_not_slip():
    """The servo's own force ramps pass the high-pass threshold; the released code's band-pass
    gate (0.8-5 Hz force below 0.18 N) keeps them from raising the target without end."""

    def ramp_ticks_slipping(config: RomanoConfig) -> int:
        f = Feed(RomanoController(config))
        f.approach()
        f.run(Phase.GRASP, [0.0] * 4, 5)
        f.run(Phase.GRASP, [0.6] * 4, 10)
        f.run(Phase.HOLD, [0.6] * 4, 150)
        n = 0
        for k in range(50):  # 2 N/s a finger for 1 s
            f.run(Phase.HOLD, [0.6 + 2.0 * DT * (k + 1)] * 4)
            n += f.c.slip
        return n

    gated = ramp_ticks_slipping(RomanoConfig())
    ungated = ramp_ticks_slipping(RomanoConfig(slip_lowfreq_limit_n=None))
    assert ungated >= 45  # every tick of the ramp reads as slip without the gate
    assert gated <= 3  # only its onset with it


def test_loss_of_contact_while_carrying_fails():
    f = stable_feed()
    cmd = f.run(Phase.CARRY, [f.c.target_n / 4] * 4, 5)
    assert not cmd.failed
    cmd = f.run(Phase.CARRY, [0.0] * 4)
    assert cmd.failed and cmd.state is GraspState.NO_CONTACT


def test_lifting_with_nothing_in_the_hand_fails():
    f = Feed()
    f.approach()
    cmd = f.run(Phase.LIFT, [0.0] * 4)
    assert cmd.failed


# -- replace, unload, open -------------------------------------------------------------------
def test_touchdown_on_a_sudden_unload_while_placing():
    f = stable_feed()  # 4.5 N
    f.run(Phase.PLACE, [4.5 / 4] * 4, 40)
    assert not f.log[-1].touchdown
    f.run(Phase.PLACE, [4.3 / 4] * 4)  # -0.2 N: high-pass 0.12 N < 0.2 N
    f.run(Phase.PLACE, [4.3 / 4] * 4, 20)
    assert not any(m.touchdown for m in f.log)
    cmd = f.run(Phase.PLACE, [3.7 / 4] * 4)  # -0.6 N: 0.37 N > max(0.2, 0.05 x 3.7)
    assert cmd.touchdown
    assert f.run(Phase.PLACE, [3.7 / 4] * 4).touchdown  # latched


def test_no_slip_raising_while_placing():
    f = stable_feed()
    f.run(Phase.PLACE, [4.5 / 4] * 4, 150)
    target = f.c.target_n
    f.run(Phase.PLACE, [4.5 / 4 + 0.15, 4.5 / 4, 4.5 / 4, 4.5 / 4])
    assert f.c.target_n == target


def test_release_unloads_then_opens_and_reports_released():
    f = stable_feed()
    each = f.c.target_n / 4
    kp0 = f.log[-1].kp_nm_per_rad
    unload = [f.run(Phase.RELEASE, [each] * 4) for _ in range(15)]  # 0.3 s
    kps = [m.kp_nm_per_rad for m in unload]
    assert kps == pytest.approx([kp0 * (1 - (k + 1) / 15) for k in range(15)])
    assert f.c.target_n == pytest.approx(0.0)
    assert all(m.closure == 1.0 and not m.released for m in unload)
    opening = [f.run(Phase.RELEASE, [each] * 4) for _ in range(5)]
    assert [m.closure for m in opening] == pytest.approx([1 - 0.04 * (k + 1) for k in range(5)])
    assert all(m.kp_nm_per_rad == pytest.approx(0.05) for m in opening)
    assert not any(m.released for m in opening)
    cmd = f.run(Phase.RELEASE, [0.0] * 4)  # the fingers have left the object
    assert cmd.released and cmd.closure == 0.0
    assert cmd.state is GraspState.NO_CONTACT
    cmd = f.run(Phase.RETREAT, [0.0] * 4)
    assert cmd.released and cmd.closure == 0.0


def test_release_with_nothing_touching_is_immediate():
    f = stable_feed()
    cmd = f.run(Phase.RELEASE, [0.0] * 4)
    assert cmd.released and cmd.closure == 0.0


def test_retreat_opens():
    f = stable_feed()
    cmd = f.run(Phase.RETREAT, [f.c.target_n / 4] * 4)
    assert cmd.closure == 0.0 and cmd.released


def test_opening_ends_released_even_if_the_touch_lingers():
    f = stable_feed()
    f.run(Phase.RELEASE, [0.5] * 4, 15 + 24)
    assert not f.log[-1].released
    cmd = f.run(Phase.RELEASE, [0.5] * 4)  # closure reaches 0
    assert cmd.released and cmd.closure == 0.0


# -- attempts, config, filter ----------------------------------------------------------------
def test_retry_starts_afresh_without_learning():
    f = stable_feed()
    f.run(Phase.CARRY, [0.0] * 4)
    c = f.c
    c.retry()
    assert c.kp == c.kp_initial == RomanoConfig().kp_initial_nm_per_rad
    assert c.target_n is None and c.baseline is None and c.closure == 0.0
    assert c.state is GraspState.NO_CONTACT
    assert RomanoController.name == "romano"


def test_no_approach_seen_takes_the_first_sample_as_baseline():
    c = RomanoController()
    cmd = c.update(TactileReading(0.0, [P0] * 4, [I0] * 4, Phase.GRASP))
    assert c.baseline == [P0] * 4 and cmd.state is GraspState.NO_CONTACT
    c2 = RomanoController()
    assert c2.update(TactileReading(0.0, [P0] * 4, [I0] * 4, Phase.RETREAT)).closure == 0.0


def test_bandpass_matches_the_released_filter_at_the_pr2_rate():
    b0, a1, a2 = chebyshev1_bandpass(0.8, 5.0, 0.5, 0.041)
    assert (b0, a1, a2) == pytest.approx((0.6323, -0.6294, -0.2647), abs=2e-4)


@pytest.mark.parametrize(
    "changes",
    [
        {"kp_initial_nm_per_rad": 0.0},
        {"kp_min_nm_per_rad": 0.1, "kp_initial_nm_per_rad": 0.05},
        {"target_min_n": 7.0},
        {"tick_s": 0.0},
    ],
)
def test_bad_config_is_refused(changes):
    with pytest.raises(ValueError):
        RomanoConfig(**changes)


# -- the simulator ---------------------------------------------------------------------------
@pytest.mark.sim
def test_romano_picks_up_a_tennis_ball():
    from hinst.experiments.pickup import run_pickup
    from hinst.objects import load_catalog

    result, trace = run_pickup(load_catalog()["tennis_ball"], RomanoController(), seed=0)
    assert trace is None
    assert result.controller == "romano"
    assert result.success, result.failure
    assert result.peak_grip_force_n < 10.0  # a light, force-servoed grip
