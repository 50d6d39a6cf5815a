"""An RGB-D camera on the robot's mast: colour, metric depth, segmentation, intrinsics.

Paper: "The Action Model Library and Basic Robotic Primitives" (visual locating; SPEC section 8).
The real robot carries a ZED 2i stereo camera; here pybullet's TinyRenderer (no GPU) renders the
colour image, the depth buffer and the segmentation mask of body ids in one call. Rendering costs
milliseconds (640x480 ~30 ms, 320x240 ~8 ms), so a frame is taken when the robot looks, never
every tick.

Conventions:

* pixels are ``(u, v)`` = (column, row), ``(0, 0)`` the top-left pixel; arrays are indexed
  ``[v, u]``; a pixel shows what lies on the ray through its integer coordinates;
* TinyRenderer samples pixel ``u`` at screen x = ``u`` and row ``v`` at screen y = ``H - 1 - v``
  (pixel corners, not centres: measured, a centred symmetric body covers columns symmetric about
  ``W / 2`` and rows symmetric about ``H / 2 - 1``), so the principal point is
  ``(W / 2, H / 2 - 1)``, not the textbook ``((W - 1) / 2, (H - 1) / 2)``; half a pixel off
  would tilt every ray by ~1.2 mrad at 640x480 (about 1 mm at 1 m);
* ``depth_m`` is the z-depth along the optical axis (not the length of the ray), recovered from
  pybullet's nonlinear [0, 1] depth buffer ``d`` with the near/far planes:
  ``z = far * near / (far - (far - near) * d)``; pixels where nothing was hit hold ``inf``;
* ``intrinsics`` is the OpenCV ``K`` (camera axes x right, y down, z forward), square pixels;
* ``view_matrix`` / ``projection_matrix`` are pybullet's (OpenGL) matrices as ordinary 4x4
  row-major numpy arrays acting on column vectors (``x_eye = view_matrix @ x_world``);
* ``world_from_camera`` maps OpenCV camera coordinates to the world.

The pure geometry (unprojection, the base frame) lives in :mod:`hinst.perception`, which has no
pybullet; this module wraps it for frames.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from hinst.perception import unproject, world_to_base
from hinst.sim.world import World

__all__ = [
    "RGBDCamera",
    "RGBDFrame",
    "render",
    "pixel_to_world",
    "world_to_pixel",
    "point_cloud",
    "world_to_base",
    "depth_buffer_to_m",
]

# OpenGL eye axes (x right, y up, looking along -z) -> OpenCV camera axes (x right, y down, +z)
_GL_FROM_CV = np.diag([1.0, -1.0, -1.0, 1.0])


@dataclass(frozen=True)
class RGBDCamera:
    """Pose and intrinsics of a pinhole RGB-D camera.

    Default: on the robot's head/mast 0.9 m above the table top and 0.5 m back from the table
    centre, looking down at the centre (about 61 degrees below the horizontal). ``fov_deg`` is
    the vertical field of view.
    """

    position_m: tuple[float, float, float] = (-0.5, 0.0, 0.9)
    target_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov_deg: float = 60.0
    width_px: int = 640
    height_px: int = 480
    near_m: float = 0.05
    far_m: float = 3.0

    def __post_init__(self) -> None:
        if not 0 < self.near_m < self.far_m:
            raise ValueError(f"need 0 < near_m < far_m, got {self.near_m}, {self.far_m}")
        if not 0 < self.fov_deg < 180:
            raise ValueError(f"fov_deg must lie in (0, 180), got {self.fov_deg}")
        if self.width_px < 1 or self.height_px < 1:
            raise ValueError(f"image size must be positive, got {self.width_px}x{self.height_px}")
        d = np.subtract(self.target_m, self.position_m)
        if np.linalg.norm(d) < 1e-9:
            raise ValueError("camera target coincides with its position")
        if np.linalg.norm(np.cross(d, self.up)) < 1e-9 * np.linalg.norm(d):
            raise ValueError("camera viewing direction is parallel to 'up'")

    @property
    def aspect(self) -> float:
        return self.width_px / self.height_px

    @property
    def focal_px(self) -> float:
        """Focal length in pixels (the same for x and y)."""
        return 0.5 * self.height_px / math.tan(math.radians(self.fov_deg) / 2)

    @property
    def intrinsics(self) -> np.ndarray:
        """OpenCV 3x3 ``K`` of the rays TinyRenderer actually samples (see the module docstring)."""
        f = self.focal_px
        cx, cy = self.width_px / 2, self.height_px / 2 - 1
        return np.array([[f, 0.0, cx], [0.0, f, cy], [0.0, 0.0, 1.0]])

    def view_matrix(self) -> np.ndarray:
        """World -> OpenGL eye coordinates (4x4, column vectors)."""
        flat = p.computeViewMatrix(list(self.position_m), list(self.target_m), list(self.up))
        return np.asarray(flat, dtype=float).reshape(4, 4).T

    def projection_matrix(self) -> np.ndarray:
        """OpenGL eye -> clip coordinates (4x4, column vectors)."""
        flat = p.computeProjectionMatrixFOV(self.fov_deg, self.aspect, self.near_m, self.far_m)
        return np.asarray(flat, dtype=float).reshape(4, 4).T


@dataclass(frozen=True, eq=False)
class RGBDFrame:
    """One capture. Arrays are (H, W[, 3]); see the module docstring for conventions."""

    rgb: np.ndarray  # uint8 (H, W, 3)
    depth_m: np.ndarray  # float64 (H, W), z-depth; inf where nothing was hit
    segmentation: np.ndarray  # int32 (H, W): body unique id, -1 for background
    view_matrix: np.ndarray  # 4x4 world -> OpenGL eye
    projection_matrix: np.ndarray  # 4x4 OpenGL eye -> clip
    intrinsics: np.ndarray  # 3x3 OpenCV K
    camera: RGBDCamera
    link_index: np.ndarray | None = None  # int32 (H, W): each pixel's link (-1 = base), if asked
    world_from_camera: np.ndarray = field(init=False)  # 4x4 OpenCV camera -> world

    def __post_init__(self) -> None:
        object.__setattr__(self, "world_from_camera", np.linalg.inv(self.view_matrix) @ _GL_FROM_CV)

    @property
    def K(self) -> np.ndarray:  # noqa: N802 - the usual name of the intrinsic matrix
        return self.intrinsics

    @property
    def width_px(self) -> int:
        return int(self.depth_m.shape[1])

    @property
    def height_px(self) -> int:
        return int(self.depth_m.shape[0])

    def visible_bodies(self) -> set[int]:
        """Body ids with at least one pixel in the frame."""
        return {int(b) for b in np.unique(self.segmentation) if b >= 0}


def depth_buffer_to_m(buffer: np.ndarray, near_m: float, far_m: float) -> np.ndarray:
    """pybullet's nonlinear depth buffer (0 at ``near_m``, 1 at ``far_m``) -> z-depth in metres.

    Values at (or beyond) 1, where nothing was hit, become ``inf``.
    """
    d = np.asarray(buffer, dtype=float)
    z = far_m * near_m / (far_m - (far_m - near_m) * d)
    return np.where(d >= 1.0, np.inf, z)


def render(world: World, camera: RGBDCamera | None = None, links: bool = False) -> RGBDFrame:
    """Capture colour, depth and segmentation of ``world`` with ``camera`` (default pose);
    ``links``: also which link of its body each pixel shows (``link_index``)."""
    cam = camera or RGBDCamera()
    view = cam.view_matrix()
    proj = cam.projection_matrix()
    w, h = cam.width_px, cam.height_px
    extra = {"flags": p.ER_SEGMENTATION_MASK_OBJECT_AND_LINKINDEX} if links else {}
    _, _, rgba, depth, seg = p.getCameraImage(
        w,
        h,
        view.T.ravel().tolist(),
        proj.T.ravel().tolist(),
        renderer=p.ER_TINY_RENDERER,
        physicsClientId=world.client,
        **extra,
    )
    rgb = np.reshape(np.asarray(rgba, dtype=np.uint8), (h, w, 4))[:, :, :3].copy()
    depth_m = depth_buffer_to_m(
        np.reshape(np.asarray(depth, dtype=float), (h, w)), cam.near_m, cam.far_m
    )
    segmentation = np.reshape(np.asarray(seg, dtype=np.int32), (h, w))
    link_index = None
    if links:  # pybullet packs (link + 1) above the body's id, in the top byte
        hit = segmentation >= 0
        link_index = np.where(hit, (segmentation >> 24) - 1, -1).astype(np.int32)
        segmentation = np.where(hit, segmentation & 0xFFFFFF, -1).astype(np.int32)
    # TinyRenderer clears the buffer to just under 1 (reads ~far): mark "nothing hit" by the mask
    depth_m[segmentation < 0] = np.inf
    return RGBDFrame(rgb, depth_m, segmentation, view, proj, cam.intrinsics, cam, link_index)


def pixel_to_world(frame: RGBDFrame, u: int, v: int) -> tuple[float, float, float]:
    """The world point seen at pixel ``(u, v)`` (column, row), from the depth at that pixel.

    Raises ``ValueError`` if the pixel is outside the image or sees nothing (infinite depth).
    """
    u, v = int(u), int(v)
    if not (0 <= u < frame.width_px and 0 <= v < frame.height_px):
        raise ValueError(
            f"pixel ({u}, {v}) is outside the {frame.width_px}x{frame.height_px} image"
        )
    if not np.isfinite(frame.depth_m[v, u]):
        raise ValueError(f"pixel ({u}, {v}) sees nothing (no depth)")
    point = unproject(frame.depth_m, frame.intrinsics, frame.world_from_camera, [u], [v])[0]
    return (float(point[0]), float(point[1]), float(point[2]))


def world_to_pixel(frame: RGBDFrame, point_m) -> tuple[float, float, float]:
    """Project a world point: ``(u, v, depth_m)`` with sub-pixel ``u, v`` (pixel centres at
    integers) and its z-depth; ``depth_m <= 0`` means behind the camera."""
    cam = np.linalg.inv(frame.world_from_camera) @ np.append(np.asarray(point_m, float), 1.0)
    z = cam[2]
    uvw = frame.intrinsics @ cam[:3]
    return (float(uvw[0] / z), float(uvw[1] / z), float(z))


def point_cloud(frame: RGBDFrame, mask: np.ndarray | None = None) -> np.ndarray:
    """(N, 3) world points of the pixels in boolean ``mask`` (H, W) with a finite depth
    (every such pixel when ``mask`` is None), in row-major pixel order."""
    valid = np.isfinite(frame.depth_m)
    if mask is not None:
        mask = np.asarray(mask, dtype=bool)
        if mask.shape != valid.shape:
            raise ValueError(f"mask shape {mask.shape} differs from the image {valid.shape}")
        valid &= mask
    v, u = np.nonzero(valid)
    return unproject(frame.depth_m, frame.intrinsics, frame.world_from_camera, u, v)
