"""Rotations and motion time scaling, in one place (pure Python and numpy; no pybullet).

Conventions: rotation matrices act on column vectors (``world = R @ local``); quaternions are
(x, y, z, w) unless a name says ``wxyz``; URDF roll-pitch-yaw is ``R = Rz(yaw) Ry(pitch) Rx(roll)``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np


# -- time scaling -------------------------------------------------------------------------------
def min_jerk(s):
    """Minimum-jerk time scaling 10 s^3 - 15 s^4 + 6 s^5 of a progress ``s`` clipped to [0, 1]
    (zero speed and acceleration at both ends); a float for a float, an array for an array."""
    if isinstance(s, float | int):
        s = min(max(float(s), 0.0), 1.0)
        return s * s * s * (10.0 + s * (-15.0 + 6.0 * s))
    a = np.clip(np.asarray(s, dtype=float), 0.0, 1.0)
    return a * a * a * (10.0 + a * (-15.0 + 6.0 * a))


# -- rotation matrices ---------------------------------------------------------------------------
def axis_angle_matrix(axis: Sequence[float] | np.ndarray, angle_rad: float) -> np.ndarray:
    """Rotation about ``axis`` (any length) by ``angle_rad``."""
    x, y, z = np.asarray(axis, float) / np.linalg.norm(axis)
    return unit_axis_angle_matrix(x, y, z, angle_rad)


def unit_axis_angle_matrix(x: float, y: float, z: float, angle_rad: float) -> np.ndarray:
    """Rotation about the unit axis ``(x, y, z)`` by ``angle_rad`` (the axis is not
    normalised again: for kinematics that turn about fixed axes many times)."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    C = 1 - c
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return (
        axis_angle_matrix((0, 0, 1), yaw)
        @ axis_angle_matrix((0, 1, 0), pitch)
        @ axis_angle_matrix((1, 0, 0), roll)
    )


def matrix_rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll-pitch-yaw of a rotation matrix (inverse of :func:`rpy_matrix`)."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2, 0])))
    roll = math.atan2(R[2, 1], R[2, 2])
    yaw = math.atan2(R[1, 0], R[0, 0])
    return roll, pitch, yaw


def rot_y(angle_rad: float) -> np.ndarray:
    """Rotation about the y axis."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def pivoted(point, centre, axis, angle_rad: float) -> np.ndarray:
    """``point`` turned by ``angle_rad`` about the ``axis`` through ``centre``."""
    centre = np.asarray(centre, float)
    return centre + axis_angle_matrix(axis, angle_rad) @ (np.asarray(point, float) - centre)


def rotvec_to_matrix(rotvec: Sequence[float] | np.ndarray) -> np.ndarray:
    """Rodrigues' formula (axis * angle, radians) -> 3x3 rotation matrix."""
    r = np.asarray(rotvec, dtype=float).reshape(3)
    theta = float(np.linalg.norm(r))
    if theta < 1e-12:
        return np.eye(3)
    k = r / theta
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(theta) * kx + (1.0 - math.cos(theta)) * (kx @ kx)


def rotate(v: np.ndarray, axis: np.ndarray, angle_rad: float) -> np.ndarray:
    """Rotate ``v`` about the unit ``axis`` by ``angle_rad`` (Rodrigues)."""
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return v * c + np.cross(axis, v) * s + axis * float(np.dot(axis, v)) * (1.0 - c)


def unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


# -- quaternions ---------------------------------------------------------------------------------
def matrix_to_quaternion(R: np.ndarray) -> tuple[float, float, float, float]:
    """Rotation matrix -> (x, y, z, w) quaternion."""
    m = R
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w, x = 0.25 * s, (m[2, 1] - m[1, 2]) / s
        y, z = (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w, x = (m[2, 1] - m[1, 2]) / s, 0.25 * s
        y, z = (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w, x = (m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s
        y, z = 0.25 * s, (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w, x = (m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s
        y, z = (m[1, 2] + m[2, 1]) / s, 0.25 * s
    return (float(x), float(y), float(z), float(w))


def quaternion_wxyz_from_matrix(R: np.ndarray) -> np.ndarray:
    """(w, x, y, z) unit quaternion of a rotation matrix."""
    m = np.asarray(R, dtype=float)
    tr = np.trace(m)
    if tr > 0.0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (m[k, j] - m[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (m[j, i] + m[i, j]) / s
        q[1 + k] = (m[k, i] + m[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q)


def matrix_from_quaternion_wxyz(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def matrix_from_quaternion(q_xyzw: Sequence[float]) -> np.ndarray:
    """(x, y, z, w) quaternion -> rotation matrix."""
    x, y, z, w = q_xyzw
    return matrix_from_quaternion_wxyz(np.array([w, x, y, z], dtype=float))


def slerp(q0: np.ndarray, q1: np.ndarray, s: float) -> np.ndarray:
    """Spherical interpolation of two unit quaternions (either convention, the same for both)."""
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        q = q0 + s * (q1 - q0)
        return q / np.linalg.norm(q)
    omega = math.acos(dot)
    return (math.sin((1 - s) * omega) * q0 + math.sin(s * omega) * q1) / math.sin(omega)
