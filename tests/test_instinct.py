"""Grasp states and the Hinst grip controller on synthetic signals (no simulator)."""

from __future__ import annotations

import json

import pytest

from hinst.calibration import ThresholdFileError, load_thresholds
from hinst.cognition import Thresholds
from hinst.instinct import GraspState, HinstConfig, HinstController, Phase, TactileReading

THR = Thresholds(pressure_v=0.01, interface_v=0.05)
P0, I0 = 1.0, 0.6


class Script:
    """Feeds the controller four identical fingers, tick by tick."""

    def __init__(self, controller: HinstController):
        self.c = controller
        self.t = 0.0
        self.p, self.i = P0, I0
        self.log = []

    def run(self, phase: Phase, ticks: int, dp: float = 0.0, di: float = 0.0, until=None):
        cmd = None
        for _ in range(ticks):
            self.p += dp
            self.i += di
            cmd = self.c.update(TactileReading(self.t, [self.p] * 4, [self.i] * 4, phase))
            self.log.append(cmd)
            self.t += 0.02
            if until is not None and until(cmd):
                break
        return cmd

    def set(self, p: float | None = None, i: float | None = None):
        self.p = self.p if p is None else p
        self.i = self.i if i is None else i


def grasped(script: Script):
    script.run(Phase.APPROACH, 25)
    # contact: both channels rise over 0.2 s, then settle
    script.run(Phase.GRASP, 10, dp=0.01, di=0.02)
    return script.run(Phase.GRASP, 30, until=lambda m: m.stable)


def test_contact_goes_unstable_then_stable_after_sustained_positive():
    s = Script(HinstController(THR))
    s.run(Phase.APPROACH, 25)
    assert s.log[-1].state is GraspState.NO_CONTACT
    first = s.run(Phase.GRASP, 1, dp=0.01, di=0.02)
    assert first.state is GraspState.UNSTABLE  # touched, not yet 0.1 s of positive change
    cmd = s.run(Phase.GRASP, 30, dp=0.01, di=0.02, until=lambda m: m.stable)
    assert cmd.state is GraspState.STABLE
    grasp = [m for m in s.log if m.state is not GraspState.NO_CONTACT]
    positive_run = 0
    for m in grasp:
        positive_run = positive_run + 1 if m.vote > 0 else 0
        if m.state is GraspState.STABLE:
            break
    assert positive_run >= 5  # 0.1 s at 50 Hz


def test_grip_rises_while_unstable_and_stays_while_stable():
    c = HinstController(THR)
    s = Script(c)
    grasped(s)
    kp_stable = c.kp
    assert kp_stable > c.config.kp_initial_nm_per_rad  # raised while unstable
    s.run(Phase.HOLD, 50)  # flat signals: maintain
    assert s.log[-1].state is GraspState.STABLE and c.kp == kp_stable


def test_a_touch_too_light_to_feel_still_gets_a_rising_grip_once_the_fingers_have_closed():
    # paper: "otherwise it remains in a transitional unstable state and continues to increase
    # the grasping force": a soft object pressed too lightly at the initial grip for the
    # pressure threshold must not leave the grip at its initial value for ever
    c = HinstController(THR)
    s = Script(c)
    s.run(Phase.APPROACH, 25)
    closing = s.run(Phase.GRASP, 20)  # the fingers close in 0.5 s (25 ticks)
    assert closing.kp_nm_per_rad == pytest.approx(c.config.kp_initial_nm_per_rad)
    assert closing.state is GraspState.NO_CONTACT
    closed = s.run(Phase.GRASP, 30)
    assert closed.state is GraspState.UNSTABLE and not closed.stable
    assert closed.kp_nm_per_rad > c.config.kp_initial_nm_per_rad + 20 * c.config.kp_step_nm_per_rad


def test_slip_in_stable_goes_unstable_and_raises_grip_at_once():
    c = HinstController(THR)
    s = Script(c)
    grasped(s)
    s.run(Phase.HOLD, 30)
    kp0 = c.kp
    s.set(i=s.i + 0.2)  # interface jumps, pressure unchanged: slipping
    cmd = s.run(Phase.LIFT, 1)
    assert cmd.vote < 0 and cmd.state is GraspState.UNSTABLE and not cmd.stable
    assert c.kp == pytest.approx(kp0 + c.config.slip_jump_steps * c.kp_step)
    # the grip keeps rising until the pressure shows a sustained positive change
    s.run(Phase.LIFT, 40, dp=0.004, until=lambda m: m.stable)
    assert s.log[-1].state is GraspState.STABLE and c.kp > kp0


@pytest.mark.parametrize("factor", [1.0, 2.5])
def test_a_carry_factor_firms_a_stable_grip_once_as_the_carry_begins(factor):
    c = HinstController(THR, HinstConfig(carry_kp_factor=factor))
    s = Script(c)
    grasped(s)
    s.run(Phase.LIFT, 10)
    kp0 = c.kp
    s.run(Phase.CARRY, 1)
    assert c.kp == pytest.approx(kp0 * factor)
    s.run(Phase.CARRY, 10)
    s.run(Phase.HOLD, 5)
    s.run(Phase.CARRY, 5)  # the lowering is transport too: no second raise
    assert c.kp == pytest.approx(kp0 * factor)


def test_a_carry_factor_does_not_firm_an_unstable_grip_or_the_next_attempts_before_carry():
    c = HinstController(THR, HinstConfig(carry_kp_factor=2.0))
    s = Script(c)
    s.run(Phase.APPROACH, 25)
    s.run(Phase.GRASP, 2, dp=0.01, di=0.02)  # touched, not yet stable
    kp0 = c.kp
    s.run(Phase.CARRY, 1, dp=0.01, di=0.02)
    assert c.kp == pytest.approx(kp0 + c.kp_step)  # the unstable rule's step, not the factor
    c.retry()
    assert c.kp == pytest.approx(c.kp_initial)


def test_a_carry_factor_below_one_is_refused_naming_the_field():
    with pytest.raises(ValueError, match="carry_kp_factor must be >= 1"):
        HinstConfig(carry_kp_factor=0.5)


def test_unexpected_no_contact_while_carrying_fails_the_task():
    s = Script(HinstController(THR))
    grasped(s)
    s.run(Phase.CARRY, 10)
    s.set(p=P0, i=I0)  # pressure back to baseline: the object is gone
    cmd = s.run(Phase.CARRY, 1)
    assert cmd.state is GraspState.NO_CONTACT and cmd.failed


def test_no_contact_during_approach_is_not_a_failure():
    s = Script(HinstController(THR))
    cmd = s.run(Phase.APPROACH, 30)
    assert cmd.state is GraspState.NO_CONTACT and not cmd.failed and cmd.closure == 0.0


def test_release_opens_until_no_contact():
    s = Script(HinstController(THR))
    grasped(s)
    cmd = s.run(Phase.RELEASE, 3)
    assert 0.0 < cmd.closure < 1.0 and not cmd.released
    s.set(p=P0, i=I0)
    cmd = s.run(Phase.RELEASE, 1)
    assert cmd.released and cmd.closure == 0.0


def test_placing_reports_touchdown_on_a_negative_change():
    s = Script(HinstController(THR))
    grasped(s)
    s.run(Phase.PLACE, 25)
    s.set(p=s.p - 0.03)  # the table takes the load: pressure eases
    cmd = s.run(Phase.PLACE, 1)
    assert cmd.touchdown


def test_retry_raises_initial_kp_and_step_by_20_percent():
    c = HinstController(THR, HinstConfig(kp_initial_nm_per_rad=0.05, kp_step_nm_per_rad=0.01))
    s = Script(c)
    grasped(s)
    c.retry()
    assert c.kp_initial == pytest.approx(0.06) and c.kp_step == pytest.approx(0.012)
    assert c.kp == pytest.approx(0.06) and c.state is GraspState.NO_CONTACT
    c.retry()
    assert c.kp_initial == pytest.approx(0.072)


def test_controller_loads_the_calibrated_thresholds(tmp_path):
    path = tmp_path / "t.json"
    path.write_text(
        json.dumps({"version": 2, "pressure_threshold_v": 0.012, "interface_threshold_v": 0.07})
    )
    c = HinstController(load_thresholds(path))
    assert c.thresholds == Thresholds(0.012, 0.07)
    # and the project's own file, written by `hinst calibrate`, is what the CLI uses
    assert load_thresholds().pressure_v > 0


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "no thresholds file"),
        ("{not json", "not readable as JSON"),
        ('{"version": 99, "pressure_threshold_v": 1, "interface_threshold_v": 1}', "version"),
        ('{"version": 2, "pressure_threshold_v": 0.01}', "interface_threshold_v"),
        ('{"version": 2, "pressure_threshold_v": -1, "interface_threshold_v": 1}', "positive"),
    ],
)
def test_bad_threshold_file_names_file_and_fix(tmp_path, content, message):
    path = tmp_path / "thresholds.json"
    if content is not None:
        path.write_text(content)
    with pytest.raises(ThresholdFileError) as e:
        load_thresholds(path)
    assert str(path) in str(e.value) and message in str(e.value)
    assert "hinst calibrate" in str(e.value)
