"""A peer controller: the Romano et al. 2011 slip-servo grasp controller, on this hand.

Romano, Hsiao, Niemeyer, Chitta, Kuchenbecker, "Human-inspired robotic grasp control with tactile
sensing", IEEE T-RO 27(6), 2011, and its released PR2 controller (ROS ``pr2_gripper_sensor``).
Same tick interface as :class:`hinst.instinct.HinstController` (``update(reading) -> GripCommand``
every 20 ms); it never touches the simulator.

What it uses, unlike Hinst: **force**. Each finger's pressure volts become a force estimate by
inverting the sensor's known transfer curve, ``F = -F_sat ln(1 - (U - U0) / span)``, with the
no-contact baseline ``U0`` measured during the approach. Romano's PR2 fingertip arrays were
calibrated force sensors; Hinst deliberately does not treat its pressure layer as one (it only
looks at changes), so this controller is given a calibration that Hinst does without. The grip
force ``F`` is the sum of the four fingers' estimates.

Published rules implemented (from the paper, with the numbers of the released code):

* **Signals.** Per finger, a first-order high-pass of the force at 5 Hz, discretised as the
  released code does (backward Euler, ``y = (y + F - F_prev) / (1 + dt 2 pi f_c)``), here at the
  50 Hz tick. Contact: a finger's force above 0.1 N (the released ``hp_force_trigger``); whether
  both sides touch (thumb and at least one finger) is tracked too.
* **Close** (GRASP, no contact yet): the closure ramps 0 -> 1 at 2 /s, as for the other
  controllers, at the initial gain.
* **Load.** Hardness: over the first 0.2 s after contact, the force built up per unit closure,
  ``k = F_peak / dclosure``. The released rule is ``target = contact_force / close_speed *
  hardness_gain`` = 1.5 x the peak force in the contact window (hardness_gain 0.03 m/s over
  close_speed 0.02 m/s); that window here spans about 0.4 of closure, so ``target = 0.6 k``,
  kept within [2.4 N, 6 N] (2.4 N: the released ``force_lightest``, 1.2 N, on each of the two
  opposed sides; 6 N: "a few newtons", the top of the range). Then an integral force servo on
  the gain, ``kp += k_i (F_target - F) dt`` clipped to [kp_min, kp_max]. *Stable* once the force
  has stayed within 10 % of the target for 250 ms with both sides touching (released code:
  "require the same force for 250 ms"); it then stays stable.
* **Lift-and-hold** (LIFT, CARRY, HOLD): slip when a finger's high-passed force exceeds
  ``clamp(0.007 |F_finger|, 0.048 N, 0.2 N)`` while that finger's 0.8-5 Hz band-passed force
  stays under 0.18 N (both as the released ``checkSlip``; the band-pass is its first-order
  0.5 dB Chebyshev, re-derived for 50 Hz). On slip the target rises by 0.2 % per 1 kHz tick,
  compounded over the 20 ms tick: x 1.002^20, i.e. 4.1 % per tick while slip is seen. The arm
  is never stopped (``stable`` stays true; ``state`` reads UNSTABLE while slipping). Loss of
  contact on every finger: the object was dropped (``failed``).
* **Replace** (PLACE): the target is held (no slip raising: a touchdown is the same kind of
  transient); touchdown when the high-passed *total* force exceeds ``max(0.2 N, 0.05 F)``.
* **Unload, open** (RELEASE): target and gain ramp linearly to zero over 0.3 s (the released
  ``forceRampTo``), then the hand opens; ``released`` once no finger touches (or the hand is
  fully open). RETREAT: open.

Adaptations to this hand (not Romano's own):

* The PR2 gripper is a stiff position/velocity servo; this hand is a compliant joint servo,
  ``torque = kp (q_target - q)`` with the target 2 cm inside the surface, so the grip force is set
  by ``kp`` (about 15-25 N per N m/rad), not by position. The force servo therefore integrates on
  ``kp`` (Romano integrates a position command), and the closure keeps ramping to 1 after
  contact (holding it at the contact closure would put the target on the surface: no force at
  any gain). Where the PR2 keeps closing until contact, here a complete closure with no contact
  yet raises ``kp`` instead (0.5 N m/rad per s, about 10 N/s) until a finger reports one.
* The hardness window is 0.2 s, not the released 50 ms: the pressure layer's 80 ms lag would
  hide most of the contact force in 50 ms. During it the gain is the small initial one
  (0.05 N m/rad, Hinst's light start), so ``k`` mostly measures this servo's compliance rather
  than the object's: most targets land at or near the 2.4 N floor, and heavy objects depend on
  the slip servo, as on the PR2.
* The pressure layer's 80 ms lag low-passes the force, and at 50 Hz the 5 Hz high-pass mostly
  sees the onset of a change, not the >5 Hz vibration the PR2 arrays sampled. The band-pass
  gate matters here: without it the servo's own force rise after a target step reads as slip and
  the target runs away to the limit. There is no accelerometer (the PR2's other placing cue).
* Releasing: the hand opens gradually (at the closing rate, gain 0.05 N m/rad) rather than at
  once, and ``released`` waits for the fingers to leave the object: snapping this hand open from a
  squeeze swings the open posture's hooked fingertips into the object.
* Romano servoed the weaker of two pads; here the sum of four fingers is servoed.

Consequence in this simulation: light objects are held with a few newtons; heavy ones (a full
can, a metal bottle) fail, because their slip shows in the fingertip normal forces only as a fall
once the object is already sliding out, too late for a target that grows 4 % a tick, and the arm
is not held back meanwhile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hinst.instinct import GraspState, GripCommand, Phase, TactileReading
from hinst.sensor import SensorConfig

_LIFT_AND_HOLD = frozenset({Phase.LIFT, Phase.CARRY, Phase.HOLD})
_HOLDING = frozenset({Phase.LIFT, Phase.CARRY, Phase.HOLD, Phase.PLACE})
_THUMB = 3


@dataclass(frozen=True)
class RomanoConfig:
    """Romano's rules in this hand's units (N, N m/rad, s, V); defaults from the published rules."""

    tick_s: float = 0.02
    closing_rate_per_s: float = 2.0  # closure 0 -> 1 in 0.5 s, as the other controllers
    kp_initial_nm_per_rad: float = 0.05  # the gain while closing (Hinst's light start)
    kp_min_nm_per_rad: float = 0.01
    kp_max_nm_per_rad: float = 3.0
    # closing: once the closure is complete with no contact, close harder (about 10 N/s)
    close_kp_rate_nm_per_rad_per_s: float = 0.5
    kp_open_nm_per_rad: float = 0.05  # opening gain: low, the open posture's hooked tips press
    # force loop: kp += k_i (F_target - F) dt; about 20 N per N m/rad -> 0.17 s time constant
    force_integral_gain_nm_per_rad_per_n_s: float = 0.3
    # force sensing: the pressure layer's transfer curve, inverted
    pressure_span_v: float = SensorConfig.pressure_span_v
    pressure_saturation_n: float = SensorConfig.pressure_saturation_n
    max_fraction_of_span: float = 0.995  # clip before the log (about 42 N a finger)
    contact_force_n: float = 0.1  # released hp_force_trigger
    highpass_cutoff_hz: float = 5.0
    # load: target = hardness_closure * dF/dclosure over the window, clipped
    hardness_window_s: float = 0.2
    hardness_closure: float = 0.6  # 1.5 x the force built in a window of ~0.4 closure
    hardness_min_closure: float = 0.1  # floor on the closure change in the window
    target_min_n: float = 2.4  # 2 sides x force_lightest 1.2 N
    target_max_n: float = 6.0
    force_limit_n: float = 50.0  # the slip servo never asks for more (kp_max reaches about this)
    stable_tolerance: float = 0.10
    stable_time_s: float = 0.25
    # slip: finger high-pass above clamp(0.007 |F|, 0.048, 0.2) N
    slip_fraction: float = 0.007
    slip_min_n: float = 0.048
    slip_max_n: float = 0.2
    slip_step_per_tick: float = 1.002**20 - 1.0  # 0.2 % per 1 kHz tick, over a 20 ms tick
    # ... and only while the finger's 0.8-5 Hz band-passed force stays below 0.18 N (released
    # checkSlip's slip_force_limit: the servo's own force changes are slow and large, not slip)
    slip_band_hz: tuple[float, float] = (0.8, 5.0)
    slip_band_ripple_db: float = 0.5  # first-order Chebyshev, as the released filter
    slip_lowfreq_limit_n: float | None = 0.18
    # replace: touchdown when |high-passed total force| > max(0.2 N, 0.05 F)
    touchdown_min_n: float = 0.2
    touchdown_fraction: float = 0.05
    unload_s: float = 0.3
    contact_loss_s: float = 0.06  # while grasping, contact gone this long: start closing again
    baseline_min_samples: int = 3

    def __post_init__(self) -> None:
        if not 0 < self.kp_min_nm_per_rad <= self.kp_initial_nm_per_rad <= self.kp_max_nm_per_rad:
            raise ValueError("RomanoConfig: need 0 < kp_min <= kp_initial <= kp_max (N m/rad)")
        if not 0 < self.target_min_n <= self.target_max_n <= self.force_limit_n:
            raise ValueError("RomanoConfig: need 0 < target_min <= target_max <= force_limit (N)")
        for name in ("tick_s", "pressure_span_v", "pressure_saturation_n", "highpass_cutoff_hz"):
            if getattr(self, name) <= 0:
                raise ValueError(f"RomanoConfig.{name} must be > 0, got {getattr(self, name)}")


def chebyshev1_bandpass(
    low_hz: float, high_hz: float, ripple_db: float, dt_s: float
) -> tuple[float, float, float]:
    """First-order Chebyshev type I band-pass by the prewarped bilinear transform.

    ``y[n] = b0 (x[n] - x[n-2]) - a1 y[n-1] - a2 y[n-2]``; returns ``(b0, a1, a2)``. At the PR2's
    24.4 Hz pressure rate (0.8-5 Hz, 0.5 dB) it gives the released filter's
    ``b = (0.6323, 0, -0.6323)``, ``a = (1, -0.6294, -0.2647)``.
    """
    k = 2.0 / dt_s
    w1 = k * math.tan(math.pi * low_hz * dt_s)
    w2 = k * math.tan(math.pi * high_hz * dt_s)
    bw = (w2 - w1) / math.sqrt(10.0 ** (ripple_db / 10.0) - 1.0)  # order 1: pole at -1/eps
    w0 = w1 * w2
    a0 = k * k + bw * k + w0
    return bw * k / a0, (2.0 * w0 - 2.0 * k * k) / a0, (k * k - bw * k + w0) / a0


class RomanoController:
    """Romano et al. 2011: force servo with a hardness-set target, raised on slip."""

    name = "romano"

    def __init__(self, config: RomanoConfig | None = None) -> None:
        self.config = c = config or RomanoConfig()
        self.kp_initial = c.kp_initial_nm_per_rad
        self._hp_a = 1.0 / (1.0 + c.tick_s * 2.0 * math.pi * c.highpass_cutoff_hz)
        self._bp_b0, self._bp_a1, self._bp_a2 = chebyshev1_bandpass(
            c.slip_band_hz[0], c.slip_band_hz[1], c.slip_band_ripple_db, c.tick_s
        )
        self._window_ticks = max(1, round(c.hardness_window_s / c.tick_s))
        self._stable_ticks = max(1, math.ceil(c.stable_time_s / c.tick_s - 1e-9))
        self._unload_ticks = max(1, round(c.unload_s / c.tick_s))
        self._lost_limit = max(1, round(c.contact_loss_s / c.tick_s))
        self.reset()

    # -- attempts ----------------------------------------------------------------------------
    def reset(self) -> None:
        """Start a new attempt."""
        self.kp = self.kp_initial
        self.closure = 0.0
        self.state = GraspState.NO_CONTACT
        self.baseline: list[float] | None = None
        self._base_sum = [0.0, 0.0, 0.0, 0.0]
        self._base_n = 0
        self.force_n = [0.0, 0.0, 0.0, 0.0]
        self.highpass_n = [0.0, 0.0, 0.0, 0.0]
        self.bandpass_n = [0.0, 0.0, 0.0, 0.0]
        self._bp_x1 = [0.0, 0.0, 0.0, 0.0]
        self._bp_x2 = [0.0, 0.0, 0.0, 0.0]
        self._bp_y2 = [0.0, 0.0, 0.0, 0.0]
        self._prev_force: list[float] | None = None
        self.grip_force_n = 0.0
        self.target_n: float | None = None
        self.contact = False
        self.both_sides = False
        self.slip = False
        self.hardness_n_per_closure: float | None = None
        self._touched = False
        self._contact_tick = 0
        self._peak_force = 0.0
        self._lost_ticks = 0
        self._contact_closure = 0.0
        self._within = 0
        self._stable = False
        self._touchdown = False
        self._released = False
        self._unload_tick: int | None = None
        self._unload_kp = 0.0
        self._unload_target = 0.0

    def retry(self) -> None:
        """Romano has no learning between attempts: start again with the same parameters."""
        self.reset()

    # -- sensing -----------------------------------------------------------------------------
    def _sense(self, pressure) -> None:
        c = self.config
        base = self.baseline
        span, sat, top = c.pressure_span_v, c.pressure_saturation_n, c.max_fraction_of_span
        a = self._hp_a
        prev = self._prev_force
        force, hp = self.force_n, self.highpass_n
        bp, x1, x2, y2 = self.bandpass_n, self._bp_x1, self._bp_x2, self._bp_y2
        b0, a1, a2 = self._bp_b0, self._bp_a1, self._bp_a2
        log = math.log
        thr = c.contact_force_n
        total = 0.0
        fingers = False
        for k in range(4):
            x = (pressure[k] - base[k]) / span
            if x <= 0.0:
                f = 0.0
            else:
                f = -sat * log(1.0 - (x if x < top else top))
            if prev is not None:
                hp[k] = a * (hp[k] + f - prev[k])
            y = b0 * (f - x2[k]) - a1 * bp[k] - a2 * y2[k]
            x2[k] = x1[k]
            x1[k] = f
            y2[k] = bp[k]
            bp[k] = y
            force[k] = f
            total += f
            if k != _THUMB and f > thr:
                fingers = True
        self._prev_force = list(force)
        self.grip_force_n = total
        thumb = force[_THUMB] > thr
        self.contact = fingers or thumb
        self.both_sides = fingers and thumb

    def _slipping(self) -> bool:
        c = self.config
        force, hp, bp = self.force_n, self.highpass_n, self.bandpass_n
        lo, hi, frac = c.slip_min_n, c.slip_max_n, c.slip_fraction
        lf = c.slip_lowfreq_limit_n
        for k in range(4):
            thr = frac * force[k]
            thr = lo if thr < lo else (hi if thr > hi else thr)
            if abs(hp[k]) > thr and (lf is None or abs(bp[k]) < lf):
                return True
        return False

    # -- the tick ----------------------------------------------------------------------------
    def update(self, reading: TactileReading) -> GripCommand:
        c = self.config
        phase = reading.phase
        pressure = reading.pressure_v
        if phase is Phase.APPROACH:
            for k in range(4):
                self._base_sum[k] += pressure[k]
            self._base_n += 1
            if self._base_n >= c.baseline_min_samples or self.baseline is None:
                n = self._base_n
                self.baseline = [s / n for s in self._base_sum]
            self._sense(pressure)
            self.closure = 0.0
            return self._command()
        if self.baseline is None:
            if phase is Phase.RELEASE or phase is Phase.RETREAT:
                self.closure = 0.0
                self.kp = max(self.kp, c.kp_open_nm_per_rad)
                return self._command(released=True)
            self.baseline = list(pressure)  # no approach seen: take this sample as no-contact
        self._sense(pressure)

        if phase is Phase.RELEASE or phase is Phase.RETREAT:
            return self._release(phase)

        was = self.closure
        closed = was >= 1.0 - 1e-9
        self.closure = min(1.0, self.closure + c.closing_rate_per_s * c.tick_s)
        if not self.contact:
            self.state = GraspState.NO_CONTACT
            self._within = 0
            if phase in _HOLDING:
                return self._command(failed=True)  # dropped, or lifted with nothing in the hand
            if not self._touched and closed:  # Romano keeps closing until contact: here, harder
                kp = self.kp + c.close_kp_rate_nm_per_rad_per_s * c.tick_s
                self.kp = min(kp, c.kp_max_nm_per_rad)
            if self._touched:
                self._lost_ticks += 1
                if self._lost_ticks >= self._lost_limit:  # it got away: close again from scratch
                    self._touched = False
                    self.target_n = None
                    self._stable = False
                    self.kp = self.kp_initial
            return self._command()
        self._lost_ticks = 0

        if not self._touched:  # close -> load: contact
            self._touched = True
            self._contact_tick = 0
            self._peak_force = 0.0
            self._contact_closure = was  # the closure at the last tick without contact
        self._contact_tick += 1
        if self.target_n is None:
            if self.grip_force_n > self._peak_force:
                self._peak_force = self.grip_force_n
            if self._contact_tick < self._window_ticks:
                self.state = GraspState.UNSTABLE  # measuring hardness at the closing gain
                return self._command()
            ds = max(self.closure - self._contact_closure, c.hardness_min_closure)
            k_est = self._peak_force / ds
            self.hardness_n_per_closure = k_est
            t = c.hardness_closure * k_est
            self.target_n = min(max(t, c.target_min_n), c.target_max_n)

        self.slip = phase in _LIFT_AND_HOLD and self._slipping()
        if phase is Phase.PLACE:
            thr = max(c.touchdown_min_n, c.touchdown_fraction * self.grip_force_n)
            if abs(sum(self.highpass_n)) > thr:
                self._touchdown = True
        elif self.slip:
            self.target_n = min(self.target_n * (1.0 + c.slip_step_per_tick), c.force_limit_n)
        self._servo()
        return self._command()

    def _servo(self) -> None:
        """One step of the integral force loop on kp, and the stable-force check."""
        c = self.config
        target = self.target_n
        err = target - self.grip_force_n
        kp = self.kp + c.force_integral_gain_nm_per_rad_per_n_s * err * c.tick_s
        self.kp = min(max(kp, c.kp_min_nm_per_rad), c.kp_max_nm_per_rad)
        if abs(err) <= c.stable_tolerance * target and self.both_sides:
            self._within += 1
        else:
            self._within = 0
        if self._within >= self._stable_ticks:
            self._stable = True  # latched: Romano never stops the arm once it has a grasp
        if self._stable and not self.slip:
            self.state = GraspState.STABLE
        else:
            self.state = GraspState.UNSTABLE

    def _release(self, phase: Phase) -> GripCommand:
        """Unload (target and gain ramp to zero), then open; released once nothing touches."""
        c = self.config
        if phase is Phase.RETREAT:
            self._released = True
        if not self._released:
            if self._unload_tick is None:
                self._unload_tick = 0
                self._unload_kp = self.kp
                self._unload_target = self.target_n if self.target_n is not None else 0.0
            if self._unload_tick < self._unload_ticks:  # unload
                self._unload_tick += 1
                left = 1.0 - self._unload_tick / self._unload_ticks
                self.kp = self._unload_kp * left
                self.target_n = self._unload_target * left
            else:  # open: back off the fingers at the closing speed
                self.kp = c.kp_open_nm_per_rad
                self.closure = max(0.0, self.closure - c.closing_rate_per_s * c.tick_s)
            if not self.contact or self.closure <= 0.0:
                self._released = True
        if self._released:
            self.closure = 0.0
            self.kp = c.kp_open_nm_per_rad
        self.state = GraspState.STABLE if self.contact else GraspState.NO_CONTACT
        return self._command()

    def _command(self, failed: bool = False, released: bool | None = None) -> GripCommand:
        return GripCommand(
            kp_nm_per_rad=self.kp,
            closure=self.closure,
            state=self.state,
            stable=self._stable,
            failed=failed,
            released=self._released if released is None else released,
            touchdown=self._touchdown,
        )
