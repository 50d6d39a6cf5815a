"""Synthetic one-shot demonstrations, as a 2-D camera would see them (SPEC 7; paper: Visual Guidance
and Self-Adaptation, Robotic Skill Learning, Fig. 5).

A kinematic human hand (21 key points in MediaPipe's order, bone lengths of an adult hand, four
joint parameters per finger) is moved through a scripted task: a ``DemoScript`` is a sequence of
keyframes (time, wrist position and orientation in the world frame, posture name), interpolated
with minimum-jerk position profiles, slerped orientation and smooth posture transitions. A
pinhole ``Camera`` (30 Hz) films it; ``render_demo`` turns each frame into a ``HandObservation``
as MediaPipe would report it (pixels with detection noise and per-frame jitter, hand-frame
landmarks in metres with noise, dropped frames), all drawn from one seeded
``numpy.random.Generator``.

``recover_demo`` then runs the same code path a real video takes after the landmark stage
(``hinst.teaching.tracking.HandPipeline``: EPnP pose -> wrist in the camera frame -> 1-euro
smoothing -> fuzzy posture with hysteresis), maps the wrist into the world with the camera pose,
and bridges the frames without a detection (interpolating the wrist, holding the posture).

Hand frame (right hand; a left hand mirrors x): origin at the wrist (landmark 0), +y from the wrist
towards the middle-finger knuckle, +x towards the thumb (radial) side, +z out of the palm (volar);
fingers flex towards +z. The observations' ``world_m`` are centred on the key points' centroid, as
MediaPipe's world landmarks sit around the hand's centre.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from hinst.teaching.intent import N_LANDMARKS, Posture
from hinst.teaching.tracking import HandObservation, HandPipeline, PipelineConfig

# --------------------------------------------------------------------------- rotations


def rotvec_to_matrix(rotvec: Sequence[float] | np.ndarray) -> np.ndarray:
    """Rodrigues' formula (axis * angle, radians) -> 3x3 rotation matrix."""
    r = np.asarray(rotvec, dtype=float).reshape(3)
    theta = float(np.linalg.norm(r))
    if theta < 1e-12:
        return np.eye(3)
    k = r / theta
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(theta) * kx + (1.0 - math.cos(theta)) * (kx @ kx)


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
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


def _matrix_from_quat(q: np.ndarray) -> np.ndarray:
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _slerp(q0: np.ndarray, q1: np.ndarray, s: float) -> np.ndarray:
    dot = float(np.dot(q0, q1))
    if dot < 0.0:
        q1, dot = -q1, -dot
    if dot > 0.9995:
        q = q0 + s * (q1 - q0)
        return q / np.linalg.norm(q)
    omega = math.acos(dot)
    return (math.sin((1 - s) * omega) * q0 + math.sin(s * omega) * q1) / math.sin(omega)


def _rotate(v: np.ndarray, axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotate ``v`` about the unit ``axis`` by ``angle`` (Rodrigues)."""
    c, s = math.cos(angle), math.sin(angle)
    return v * c + np.cross(axis, v) * s + axis * float(np.dot(axis, v)) * (1.0 - c)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def min_jerk(s: float | np.ndarray) -> np.ndarray:
    """Minimum-jerk time scaling 10 s^3 - 15 s^4 + 6 s^5 on [0, 1] (zero speed and acceleration
    at both ends)."""
    s = np.clip(np.asarray(s, dtype=float), 0.0, 1.0)
    return s**3 * (10.0 + s * (-15.0 + 6.0 * s))


# --------------------------------------------------------------------------- hand model


@dataclass(frozen=True)
class HandModelConfig:
    """Geometry of an adult hand (~0.19-0.20 m long), right hand, hand frame, metres.

    Phalanx lengths follow the proportions of Buchholz, Armstrong & Goldstein (1992, J. Biomed.
    Eng.) for a ~0.19 m hand, rounded; the distal values reach the fingertip. Knuckles sit on a
    slight transverse arch (the ulnar side more volar).
    """

    # knuckle (MCP) positions of index, middle, ring, pinky, and the thumb CMC landmark
    mcp_m: tuple[tuple[float, float, float], ...] = (
        (0.025, 0.090, 0.000),
        (0.003, 0.095, 0.000),
        (-0.017, 0.088, 0.003),
        (-0.034, 0.078, 0.008),
    )
    thumb_cmc_m: tuple[float, float, float] = (0.025, 0.030, 0.010)
    # proximal, middle, distal(+tip) phalanx lengths of index, middle, ring, pinky
    phalanx_m: tuple[tuple[float, float, float], ...] = (
        (0.046, 0.027, 0.022),
        (0.050, 0.032, 0.023),
        (0.046, 0.031, 0.023),
        (0.038, 0.022, 0.020),
    )
    # thumb metacarpal (CMC->MCP), proximal (MCP->IP), distal (IP->tip)
    thumb_m: tuple[float, float, float] = (0.045, 0.034, 0.028)


# Hand shape: (5, 4) joint parameters, radians.
#   row 0, thumb: [radial abduction (metacarpal angle from +y towards +x), palmar abduction
#                  (towards +z), MCP flexion, IP flexion]
#   rows 1-4, index..pinky: [splay (towards the thumb side), MCP, PIP, DIP flexion]
# Picking is a tripod/pinch grip (thumb tip ~2.5 cm from the index tip); forceful is a closed
# power grip (fingers near the end of their range, thumb wrapped over them).
HAND_SHAPES: dict[Posture, np.ndarray] = {
    Posture.RELAXED: np.array(
        [
            [0.80, 0.30, 0.15, 0.10],
            [0.08, 0.15, 0.20, 0.10],
            [0.00, 0.15, 0.20, 0.10],
            [-0.06, 0.15, 0.20, 0.10],
            [-0.12, 0.15, 0.20, 0.10],
        ]
    ),
    Posture.PICKING: np.array(
        [
            [0.45, 0.85, 0.30, 0.25],
            [0.00, 0.95, 1.05, 0.70],
            [-0.03, 0.95, 1.05, 0.70],
            [-0.06, 0.95, 1.10, 0.70],
            [-0.09, 0.95, 1.10, 0.70],
        ]
    ),
    Posture.FORCEFUL: np.array(
        [
            [0.30, 1.00, 0.60, 0.50],
            [0.00, 1.45, 1.60, 1.00],
            [0.00, 1.45, 1.60, 1.00],
            [0.00, 1.45, 1.60, 1.00],
            [0.00, 1.45, 1.60, 1.00],
        ]
    ),
}


def hand_keypoints(
    shape_rad: np.ndarray, side: str = "right", model: HandModelConfig | None = None
) -> np.ndarray:
    """(21, 3) key points in the hand frame (wrist at the origin) for a (5, 4) hand shape."""
    m = model or HandModelConfig()
    q = np.asarray(shape_rad, dtype=float)
    if q.shape != (5, 4):
        raise ValueError(f"hand shape must be (5, 4), got {q.shape}")
    pts = np.zeros((N_LANDMARKS, 3))
    normal = np.array([0.0, 0.0, 1.0])
    # thumb: CMC landmark, metacarpal direction from the two abduction angles, then MCP/IP
    # flexion in the plane that bends the thumb towards the ulnar, volar side (the fingers)
    cmc = np.array(m.thumb_cmc_m)
    alpha, beta, th_mcp, th_ip = q[0]
    d = np.array(
        [math.sin(alpha) * math.cos(beta), math.cos(alpha) * math.cos(beta), math.sin(beta)]
    )
    toward = np.array([-1.0, 0.0, 1.0])
    bend = _unit(toward - d * float(np.dot(toward, d)))
    axis = _unit(np.cross(d, bend))
    pts[1] = cmc
    pts[2] = cmc + m.thumb_m[0] * d
    pts[3] = pts[2] + m.thumb_m[1] * _rotate(d, axis, th_mcp)
    pts[4] = pts[3] + m.thumb_m[2] * _rotate(d, axis, th_mcp + th_ip)
    # long fingers: splay about the palm normal, then planar flexion towards +z
    for f in range(4):
        mcp = np.array(m.mcp_m[f])
        splay, a1, a2, a3 = q[f + 1]
        d0 = _unit(mcp)
        d = _rotate(d0, normal, -splay)  # positive splay turns the finger towards +x
        axis = _unit(np.cross(d, normal))  # rotating d about it by +angle moves it to +z
        lengths = m.phalanx_m[f]
        base = 4 * f + 5
        pts[base] = mcp
        angle = 0.0
        for j, (a, length) in enumerate(zip((a1, a2, a3), lengths, strict=True)):
            angle += a
            pts[base + j + 1] = pts[base + j] + length * _rotate(d, axis, angle)
    if side == "left":
        pts[:, 0] *= -1.0
    elif side != "right":
        raise ValueError(f"side must be 'right' or 'left', got {side!r}")
    return pts


# --------------------------------------------------------------------------- script


@dataclass(frozen=True)
class Keyframe:
    """The hand at one instant: wrist pose in the world frame and the posture reached then."""

    t_s: float
    wrist_xyz_m: tuple[float, float, float]
    wrist_rotvec_rad: tuple[float, float, float]  # hand frame -> world, axis * angle
    posture: Posture

    def __post_init__(self) -> None:
        object.__setattr__(self, "posture", Posture(self.posture))
        object.__setattr__(self, "wrist_xyz_m", tuple(float(v) for v in self.wrist_xyz_m))
        object.__setattr__(self, "wrist_rotvec_rad", tuple(float(v) for v in self.wrist_rotvec_rad))


@dataclass(frozen=True, eq=False)
class HandState:
    """The scripted hand at one time."""

    t_s: float
    wrist_xyz_m: np.ndarray  # (3,) world
    rotation: np.ndarray  # (3, 3) hand frame -> world
    shape_rad: np.ndarray  # (5, 4)
    posture: Posture  # the scripted (nominal) intent


@dataclass(frozen=True)
class DemoScript:
    """A demonstration as keyframes, interpolated smoothly between them.

    Position: minimum-jerk between consecutive keyframes (the hand rests at each one).
    Orientation: slerp with the same time scaling. Posture: the hand reaches keyframe k's posture
    at ``t_k`` after a transition of ``transition_s`` (shortened to fit after keyframe k-1); the
    nominal posture label switches at the middle of that transition. The thumb leads: it finishes
    its part of a transition in the first ``1 / thumb_lead`` of it (a hand opening from a power
    grip lets go with the thumb first; 1.0 moves all joints together).
    """

    keyframes: tuple[Keyframe, ...]
    transition_s: float = 0.4
    thumb_lead: float = 2.0
    side: str = "right"
    shapes: dict[Posture, np.ndarray] = field(default_factory=lambda: dict(HAND_SHAPES))
    name: str = "demo"

    def __post_init__(self) -> None:
        kfs = tuple(self.keyframes)
        if len(kfs) < 1:
            raise ValueError("a DemoScript needs at least one keyframe")
        times = [k.t_s for k in kfs]
        if any(b <= a for a, b in zip(times, times[1:], strict=False)):
            raise ValueError(f"keyframe times must increase strictly, got {times}")
        object.__setattr__(self, "keyframes", kfs)

    @property
    def duration_s(self) -> float:
        return self.keyframes[-1].t_s

    def _transition(self, k: int) -> float:
        return min(self.transition_s, self.keyframes[k].t_s - self.keyframes[k - 1].t_s)

    def posture_at(self, t_s: float) -> Posture:
        """The nominal posture: switches at the middle of each transition."""
        current = self.keyframes[0].posture
        for k in range(1, len(self.keyframes)):
            if t_s < self.keyframes[k].t_s - self._transition(k) / 2.0:
                break
            current = self.keyframes[k].posture
        return current

    def shape_at(self, t_s: float) -> np.ndarray:
        kfs = self.keyframes
        shape = self.shapes[kfs[0].posture]
        for k in range(1, len(kfs)):
            start = kfs[k].t_s - self._transition(k)
            if t_s < start:
                break
            target = self.shapes[kfs[k].posture]
            if t_s >= kfs[k].t_s:
                shape = target
            else:
                tau = (t_s - start) / self._transition(k)
                w = np.full((5, 1), float(min_jerk(tau)))
                w[0] = float(min_jerk(tau * self.thumb_lead))
                shape = (1.0 - w) * shape + w * target
        return np.array(shape, dtype=float)

    def state_at(self, t_s: float) -> HandState:
        kfs = self.keyframes
        if t_s <= kfs[0].t_s or len(kfs) == 1:
            k0 = k1 = 0
            s = 0.0
        elif t_s >= kfs[-1].t_s:
            k0 = k1 = len(kfs) - 1
            s = 0.0
        else:
            k1 = int(np.searchsorted([k.t_s for k in kfs], t_s, side="right"))
            k0 = k1 - 1
            s = float(min_jerk((t_s - kfs[k0].t_s) / (kfs[k1].t_s - kfs[k0].t_s)))
        p0, p1 = np.array(kfs[k0].wrist_xyz_m), np.array(kfs[k1].wrist_xyz_m)
        q0 = _quat_from_matrix(rotvec_to_matrix(kfs[k0].wrist_rotvec_rad))
        q1 = _quat_from_matrix(rotvec_to_matrix(kfs[k1].wrist_rotvec_rad))
        return HandState(
            t_s=t_s,
            wrist_xyz_m=p0 + s * (p1 - p0),
            rotation=_matrix_from_quat(_slerp(q0, q1, s)),
            shape_rad=self.shape_at(t_s),
            posture=self.posture_at(t_s),
        )

    def keypoints_world(self, t_s: float) -> np.ndarray:
        """(21, 3) key points in the world frame at ``t_s``."""
        st = self.state_at(t_s)
        return hand_keypoints(st.shape_rad, self.side) @ st.rotation.T + st.wrist_xyz_m


def palm_down_rotvec(yaw_rad: float = 0.0, pitch_rad: float = 0.0) -> np.ndarray:
    """Hand orientation with the palm facing down (-z), fingers along +x turned by ``yaw_rad``
    about +z and tipped down by ``pitch_rad``; as a rotation vector (hand frame -> world)."""
    # fingers (+y_hand) -> +x_world, palm normal (+z_hand) -> -z_world, thumb (+x_hand) -> +y
    base = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    pitch = rotvec_to_matrix([0.0, pitch_rad, 0.0])  # about world +y: tips +x down
    yaw = rotvec_to_matrix([0.0, 0.0, yaw_rad])
    R = yaw @ pitch @ base
    q = _quat_from_matrix(R)
    angle = 2.0 * math.acos(max(-1.0, min(1.0, q[0])))
    if angle < 1e-12:
        return np.zeros(3)
    return _unit(q[1:]) * angle


def grasp_offset_hand_m(side: str = "right") -> np.ndarray:
    """Where the picking grip holds a handle, in the hand frame: between the thumb, index and
    middle tips."""
    pts = hand_keypoints(HAND_SHAPES[Posture.PICKING], side)
    return (pts[4] + pts[8] + pts[12]) / 3.0


def tongs_demo_script(
    tongs_xyz: Sequence[float],
    object_xyz: Sequence[float],
    tray_xyz: Sequence[float],
    *,
    tool_reach_m: float = 0.12,
    side: str = "right",
) -> DemoScript:
    """The default teaching task: pick up tongs, squeeze an object with them, drop it in a tray.

    Relaxed approach to the tongs, picking (grasp the tongs), move to the object, forceful
    (squeeze the tongs on it), move to the tray, relaxed (release). While the tongs are held their
    tips are ``tool_reach_m`` below the grip, so the hand works that far above the object and the
    tray.
    """
    tongs, obj, tray = (
        np.asarray(v, dtype=float).reshape(3) for v in (tongs_xyz, object_xyz, tray_xyz)
    )
    up = np.array([0.0, 0.0, 1.0])
    offset = grasp_offset_hand_m(side)

    def wrist_for(grip_point: np.ndarray, rotvec: np.ndarray) -> tuple[float, float, float]:
        w = grip_point - rotvec_to_matrix(rotvec) @ offset
        return (float(w[0]), float(w[1]), float(w[2]))

    r0 = palm_down_rotvec(0.0, math.radians(25.0))
    r_obj = palm_down_rotvec(math.radians(15.0), math.radians(30.0))
    r_tray = palm_down_rotvec(math.radians(35.0), math.radians(30.0))
    R, P, F = Posture.RELAXED, Posture.PICKING, Posture.FORCEFUL
    reach = up * tool_reach_m
    kf = [
        (0.0, tongs + np.array([-0.15, -0.05, 0.20]), r0, R),  # start, hand open
        (1.6, tongs + up * 0.08, r0, R),  # above the tongs
        (2.4, tongs, r0, R),  # down to the handle
        (3.0, tongs, r0, P),  # grasp the tongs
        (3.6, tongs, r0, P),
        (4.6, tongs + up * 0.10, r0, P),  # lift them
        (6.2, obj + reach + up * 0.06, r_obj, P),  # carry them above the object
        (7.0, obj + reach, r_obj, P),  # tongs around the object
        (7.6, obj + reach, r_obj, F),  # squeeze
        (8.2, obj + reach, r_obj, F),
        (9.0, obj + reach + up * 0.08, r_obj, F),  # lift the object
        (10.6, tray + reach + up * 0.06, r_tray, F),  # carry it over the tray
        (11.2, tray + reach, r_tray, F),
        (11.8, tray + reach, r_tray, R),  # release it (the tongs stay in the hand)
        (13.0, tray + reach + up * 0.10, r_tray, R),  # withdraw
    ]
    frames = tuple(Keyframe(t, wrist_for(g, r), tuple(r), p) for t, g, r, p in kf)
    return DemoScript(frames, side=side, name="tongs_pick_and_place")


# --------------------------------------------------------------------------- camera and render


@dataclass(frozen=True, eq=False)
class Camera:
    """Pinhole camera (OpenCV axes: x right, y down, z forward), no distortion.

    ``rotation_world`` has the camera axes in world coordinates as its columns;
    ``position_m`` is the optical centre in the world.
    """

    K: np.ndarray
    rotation_world: np.ndarray
    position_m: np.ndarray
    width_px: int = 640
    height_px: int = 480
    fps_hz: float = 30.0

    @classmethod
    def look_at(
        cls,
        position_m: Sequence[float],
        target_m: Sequence[float],
        *,
        width_px: int = 640,
        height_px: int = 480,
        focal_px: float = 600.0,
        fps_hz: float = 30.0,
        up: Sequence[float] = (0.0, 0.0, 1.0),
    ) -> Camera:
        c = np.asarray(position_m, dtype=float)
        z = _unit(np.asarray(target_m, dtype=float) - c)
        x = np.cross(z, np.asarray(up, dtype=float))
        if np.linalg.norm(x) < 1e-9:
            raise ValueError("camera viewing direction is parallel to 'up'")
        x = _unit(x)
        y = np.cross(z, x)
        K = np.array([[focal_px, 0.0, width_px / 2.0], [0.0, focal_px, height_px / 2.0], [0, 0, 1]])
        return cls(K, np.column_stack([x, y, z]), c, width_px, height_px, fps_hz)

    @property
    def world_from_camera(self) -> np.ndarray:
        """4x4 transform taking camera-frame points to the world."""
        T = np.eye(4)
        T[:3, :3] = self.rotation_world
        T[:3, 3] = self.position_m
        return T

    def to_camera(self, points_world: np.ndarray) -> np.ndarray:
        return (np.asarray(points_world, dtype=float) - self.position_m) @ self.rotation_world

    def project(self, points_world: np.ndarray) -> np.ndarray:
        """(N, 2) pixels of world points (they must be in front of the camera)."""
        pc = self.to_camera(points_world)
        uvw = pc @ self.K.T
        return uvw[:, :2] / uvw[:, 2:3]


def default_camera(workspace_m: Sequence[float] = (0.45, 0.05, 0.12)) -> Camera:
    """A 640x480, 30 Hz webcam to the side of and above the workspace, looking at it."""
    target = np.asarray(workspace_m, dtype=float)
    return Camera.look_at(target + np.array([0.0, -0.75, 0.45]), target)


@dataclass(frozen=True)
class DemoNoise:
    """How the detector's output differs from the truth.

    Pixels get i.i.d. Gaussian noise per landmark plus one Gaussian offset per frame (jitter);
    hand-frame landmarks get Gaussian noise and a per-frame scale error (MediaPipe's metric scale
    is itself an estimate). A frame is dropped (no observation) with ``drop_probability``, inside
    any of ``drop_spans_s`` (start, end), or when the wrist leaves the image.
    """

    pixel_sigma_px: float = 1.0
    jitter_sigma_px: float = 1.0
    world_sigma_m: float = 0.002
    world_scale_sigma: float = 0.0
    drop_probability: float = 0.0
    drop_spans_s: tuple[tuple[float, float], ...] = ()
    score_range: tuple[float, float] = (0.90, 0.99)

    @classmethod
    def none(cls) -> DemoNoise:
        return cls(0.0, 0.0, 0.0, 0.0, 0.0)

    @classmethod
    def low(cls) -> DemoNoise:
        return cls(pixel_sigma_px=0.5, jitter_sigma_px=0.5, world_sigma_m=0.001)


# MediaPipe's legacy API assumes a mirrored selfie view, so on an unmirrored camera it labels a
# right hand "Left" (see NOTES); the synthetic observations carry the same label.
_MEDIAPIPE_LABEL = {"right": "Left", "left": "Right"}


def render_demo(
    script: DemoScript, camera: Camera, noise: DemoNoise | None = None, seed: int = 0
) -> list[HandObservation]:
    """Film ``script`` with ``camera``: one HandObservation per frame that is not dropped.

    Frames are at t = i / fps for i = 0 .. floor(duration * fps). Every frame draws the same
    random numbers (dropped or not), so changing the drop settings leaves the other frames' noise
    unchanged. Deterministic for a given seed.
    """
    noise = noise or DemoNoise()
    rng = np.random.default_rng(seed)
    n_frames = int(math.floor(script.duration_s * camera.fps_hz + 1e-9)) + 1
    label = _MEDIAPIPE_LABEL[script.side]
    out: list[HandObservation] = []
    for i in range(n_frames):
        t = i / camera.fps_hz
        pix_noise = rng.normal(0.0, 1.0, (N_LANDMARKS, 2)) * noise.pixel_sigma_px
        jitter = rng.normal(0.0, 1.0, 2) * noise.jitter_sigma_px
        world_noise = rng.normal(0.0, 1.0, (N_LANDMARKS, 3)) * noise.world_sigma_m
        scale = 1.0 + rng.normal() * noise.world_scale_sigma
        drop = rng.random() < noise.drop_probability
        score = rng.uniform(*noise.score_range)
        if drop or any(a <= t <= b for a, b in noise.drop_spans_s):
            continue
        st = script.state_at(t)
        local = hand_keypoints(st.shape_rad, script.side)
        world = local @ st.rotation.T + st.wrist_xyz_m
        cam = camera.to_camera(world)
        if np.any(cam[:, 2] <= 0.05):
            continue  # behind or touching the lens
        px = camera.project(world) + pix_noise + jitter
        u, v = px[0]
        if not (0.0 <= u < camera.width_px and 0.0 <= v < camera.height_px):
            continue  # the wrist left the image: a detector would lose the hand
        centred = (local - local.mean(axis=0)) * scale + world_noise
        out.append(HandObservation(i, t, px, centred, label, float(score)))
    return out


# --------------------------------------------------------------------------- recovery


@dataclass(frozen=True, eq=False)
class RecoveredDemo:
    """Per-frame result of ``recover_demo`` over a contiguous range of frames."""

    frames: np.ndarray  # (n,) frame indices
    t_s: np.ndarray  # (n,)
    wrist_world_m: np.ndarray  # (n, 3)
    posture: tuple[Posture, ...]  # (n,) intent after hysteresis (held over gaps)
    observed: np.ndarray  # (n,) bool: a detection with a pose on this frame
    flexion_rad: np.ndarray  # (n, 5), NaN on bridged frames
    reprojection_px: np.ndarray  # (n,), NaN on bridged frames
    gaps: tuple[tuple[int, int], ...]  # (first frame, length) of each run of bridged frames

    @property
    def bridged_frames(self) -> int:
        return int((~self.observed).sum())

    @property
    def longest_gap_frames(self) -> int:
        return max((n for _, n in self.gaps), default=0)

    def segments(self) -> list[tuple[Posture, float, float]]:
        """Runs of constant intent as (posture, t_start_s, t_end_s)."""
        out: list[tuple[Posture, float, float]] = []
        start = 0
        for i in range(1, len(self.posture) + 1):
            if i == len(self.posture) or self.posture[i] != self.posture[start]:
                out.append((self.posture[start], float(self.t_s[start]), float(self.t_s[i - 1])))
                start = i
        return out


def _runs(mask: np.ndarray, frames: np.ndarray) -> tuple[tuple[int, int], ...]:
    runs: list[tuple[int, int]] = []
    i = 0
    while i < len(mask):
        if mask[i]:
            j = i
            while j < len(mask) and mask[j]:
                j += 1
            runs.append((int(frames[i]), j - i))
            i = j
        else:
            i += 1
    return tuple(runs)


def recover_demo(
    observations: Sequence[HandObservation],
    K: np.ndarray,
    world_from_camera: np.ndarray | None = None,
    *,
    fps_hz: float | None = None,
    n_frames: int | None = None,
    config: PipelineConfig | None = None,
) -> RecoveredDemo:
    """Wrist trajectory (world frame) and intent timeline from per-frame hand observations.

    Runs ``HandPipeline`` (EPnP -> wrist in the camera frame, 1-euro smoothing, fuzzy posture
    with hysteresis) on each observation, maps the wrist to the world with ``world_from_camera``
    (4x4; identity = report camera coordinates), and fills frames with no detection (or no pose):
    the wrist is interpolated linearly between the neighbouring detections (held before the
    first and after the last), the posture is held. Frames cover ``0 .. n_frames - 1`` if
    ``n_frames`` is given, else the first to the last observed frame.
    """
    obs = sorted(observations, key=lambda o: o.frame)
    if not obs:
        raise ValueError("recover_demo needs at least one observation")
    T = np.eye(4) if world_from_camera is None else np.asarray(world_from_camera, dtype=float)
    if fps_hz is None:
        df = np.diff([o.frame for o in obs])
        dt = np.diff([o.t_s for o in obs])
        ok = df > 0
        fps_hz = float(np.median(df[ok] / dt[ok])) if ok.any() else 30.0
    first = 0 if n_frames is not None else obs[0].frame
    last = n_frames - 1 if n_frames is not None else obs[-1].frame
    frames = np.arange(first, last + 1)
    n = len(frames)
    wrist = np.full((n, 3), np.nan)
    flex = np.full((n, 5), np.nan)
    reproj = np.full(n, np.nan)
    postures: list[Posture | None] = [None] * n
    t_s = frames / fps_hz
    pipe = HandPipeline(K, config)
    for o in obs:
        if not first <= o.frame <= last:
            continue
        i = o.frame - first
        r = pipe.step(o)
        t_s[i] = o.t_s
        postures[i] = r.posture
        flex[i] = r.flexion_rad
        if r.pose is not None and np.all(np.isfinite(r.wrist_camera_m)):
            wrist[i] = T[:3, :3] @ r.wrist_camera_m + T[:3, 3]
            reproj[i] = r.pose.reprojection_px
    observed = np.isfinite(wrist[:, 0])
    if not observed.any():
        raise ValueError("no observation gave a hand pose")
    idx = np.flatnonzero(observed)
    for k in range(3):  # np.interp holds the end values outside the observed range
        wrist[:, k] = np.interp(t_s, t_s[idx], wrist[idx, k])
    # hold the intent over gaps (and back-fill before the first detection)
    first_known = next(p for p in postures if p is not None)
    held: list[Posture] = []
    current = first_known
    for p in postures:
        current = p if p is not None else current
        held.append(current)
    return RecoveredDemo(
        frames=frames,
        t_s=t_s,
        wrist_world_m=wrist,
        posture=tuple(held),
        observed=observed,
        flexion_rad=flex,
        reprojection_px=reproj,
        gaps=_runs(~observed, frames),
    )
