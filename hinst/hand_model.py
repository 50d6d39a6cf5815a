"""The Allegro-like right hand as data: kinematics, inertias, URDF, and finger inverse kinematics.

Pure numpy (no pybullet), so grasp planning is testable on its own and never loads the
simulator; :mod:`hinst.sim.hand` builds the pybullet body from :func:`urdf_text`. Dimensions and
joint limits are the published Allegro v3 facts (SimLab's URDF and MuJoCo Menagerie's model; see
``../shared/NOTES.md``). The public descriptions carry no inertias: we give each link the inertia
of a solid capsule of its mass (masses from dex-urdf), plus a rotor inertia (armature) about each
joint axis, as a geared motor has.

Hand frame: fingers extend along +z, they flex towards +x (the palm faces +x), the index finger is
at +y. Four fingers, in this order everywhere in ``hinst``: index, middle, ring, thumb.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from hinst.geometry import rpy_matrix, unit_axis_angle_matrix

FINGERS = ("index", "middle", "ring", "thumb")
# which of the 16 joints the hand holds by a stiff posture servo that does not scale with the
# grip gain (each finger's rotation j0, the thumb's j12 and j13); the rest flex with the gain
POSTURE_JOINT = (True, False, False, False) * 3 + (True, True, False, False)
TIP_RADIUS_M = 0.012  # fingertip collision sphere / sensor pad radius (Allegro tip)


@dataclass(frozen=True)
class JointSpec:
    """One revolute joint: its origin in the parent link frame, axis, limits, and child link."""

    name: str
    xyz_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float]
    axis: tuple[float, float, float]
    lower_rad: float
    upper_rad: float
    link_length_m: float  # child link extends along its +z by this much (capsule)
    link_mass_kg: float


@dataclass(frozen=True)
class FingerSpec:
    name: str
    joints: tuple[JointSpec, ...]
    tip_offset_m: float  # distal joint to fingertip centre, along the last link's +z


def _finger(prefix: str, y: float, z: float, roll: float) -> FingerSpec:
    lim = ((-0.47, 0.47), (-0.196, 1.61), (-0.174, 1.709), (-0.227, 1.618))
    return FingerSpec(
        prefix,
        (
            JointSpec(
                f"{prefix}_j0", (0.0, y, z), (roll, 0, 0), (0, 0, 1), *lim[0], 0.0164, 0.0119
            ),
            JointSpec(f"{prefix}_j1", (0, 0, 0.0164), (0, 0, 0), (0, 1, 0), *lim[1], 0.054, 0.065),
            JointSpec(f"{prefix}_j2", (0, 0, 0.054), (0, 0, 0), (0, 1, 0), *lim[2], 0.0384, 0.0355),
            JointSpec(
                f"{prefix}_j3", (0, 0, 0.0384), (0, 0, 0), (0, 1, 0), *lim[3], 0.0267, 0.0168
            ),
        ),
        tip_offset_m=0.0267,
    )


def _thumb() -> FingerSpec:
    return FingerSpec(
        "thumb",
        (
            JointSpec(
                "thumb_j12",
                (-0.0182, 0.019333, -0.045987),
                (math.pi, -1.48353, 1.5708),
                (-1, 0, 0),
                0.263,
                1.396,
                0.010,
                0.0176,
            ),
            JointSpec(
                "thumb_j13",
                (-0.027, 0.005, 0.0399),
                (0, 0, 0),
                (0, 0, 1),
                -0.105,
                1.163,
                0.0177,
                0.0119,
            ),
            JointSpec(
                "thumb_j14", (0, 0, 0.0177), (0, 0, 0), (0, 1, 0), -0.189, 1.644, 0.0514, 0.038
            ),
            JointSpec(
                "thumb_j15", (0, 0, 0.0514), (0, 0, 0), (0, 1, 0), -0.162, 1.719, 0.0423, 0.0388
            ),
        ),
        tip_offset_m=0.0423,
    )


@dataclass(frozen=True)
class HandGeometry:
    """The whole hand: palm box and four fingers (index, middle, ring, thumb)."""

    fingers: tuple[FingerSpec, ...] = field(
        default_factory=lambda: (
            _finger("index", 0.0435, -0.001542, -0.08726646),
            _finger("middle", 0.0, 0.0007, 0.0),
            _finger("ring", -0.0435, -0.001542, 0.08726646),
            _thumb(),
        )
    )
    palm_mass_kg: float = 0.415
    palm_size_m: tuple[float, float, float] = (0.0408, 0.113, 0.095)
    palm_center_m: tuple[float, float, float] = (-0.0093, 0.0, -0.0475)
    link_radius_m: float = 0.012
    armature_kg_m2: float = 2e-4  # reflected rotor inertia about each joint axis (choice)

    @property
    def joint_names(self) -> tuple[str, ...]:
        return tuple(j.name for f in self.fingers for j in f.joints)

    @property
    def lower(self) -> np.ndarray:
        return np.array([j.lower_rad for f in self.fingers for j in f.joints])

    @property
    def upper(self) -> np.ndarray:
        return np.array([j.upper_rad for f in self.fingers for j in f.joints])


@lru_cache(maxsize=64)
def _joint_constants(joint: JointSpec) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple]:
    """A joint's fixed parts, computed once: its origin, its origin's rotation, its axis and
    the axis's unit components (the same values the kinematics would compute each time; the
    arrays are never written to)."""
    xyz = np.asarray(joint.xyz_m)
    rpy = rpy_matrix(*joint.rpy_rad)
    axis = np.asarray(joint.axis, float)
    for a in (xyz, rpy, axis):
        a.flags.writeable = False
    return xyz, rpy, axis, tuple(np.asarray(axis, float) / np.linalg.norm(axis))


def _finger_frames(finger: FingerSpec, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint positions (4, 3), joint axes in the hand frame (4, 3), and the tip centre (3,)."""
    R = np.eye(3)
    t = np.zeros(3)
    pos = np.empty((4, 3))
    axes = np.empty((4, 3))
    for i, (j, qi) in enumerate(zip(finger.joints, q, strict=True)):
        xyz, rpy, axis, unit = _joint_constants(j)
        t = t + R @ xyz
        R = R @ rpy
        pos[i] = t
        axes[i] = R @ axis
        R = R @ unit_axis_angle_matrix(*unit, qi)
    return pos, axes, t + R @ np.array([0.0, 0.0, finger.tip_offset_m])


def finger_tip(finger: FingerSpec, q: np.ndarray) -> np.ndarray:
    """Fingertip centre in the hand frame for this finger's four joint angles."""
    return _finger_frames(finger, q)[2]


def forward_kinematics(geometry: HandGeometry, q: np.ndarray) -> np.ndarray:
    """(4, 3) fingertip centres in the hand frame for the 16 joint angles ``q``."""
    q = np.asarray(q, float).reshape(len(geometry.fingers), 4)
    return np.array([finger_tip(f, qf) for f, qf in zip(geometry.fingers, q, strict=True)])


def _jacobian(pos: np.ndarray, axes: np.ndarray, tip: np.ndarray) -> np.ndarray:
    return np.cross(axes, tip - pos).T  # (3, joints): d tip / d q_i for revolute joints


def finger_jacobian(finger: FingerSpec, q: np.ndarray) -> np.ndarray:
    """How the fingertip centre moves with each joint at ``q``: d tip / d q (hand frame, metres
    per radian; 3 x the finger's joints)."""
    return _jacobian(*_finger_frames(finger, np.asarray(q, float)))


def self_motion_mix(
    finger: FingerSpec, q: np.ndarray, joints: list[int], gain: float
) -> np.ndarray:
    """The matrix ``P + gain (I - P)`` for the finger's ``joints`` (local indices) at ``q``: P
    projects a joint error onto the joint motions that move the fingertip (the row space of
    its Jacobian), so the error's self-motion part (the motion that leaves the fingertip where
    it is) is scaled by ``gain`` and the rest kept whole. Three parallel flexion joints move the
    tip in a plane: their Jacobian has rank 2, the self-motion ``n`` is the cross product of two
    of its rows, and ``P = I - n n^T``. Joints with no self-motion (fewer than three, like the
    thumb's two flexion joints) give the identity."""
    k = len(joints)
    if k != 3:
        return np.eye(k)
    pos, axes, tip = _finger_frames(finger, np.asarray(q, float))
    cols = [_cross(axes[j], tip - pos[j]) for j in joints]  # d tip / d q_j
    rows = [[c[r] for c in cols] for r in range(3)]
    best = max((_cross(rows[a], rows[b]) for a, b in ((0, 1), (0, 2), (1, 2))), key=_norm2)
    size = math.sqrt(_norm2(best))
    n = np.array(best) / size if size > 1e-12 else np.zeros(3)
    return np.eye(3) - (1.0 - gain) * np.outer(n, n)


def _cross(a, b) -> tuple[float, float, float]:
    return (
        float(a[1] * b[2] - a[2] * b[1]),
        float(a[2] * b[0] - a[0] * b[2]),
        float(a[0] * b[1] - a[1] * b[0]),
    )


def _norm2(v) -> float:
    return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]


def finger_ik(
    finger: FingerSpec,
    target_m: np.ndarray,
    q0: np.ndarray,
    iterations: int = 80,
    damping: float = 1e-4,
    posture_weight: float = 0.05,
) -> tuple[np.ndarray, float]:
    """Damped least squares IK of one finger's tip to ``target_m`` (hand frame).

    Returns the joint angles (inside the limits) and the remaining distance in metres. The
    redundant degree of freedom is pulled gently towards ``q0`` (the pre-shape posture).
    """
    lo = np.array([j.lower_rad for j in finger.joints])
    hi = np.array([j.upper_rad for j in finger.joints])
    q0 = np.clip(np.asarray(q0, float), lo, hi)
    q = q0.copy()
    target = np.asarray(target_m, float)
    for _ in range(iterations):
        pos, axes, tip = _finger_frames(finger, q)
        e = target - tip
        if e @ e < 1e-8:
            break
        J = _jacobian(pos, axes, tip)
        JJt = J @ J.T + damping * np.eye(3)
        step = J.T @ np.linalg.solve(JJt, e)
        null = np.eye(4) - J.T @ np.linalg.solve(JJt, J)
        step += posture_weight * null @ (q0 - q)
        q = np.clip(q + np.clip(step, -0.2, 0.2), lo, hi)
    return q, float(np.linalg.norm(target - finger_tip(finger, q)))


def _inertia_xml(mass: float, length: float, radius: float, armature: float) -> str:
    L = max(length, 1e-3)
    ixx = mass * (3 * radius**2 + L**2) / 12 + armature
    izz = mass * radius**2 / 2 + armature
    return (
        f'<inertial><origin xyz="0 0 {L / 2:.6f}"/><mass value="{mass:.6f}"/>'
        f'<inertia ixx="{ixx:.3e}" iyy="{ixx:.3e}" izz="{izz:.3e}" ixy="0" ixz="0" iyz="0"/>'
        "</inertial>"
    )


def urdf_text(geometry: HandGeometry | None = None) -> str:
    """URDF of the hand; each distal link ends in the fingertip sphere (the sensor pad)."""
    g = geometry or HandGeometry()
    r = g.link_radius_m
    px, py, pz = g.palm_size_m
    cx, cy, cz = g.palm_center_m
    ipalm = g.palm_mass_kg / 12
    out = [
        '<?xml version="1.0"?>',
        '<robot name="hinst_allegro_right">',
        # the palm's inertial frame is put at the link frame: pybullet reports base poses and
        # pins constraints at the inertial frame, and the palm is held by the mount anyway
        '<link name="palm"><inertial><origin xyz="0 0 0"/>'
        f'<mass value="{g.palm_mass_kg}"/><inertia ixx="{ipalm * (py**2 + pz**2):.3e}" '
        f'iyy="{ipalm * (px**2 + pz**2):.3e}" izz="{ipalm * (px**2 + py**2):.3e}" '
        'ixy="0" ixz="0" iyz="0"/></inertial>'
        f'<collision><origin xyz="{cx} {cy} {cz}"/><geometry><box size="{px} {py} {pz}"/>'
        f'</geometry></collision><visual><origin xyz="{cx} {cy} {cz}"/><geometry>'
        f'<box size="{px} {py} {pz}"/></geometry><material name="dark"><color '
        'rgba="0.2 0.2 0.22 1"/></material></visual></link>',
    ]
    for f in g.fingers:
        parent = "palm"
        last = len(f.joints) - 1
        for n, j in enumerate(f.joints):
            child = j.name.replace("_j", "_link")
            L = j.link_length_m
            # the distal link also carries the fingertip sphere (the sensor pad) at its end
            pad = (
                f'<collision><origin xyz="0 0 {f.tip_offset_m}"/><geometry><sphere '
                f'radius="{TIP_RADIUS_M}"/></geometry></collision><visual><origin '
                f'xyz="0 0 {f.tip_offset_m}"/><geometry><sphere radius="{TIP_RADIUS_M}"/>'
                '</geometry><material name="pad"><color rgba="0.9 0.75 0.2 1"/></material>'
                "</visual>"
                if n == last
                else ""
            )
            out.append(
                f'<link name="{child}">{_inertia_xml(j.link_mass_kg, L, r, g.armature_kg_m2)}'
                f'<collision><origin xyz="0 0 {L / 2:.6f}"/><geometry><capsule radius="{r}" '
                f'length="{L}"/></geometry></collision><visual><origin xyz="0 0 {L / 2:.6f}"/>'
                f'<geometry><capsule radius="{r}" length="{L}"/></geometry><material '
                f'name="grey"><color rgba="0.55 0.55 0.58 1"/></material></visual>{pad}</link>'
            )
            out.append(
                f'<joint name="{j.name}" type="revolute"><parent link="{parent}"/>'
                f'<child link="{child}"/><origin xyz="{" ".join(map(str, j.xyz_m))}" '
                f'rpy="{" ".join(map(str, j.rpy_rad))}"/><axis xyz="{" ".join(map(str, j.axis))}"/>'
                f'<limit lower="{j.lower_rad}" upper="{j.upper_rad}" effort="10" velocity="10"/>'
                "</joint>"
            )
            parent = child
    out.append("</robot>")
    return "\n".join(out)
