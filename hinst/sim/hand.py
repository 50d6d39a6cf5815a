"""The simulated Allegro-like hand in pybullet: a mount that moves it, and PD finger joints.

The hand floats on a fixed constraint that the experiment drags through space: the stand-in for
the paper's EC66 arm (we model no arm dynamics).

Grip-force knob (paper: "the proportional coefficient was approximated as the parameter to
control the robotic grasping force"): each flexion joint is driven towards its target angle by a
velocity servo whose torque is bounded by ``kp * |q_target - q|`` (plus a small friction-breaking
term). Wherever a finger is stopped by the object, the joint pushes with exactly the PD torque
``kp * (q_target - q)``; in free motion it moves at the servo's speed. (An option, off by
default, maps a finger's flexion error so that its self-motion, the joint motion that only turns
the fingertip sphere in place, is driven weakly: see :meth:`SimHand.apply_servo`.) Letting
pybullet's solver apply the bounded servo keeps the light finger links stable, which an
explicit PD torque is not (the distal link's inertia is ~4e-6 kg m^2). Posture joints (finger
rotation j0, thumb j12/j13) are held by a stiff servo that does not depend on ``kp``. The
thumb's flexion gain is the sum of the opposing fingers' gains, meant to balance them; it does
not, because the thumb also closes with j12/j13 (``benchmarks/opposition.py``: against a fixed
box it pushes 5.6-25 times the fingers together; see the README).

**Every joint's torque is bounded by the hand's actuator limit** (``max_joint_torque_nm``,
0.5 N m: the effort limit of NVIDIA's Allegro models in Isaac Lab and IsaacGymEnvs; their
sim-to-real experiment used 0.35 N m; the maker publishes no figure we could find, see
``data/sources/hand_and_benchmarks.md``), posture joints and the thumb included: the grip grows
with ``kp`` until a joint saturates, and no stronger.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as p

from hinst.hand_model import POSTURE_JOINT, HandGeometry, self_motion_mix, urdf_text
from hinst.sim.urdf import cached_urdf
from hinst.sim.world import ContactPoint, World

# contact-tuple fields read on the hot path (names from ContactPoint)
_BODY_B = ContactPoint._fields.index("body_b")
_LINK_A = ContactPoint._fields.index("link_a")
_NORMAL_FORCE = ContactPoint._fields.index("normal_force_n")


@dataclass(frozen=True)
class HandConfig:
    """Servo settings of the finger joints (torques in N m, angles in rad, speeds in rad/s)."""

    max_joint_torque_nm: float = 0.5  # every joint's actuator limit (see the module docstring)
    posture_gain_nm_per_rad: float = 4.0
    servo_speed_gain_per_s: float = 12.0
    max_joint_speed_rad_s: float = 1.6
    stiction_torque_nm: float = 0.002
    thumb_gain_factor: float = 3.0  # per opposing finger in use (see SimHand.set_opposition)
    skin_friction: float = 1.0
    mount_max_force_n: float = 400.0
    # the share of a finger's flexion error along its self-motion (the joint motion that leaves
    # the fingertip where it is) that the servo drives: 1 (the default) is the plain joint
    # servo; below 1 an option, not used by the studies (see SimHand.apply_servo)
    self_motion_gain: float = 1.0
    self_motion_refresh_s: float = 0.04  # the mapping is recomputed from the joints this often


def _urdf_path(geometry: HandGeometry) -> Path:
    return cached_urdf(urdf_text(geometry), "hinst_hand")


@dataclass
class FingerReadout:
    """What the physics gives a fingertip sensor over one controller tick."""

    normal_force_n: float = 0.0
    slip_speed_m_s: float = 0.0
    in_contact: bool = False
    indentation_m: float = 0.0  # how deep the pad presses into a compliant object (its dent)


class SimHand:
    """The hand in a world: mount pose, joint targets, grip gain, and fingertip contacts."""

    def __init__(
        self,
        world: World,
        position_m: np.ndarray,
        orientation_xyzw: tuple[float, float, float, float],
        q_initial: np.ndarray,
        geometry: HandGeometry | None = None,
        config: HandConfig | None = None,
    ) -> None:
        self.world = world
        self.geometry = geometry or HandGeometry()
        self.config = config or HandConfig()
        cid = world.client
        self.body = p.loadURDF(
            str(_urdf_path(self.geometry)),
            basePosition=list(position_m),
            baseOrientation=list(orientation_xyzw),
            flags=p.URDF_USE_INERTIA_FROM_FILE,
            physicsClientId=cid,
        )
        names = {}
        links = {}
        for i in range(p.getNumJoints(self.body, physicsClientId=cid)):
            info = p.getJointInfo(self.body, i, physicsClientId=cid)
            names[info[1].decode()] = i
            links[info[12].decode()] = i
        self.joints = [names[n] for n in self.geometry.joint_names]
        # the sensor pad is the distal link: its phalanx and the fingertip sphere at its end
        self.tip_links = [
            links[f.joints[-1].name.replace("_j", "_link")] for f in self.geometry.fingers
        ]
        self.sensor_finger = {link: k for k, link in enumerate(self.tip_links)}
        for i in [-1, *range(p.getNumJoints(self.body, physicsClientId=cid))]:
            p.changeDynamics(
                self.body,
                i,
                lateralFriction=self.config.skin_friction,
                linearDamping=0.0,
                angularDamping=0.0,
                jointDamping=0.0,
                physicsClientId=cid,
            )
        q0 = np.asarray(q_initial, float)
        for j, q in zip(self.joints, q0, strict=True):
            p.resetJointState(self.body, j, float(q), physicsClientId=cid)
        # disable the default velocity motors; we drive the joints ourselves
        p.setJointMotorControlArray(
            self.body, self.joints, p.VELOCITY_CONTROL, forces=[0.0] * 16, physicsClientId=cid
        )
        self.mount = p.createConstraint(
            self.body,
            -1,
            -1,
            -1,
            p.JOINT_FIXED,
            [0, 0, 0],
            [0, 0, 0],
            list(position_m),
            childFrameOrientation=list(orientation_xyzw),
            physicsClientId=cid,
        )
        self.position_m = np.asarray(position_m, float)
        self.orientation = tuple(orientation_xyzw)
        self.set_mount(self.position_m, self.orientation)
        self.q_target = [float(v) for v in q0]
        self.kp = 0.0
        self._posture = POSTURE_JOINT
        # each finger's flexion joints (indices into the 16), and the matrix that maps their
        # error to the servo's (see apply_servo), refreshed from the joint readings every
        # self_motion_refresh_s
        c = self.config
        self._flex = [
            [4 * f + j for j in range(4) if not POSTURE_JOINT[4 * f + j]] for f in range(4)
        ]
        self._mix = [np.eye(len(ix)).tolist() for ix in self._flex]
        self._mixing = c.self_motion_gain != 1.0
        self._servo_steps = 0
        self._refresh_steps = max(1, round(c.self_motion_refresh_s / world.config.dt_s))
        self._gain_scale = [1.0 if k < 12 else c.thumb_gain_factor for k in range(16)]
        self._force_sum = [0.0] * 4
        self._force_steps = 0
        self._last_contacts: list = []

    # -- commands ----------------------------------------------------------------------------
    def set_mount(self, position_m, orientation_xyzw: tuple[float, ...]) -> None:
        self.position_m = np.array(position_m, dtype=float)
        self.orientation = tuple(orientation_xyzw)
        p.changeConstraint(
            self.mount,
            jointChildPivot=self.position_m.tolist(),
            jointChildFrameOrientation=self.orientation,
            maxForce=self.config.mount_max_force_n,
            physicsClientId=self.world.client,
        )

    def set_opposition(self, fingers_in_use: int) -> None:
        """The thumb balances the fingers it opposes: its gain is theirs times their number."""
        f = self.config.thumb_gain_factor / 3.0 * max(1, fingers_in_use)
        self._gain_scale = [1.0 if k < 12 else f for k in range(16)]

    def set_grip(self, q_target: np.ndarray, kp_nm_per_rad: float) -> None:
        self.q_target = [float(v) for v in q_target]
        self.kp = max(0.0, float(kp_nm_per_rad))

    def _refresh_mix(self, q: list[float]) -> None:
        """Per finger: ``P + g (I - P)``, P projecting the flexion error onto the joint motions
        that move the fingertip (the row space of its Jacobian), g = ``self_motion_gain``."""
        g = self.config.self_motion_gain
        for k, (finger, flex) in enumerate(zip(self.geometry.fingers, self._flex, strict=True)):
            if len(flex) == 3:  # the thumb's two flexion joints have no self-motion
                local = [i - 4 * k for i in flex]
                self._mix[k] = self_motion_mix(finger, q[4 * k : 4 * k + 4], local, g).tolist()

    def _mix_flexion_errors(self, errors: list[float], q: list[float]) -> None:
        """Map each finger's flexion errors in place (refreshing the maps when due)."""
        if self._servo_steps % self._refresh_steps == 0:
            self._refresh_mix(q)
        self._servo_steps += 1
        for flex, mix in zip(self._flex, self._mix, strict=True):
            e = [errors[i] for i in flex]
            for row, i in zip(mix, flex, strict=True):
                errors[i] = sum(m * x for m, x in zip(row, e, strict=True))

    def apply_servo(self) -> None:
        """Once per physics step: bounded servo torques towards the targets.

        A finger's three flexion joints are redundant for its fingertip's place in the finger's
        plane: a stalled fingertip can push on the object only with the part of the joint error
        that moves the tip. The rest would turn the fingertip sphere in place and wipe it over
        the object (no contact force balances it). So the servo drives the flexion error mapped
        by ``P + g (I - P)`` (:meth:`_refresh_mix`), the self-motion part only weakly, enough to
        bring an open finger to its posture. That is an option (``self_motion_gain`` < 1): at
        0.1 it changed no study's result beyond the spread between numerically equivalent runs,
        and the mapping costs time every step, so the default is the plain joint servo."""
        c = self.config
        states = p.getJointStates(self.body, self.joints, physicsClientId=self.world.client)
        gain, vmax = c.servo_speed_gain_per_s, c.max_joint_speed_rad_s
        kp, tmax, stic = self.kp, c.max_joint_torque_nm, c.stiction_torque_nm
        pg = c.posture_gain_nm_per_rad
        errors = [qt - st[0] for qt, st in zip(self.q_target, states, strict=True)]
        if self._mixing:
            self._mix_flexion_errors(errors, [st[0] for st in states])
        vel = []
        force = []
        for err, scale, posture in zip(errors, self._gain_scale, self._posture, strict=True):
            v = gain * err
            vel.append(vmax if v > vmax else (-vmax if v < -vmax else v))
            a = err if err >= 0.0 else -err
            f = pg * a + 0.05 if posture else scale * (kp * a + stic)
            force.append(tmax if f > tmax else f)
        self.send_motors(vel, force)

    def send_motors(self, velocities: list[float], forces: list[float]) -> None:
        """The servo command itself (a separate method so a benchmark can record or replay it)."""
        p.setJointMotorControlArray(
            self.body,
            self.joints,
            p.VELOCITY_CONTROL,
            targetVelocities=velocities,
            forces=forces,
            physicsClientId=self.world.client,
        )

    # -- sensing -----------------------------------------------------------------------------
    def accumulate_contacts(self, target_body: int = -1) -> float:
        """Once per physics step: add this step's normal force on each fingertip pad.

        Returns the total normal force the whole hand presses on ``target_body`` with (N).
        """
        contacts = p.getContactPoints(bodyA=self.body, physicsClientId=self.world.client)
        fs = self._force_sum
        finger_of = self.sensor_finger
        on_target = 0.0
        for cp in contacts:
            if cp[_BODY_B] == target_body:
                on_target += cp[_NORMAL_FORCE]
            k = finger_of.get(cp[_LINK_A])
            if k is not None:
                fs[k] += cp[_NORMAL_FORCE]
        self._force_steps += 1
        self._last_contacts = contacts
        return on_target

    def read_fingers(self) -> list[FingerReadout]:
        """Mean normal force over the steps since the last read, and the slip speed now."""
        n = max(1, self._force_steps)
        out = [FingerReadout(normal_force_n=f / n) for f in self._force_sum]
        self._force_sum = [0.0] * 4
        self._force_steps = 0
        # strongest contact per finger, for slip speed; the deepest into a compliant body, for
        # the dent (into a rigid body the overlap is the solver's error, not a dent)
        best: dict[int, ContactPoint] = {}
        compliant = self.world.compliant
        finger_of = self.sensor_finger
        for raw in self._last_contacts:
            k = finger_of.get(raw[_LINK_A])
            if k is None or raw[_NORMAL_FORCE] <= 0.0:
                continue
            cp = ContactPoint._make(raw)
            if k not in best or cp.normal_force_n > best[k].normal_force_n:
                best[k] = cp
            if cp.body_b in compliant and -cp.distance_m > out[k].indentation_m:
                out[k].indentation_m = -cp.distance_m
        if best:
            cid = self.world.client
            links = [cp.link_a for cp in best.values()]
            states = p.getLinkStates(self.body, links, computeLinkVelocity=1, physicsClientId=cid)
            for (k, cp), ls in zip(best.items(), states, strict=True):
                out[k].in_contact = True
                out[k].slip_speed_m_s = self._slip_speed(cp, ls, cid)
        return out

    def _slip_speed(self, cp, ls, cid: int) -> float:
        """Tangential speed of the fingertip over the touched surface at contact ``cp``; ``ls``
        is the fingertip link's state (with velocities)."""
        com, v_lin, v_ang = ls[0], ls[6], ls[7]
        pa = cp.position_on_a
        va = _point_velocity(v_lin, v_ang, com, pa)
        if cp.body_b == self.world.table or cp.body_b < 0:
            vb = (0.0, 0.0, 0.0)
        else:
            if cp.link_b >= 0:
                lb = p.getLinkState(
                    cp.body_b, cp.link_b, computeLinkVelocity=1, physicsClientId=cid
                )
                comb, vbl, vba = lb[0], lb[6], lb[7]
            else:
                comb, _ = p.getBasePositionAndOrientation(cp.body_b, physicsClientId=cid)
                vbl, vba = p.getBaseVelocity(cp.body_b, physicsClientId=cid)
            vb = _point_velocity(vbl, vba, comb, cp.position_on_b)
        rel = [va[i] - vb[i] for i in range(3)]
        nrm = cp.normal_on_b
        dn = rel[0] * nrm[0] + rel[1] * nrm[1] + rel[2] * nrm[2]
        tang = [rel[i] - dn * nrm[i] for i in range(3)]
        return math.sqrt(tang[0] ** 2 + tang[1] ** 2 + tang[2] ** 2)

    def joint_angles(self) -> np.ndarray:
        states = p.getJointStates(self.body, self.joints, physicsClientId=self.world.client)
        return np.array([s[0] for s in states])


def _point_velocity(v, w, com, point) -> tuple[float, float, float]:
    r = (point[0] - com[0], point[1] - com[1], point[2] - com[2])
    return (
        v[0] + w[1] * r[2] - w[2] * r[1],
        v[1] + w[2] * r[0] - w[0] * r[2],
        v[2] + w[0] * r[1] - w[1] * r[0],
    )
