"""Visual locating from one RGB-D frame: position, size and shape class of an object.

Paper: "The Action Model Library and Basic Robotic Primitives" (SPEC section 8). The paper's
robot asks a VLM (Qwen-VL) for the object's pixel in the RGB image, reads the depth there for
its position in the robot base frame, and "roughly calculates" length, width and height from the
point cloud to class the shape as lump-shaped, cup-shaped or flat.

**Stand-in for the VLM.** There is no VLM here: the renderer's segmentation mask says which
pixels belong to which body, so "the VLM found the object" becomes "the caller names the body id"
(or a pixel on it, which is what a VLM would return; its body is read from the mask). Everything
after that is what the paper describes, on the object's visible points only:

* centre x, y: the centre of the minimum-area rectangle around the points' horizontal footprint;
* height: the top of the points above the table (only the top and the sides facing the camera
  are visible, so the bottom is never seen); the reported centre z is half that height;
* length >= width: the sides of that rectangle, padded by half a pixel's footprint (the points
  are pixel samples: the far edges lie on average that far inside the silhouette, while the near
  edges are drawn exactly by the visible side walls);
* shape class: the rule of :func:`classify_extents` on the measured extents (the same rule on the
  true extents is :func:`true_shape_class`, for tests).
  That rule also asks whether the object *stands* (not a sphere, not a lying cylinder); from the
  points this is "has a flat top": the points within a thin band below the top must span most of
  the footprint (a box or standing cylinder: all of it; a sphere's or a lying cylinder's rounded
  top: about 60 % across).

Limitations: the points are the visible surface, so a round object's footprint is short along
the viewing direction (a sphere's back cap is hidden: the footprint is ``r (1 + sin e)`` long
for a camera ``e`` above the horizontal, about 7 % short at 61 degrees, and its centre shifts
towards the camera by ``r (1 - sin e) / 2``, about 2 mm for a tennis ball); the renderer's own
meshes add their error (TinyRenderer draws a sphere as a coarse polyhedron whose faces lie up to
2 mm inside it, and a cylinder about 1 mm taller and wider than its collision shape), so a
tennis ball measures ~61 x 60 x 67 mm for 67 mm and sits ~4 mm off; objects occluded by
others are measured on their visible part only; only the rectangle around the footprint is
measured, so hollow or concave shapes look solid; the table height is given (default z = 0), not
estimated, unless :func:`estimate_table_z` is used.

Pure numpy (no pybullet): :mod:`hinst.sim.rgbd` renders the frames and reuses the geometry here.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = [
    "LocateError",
    "ShapeRule",
    "Located",
    "DepthImage",
    "locate_object",
    "classify_extents",
    "unproject",
    "world_to_base",
    "min_area_rectangle",
    "estimate_table_z",
    "top_centre",
    "DepthNoise",
    "add_depth_noise",
    "true_shape_class",
]


class LocateError(LookupError):
    """The object cannot be located in the frame; the message names it and says why.

    Attributes: ``target`` (the body id or pixel asked for) and ``reason``.
    """

    def __init__(self, target: object, reason: str) -> None:
        self.target = target
        self.reason = reason
        super().__init__(f"cannot locate {target}: {reason}")

    def __reduce__(self):
        # rebuilt from its parts, so a worker process can send it back whole
        return type(self), (self.target, self.reason)


@dataclass(frozen=True)
class ShapeRule:
    """Thresholds of the shape classes; the first three equal :class:`hinst.grasp.GraspConfig`'s
    (``cup_min_height_m``, ``cup_aspect``, ``flat_aspect``; checked by the tests)."""

    cup_min_height_m: float = 0.07  # standing, this tall and height >= cup_aspect x width: cup
    cup_aspect: float = 0.8
    flat_aspect: float = 0.3  # height below this fraction of the narrow width: flat
    top_band_fraction: float = 0.1  # flat-top test: points within this fraction of the height...
    top_band_min_m: float = 0.004  # ...(at least this far) below the top
    flat_top_ratio: float = 0.8  # ...span at least this fraction of the footprint both ways
    # the footprint is round if its convex hull fills less of its bounding rectangle than this:
    # a disc fills pi/4 = 0.785 of it, a rectangle all of it; 0.9 lies between the two
    round_fill_max: float = 0.9


@dataclass(frozen=True)
class Located:
    """Where an object is and what it is like, as measured from one frame."""

    body_id: int
    position_world_m: tuple[float, float, float]  # footprint centre; z = half the height
    pixel: tuple[int, int]  # (u, v): the pixel asked for, or the mask pixel nearest its centroid
    extents_m: tuple[float, float, float]  # (length, width, height), length >= width
    shape_class: str  # cup | flat | lump
    n_points: int
    yaw_rad: float  # direction of the length axis in the world, in (-pi/2, pi/2]
    top_z_m: float
    flat_top: bool  # the "standing" of the shape rule, as seen
    # the footprint as seen from above is round (a standing cylinder: its hull fills about pi/4
    # of its bounding rectangle) rather than rectangular (see ShapeRule.round_fill_max)
    round_footprint: bool = False
    position_base_m: tuple[float, float, float] | None = None  # if a base pose was given


@dataclass(frozen=True, eq=False)
class DepthImage:
    """The arrays locating needs (an :class:`hinst.sim.rgbd.RGBDFrame` has the same names)."""

    depth_m: np.ndarray  # (H, W) z-depth along the optical axis, inf = nothing hit
    segmentation: np.ndarray  # (H, W) body ids, -1 = background
    intrinsics: np.ndarray  # OpenCV 3x3 K
    world_from_camera: np.ndarray  # 4x4: OpenCV camera coordinates -> world
    link_index: np.ndarray | None = None  # (H, W) each pixel's link (-1 = base), if rendered


def _as_depth_image(frame_or_arrays: object) -> DepthImage:
    names = ("depth_m", "segmentation", "intrinsics", "world_from_camera")
    if isinstance(frame_or_arrays, DepthImage):
        return frame_or_arrays
    links = None
    if all(hasattr(frame_or_arrays, n) for n in names):
        values = [getattr(frame_or_arrays, n) for n in names]
        links = getattr(frame_or_arrays, "link_index", None)
    elif isinstance(frame_or_arrays, Mapping):
        missing = [n for n in names if n not in frame_or_arrays]
        if missing:
            raise TypeError(f"frame arrays lack {missing}")
        values = [frame_or_arrays[n] for n in names]
        links = frame_or_arrays.get("link_index")
    elif isinstance(frame_or_arrays, Sequence) and len(frame_or_arrays) == 4:
        values = list(frame_or_arrays)
    else:
        raise TypeError(
            "expected an RGBDFrame, a DepthImage, a mapping or a tuple of "
            "(depth_m, segmentation, intrinsics, world_from_camera)"
        )
    depth, seg, k, t = (np.asarray(x) for x in values)
    if depth.ndim != 2 or seg.shape != depth.shape:
        raise ValueError(f"depth {depth.shape} and segmentation {seg.shape} must be equal (H, W)")
    if k.shape != (3, 3) or t.shape != (4, 4):
        raise ValueError(
            f"intrinsics must be 3x3 and world_from_camera 4x4, got {k.shape}, {t.shape}"
        )
    if links is not None and np.shape(links) != depth.shape:
        raise ValueError(f"link_index {np.shape(links)} must be the depth's shape {depth.shape}")
    return DepthImage(depth.astype(float), seg, k.astype(float), t.astype(float), links)


# ------------------------------------------------------------------------------------ geometry
def unproject(
    depth_m: np.ndarray,
    intrinsics: np.ndarray,
    world_from_camera: np.ndarray,
    u: Sequence[int] | np.ndarray,
    v: Sequence[int] | np.ndarray,
) -> np.ndarray:
    """(N, 3) world points seen at pixels ``(u[i], v[i])`` with the z-depth stored there."""
    u = np.asarray(u, dtype=int)
    v = np.asarray(v, dtype=int)
    z = np.asarray(depth_m, dtype=float)[v, u]
    k = np.asarray(intrinsics, dtype=float)
    x = (u - k[0, 2]) / k[0, 0] * z
    y = (v - k[1, 2]) / k[1, 1] * z
    t = np.asarray(world_from_camera, dtype=float)
    cam = np.stack([x, y, z], axis=1)
    return cam @ t[:3, :3].T + t[:3, 3]


def world_to_base(points_m: np.ndarray | Sequence[float], base_pose: tuple) -> np.ndarray:
    """World points (3,) or (N, 3) in the robot base frame.

    ``base_pose`` = (position, yaw_rad): the base origin in the world ((x, y) or (x, y, z)) and
    its heading about world z; base x points forward along the heading, z up.
    """
    position, yaw = base_pose
    origin = np.zeros(3)
    pos = np.asarray(position, dtype=float)
    origin[: pos.size] = pos
    c, s = math.cos(yaw), math.sin(yaw)
    world_from_base = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    pts = np.asarray(points_m, dtype=float)
    return (pts - origin) @ world_from_base  # = R^T (p - o), row by row


_HULL_DIRECTIONS = 128


def _convex_hull(xy: np.ndarray) -> np.ndarray:
    """Vertices (counter-clockwise) of the convex hull of (N, 2) points (monotone chain)."""
    pts = np.unique(np.round(xy, 9), axis=0)  # sorted by x, then y
    if len(pts) < 3:
        return pts

    def chain(points: np.ndarray) -> list[np.ndarray]:
        out: list[np.ndarray] = []
        for q in points:
            while len(out) >= 2:
                a, b = out[-2], out[-1]
                if (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]) > 0:
                    break
                out.pop()
            out.append(q)
        return out

    lower = chain(pts)
    upper = chain(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def polygon_area(vertices: np.ndarray) -> float:
    """Area of a simple polygon given by its (N, 2) vertices in order (shoelace formula)."""
    if len(vertices) < 3:
        return 0.0
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def footprint_hull(xy: np.ndarray) -> np.ndarray:
    """Convex hull (counter-clockwise vertices) of (N, 2) points, from the points extreme along
    128 directions (fast; a polygon's vertices are all kept, a circle loses < 0.03 % of its
    radius). The hull of its own output is itself."""
    xy = np.asarray(xy, dtype=float)
    if len(xy) > _HULL_DIRECTIONS:
        t = np.linspace(0.0, 2 * math.pi, _HULL_DIRECTIONS, endpoint=False)
        extreme = np.argmax(xy @ np.stack([np.cos(t), np.sin(t)]), axis=0)
        xy = xy[np.unique(extreme)]
    return _convex_hull(xy)


def min_area_rectangle(xy: np.ndarray) -> tuple[np.ndarray, tuple[float, float], float]:
    """Minimum-area rectangle around (N, 2) points: centre, (length, width), yaw of the length.

    The rectangle has a side on a convex-hull edge (rotating calipers); ``yaw`` lies in
    (-pi/2, pi/2].
    """
    hull = footprint_hull(xy)
    if len(hull) < 3:
        d = hull[-1] - hull[0]
        yaw = math.atan2(d[1], d[0]) if np.linalg.norm(d) > 0 else 0.0
        angles = np.array([yaw])
    else:
        edges = np.roll(hull, -1, axis=0) - hull
        angles = np.arctan2(edges[:, 1], edges[:, 0]) % (math.pi / 2)
    c, s = np.cos(angles), np.sin(angles)
    # coordinates of every hull point along each candidate's axes: (M, H)
    a = np.outer(c, hull[:, 0]) + np.outer(s, hull[:, 1])
    b = np.outer(-s, hull[:, 0]) + np.outer(c, hull[:, 1])
    span_a = a.max(axis=1) - a.min(axis=1)
    span_b = b.max(axis=1) - b.min(axis=1)
    i = int(np.argmin(span_a * span_b))
    ca, cb = (a[i].max() + a[i].min()) / 2, (b[i].max() + b[i].min()) / 2
    centre = np.array([c[i] * ca - s[i] * cb, s[i] * ca + c[i] * cb])
    yaw = float(angles[i])
    length, width = float(span_a[i]), float(span_b[i])
    if width > length:
        length, width, yaw = width, length, yaw + math.pi / 2
    yaw = (yaw + math.pi / 2) % math.pi - math.pi / 2  # [-pi/2, pi/2)
    if yaw <= -math.pi / 2 + 1e-12:
        yaw += math.pi
    return centre, (length, width), yaw


def _spans_along(xy: np.ndarray, yaw: float) -> tuple[float, float]:
    c, s = math.cos(yaw), math.sin(yaw)
    a = xy[:, 0] * c + xy[:, 1] * s
    b = -xy[:, 0] * s + xy[:, 1] * c
    return float(np.ptp(a)), float(np.ptp(b))


def classify_extents(
    length_m: float, width_m: float, height_m: float, standing: bool, rule: ShapeRule | None = None
) -> str:
    """The shape class (cup, flat or lump) from extents and 'standing'."""
    r = rule or ShapeRule()
    narrow = min(length_m, width_m)
    if standing and height_m >= r.cup_min_height_m and height_m >= r.cup_aspect * narrow:
        return "cup"
    if height_m < r.flat_aspect * narrow:
        return "flat"
    return "lump"


def true_shape_class(spec, rule: ShapeRule | None = None) -> str:
    """The class the rule gives on an object's true extents (what a perfect camera reports);
    ``spec`` is a :class:`hinst.objects.ObjectSpec`. For tests and the judge, never a planner."""
    ex, ey, ez = spec.extents_m
    standing = spec.shape != "sphere" and not spec.lying
    return classify_extents(max(ex, ey), min(ex, ey), ez, standing, rule)


@dataclass(frozen=True)
class DepthNoise:
    """The RGB-D camera's errors (metres). A stereo camera's depth error grows with the square of
    the distance: per pixel ``sigma_at_1m_m * z^2`` (the ZED 2i's maker states depth accuracy
    "< 1 % up to 3 m"; 0.2 % at 1 m per pixel here); and each capture is off by a small offset of
    the camera's calibration, ``bias_m`` (per world axis, x and y)."""

    sigma_at_1m_m: float = 0.002
    bias_m: float = 0.002


def add_depth_noise(
    frame_or_arrays: object, noise: DepthNoise, rng: np.random.Generator
) -> DepthImage:
    """A copy of the frame's depth with the camera's errors (seeded by ``rng``)."""
    img = _as_depth_image(frame_or_arrays)
    depth = img.depth_m.copy()
    finite = np.isfinite(depth)
    z = depth[finite]
    depth[finite] = z + rng.standard_normal(z.shape) * noise.sigma_at_1m_m * z * z
    bias = rng.normal(0.0, noise.bias_m, 2)
    t = img.world_from_camera.copy()
    t[0, 3] += bias[0]
    t[1, 3] += bias[1]
    return DepthImage(depth, img.segmentation, img.intrinsics, t, img.link_index)


def estimate_table_z(frame_or_arrays: object, table_body_id: int) -> float:
    """Median height of the table's visible points (its top, as the camera sees it)."""
    img = _as_depth_image(frame_or_arrays)
    v, u = np.nonzero((img.segmentation == table_body_id) & np.isfinite(img.depth_m))
    if len(u) == 0:
        raise LocateError(f"table body {table_body_id}", "no table pixel is visible")
    pts = unproject(img.depth_m, img.intrinsics, img.world_from_camera, u, v)
    return float(np.median(pts[:, 2]))


def top_centre(frame_or_arrays: object, body_id: int, band_m: float = 0.004) -> np.ndarray:
    """Mean (x, y, z) of ``body_id``'s visible points within ``band_m`` of its highest one:
    where the top of an object is when its footprint is not centred under it (the hinge block
    of open tongs)."""
    img = _as_depth_image(frame_or_arrays)
    v, u = np.nonzero((img.segmentation == body_id) & np.isfinite(img.depth_m))
    if len(u) == 0:
        raise LocateError(f"body {body_id}", "it is not visible in the frame")
    pts = unproject(img.depth_m, img.intrinsics, img.world_from_camera, u, v)
    return pts[pts[:, 2] > pts[:, 2].max() - band_m].mean(axis=0)


def link_centroid(frame_or_arrays: object, body_id: int, link_index: int) -> np.ndarray:
    """Mean world point of the visible pixels of one link of ``body_id`` (a part of a tool,
    such as a pad of the tongs). The frame must carry ``link_index`` (rendered with links)."""
    img = _as_depth_image(frame_or_arrays)
    if img.link_index is None:
        raise ValueError("the frame has no link_index: render it with links=True")
    mask = (img.segmentation == body_id) & (img.link_index == link_index)
    v, u = np.nonzero(mask & np.isfinite(img.depth_m))
    if len(u) == 0:
        raise LocateError(f"link {link_index} of body {body_id}", "it is not visible in the frame")
    return unproject(img.depth_m, img.intrinsics, img.world_from_camera, u, v).mean(axis=0)


# ------------------------------------------------------------------------------------ locating
def locate_object(
    frame_or_arrays: object,
    body_id_or_pixel: int | tuple[int, int],
    *,
    name: str | None = None,
    table_z_m: float = 0.0,
    base_pose: tuple | None = None,
    min_points: int = 20,
    rule: ShapeRule | None = None,
    top_quantile: float = 1.0,
) -> Located:
    """Locate one object in a frame from its segmentation mask (the VLM stand-in).

    ``body_id_or_pixel``: the body id, or a pixel ``(u, v)`` on the object (what a VLM returns;
    the body is the one the mask shows there). ``name`` only labels error messages.
    ``base_pose`` = (position, yaw_rad) adds ``position_base_m``. ``top_quantile`` below 1 takes
    the object's top as that quantile of its points' heights (robust to depth noise). Raises
    :class:`LocateError`
    if the object shows fewer than ``min_points`` pixels (hidden, off-screen, or the pixel is on
    the background).
    """
    r = rule or ShapeRule()
    img = _as_depth_image(frame_or_arrays)
    h, w = img.depth_m.shape
    pixel: tuple[int, int] | None = None
    if isinstance(body_id_or_pixel, int | np.integer):
        body = int(body_id_or_pixel)
        label = f"{name!r} (body {body})" if name else f"body {body}"
    else:
        pu, pv = (int(x) for x in body_id_or_pixel)
        where = f"pixel ({pu}, {pv})" + (f" for {name!r}" if name else "")
        if not (0 <= pu < w and 0 <= pv < h):
            raise LocateError(where, f"outside the {w}x{h} image")
        body = int(img.segmentation[pv, pu])
        if body < 0:
            raise LocateError(where, "the pixel shows the background, not an object")
        pixel = (pu, pv)
        label = f"{name!r} (body {body} at {where})" if name else f"body {body} at {where}"
    mask = (img.segmentation == body) & np.isfinite(img.depth_m)
    v, u = np.nonzero(mask)
    if len(u) < min_points:
        why = "it is not visible in the frame (hidden or out of view)"
        if len(u):
            why = f"only {len(u)} pixels are visible (< {min_points}): hidden or out of view"
        raise LocateError(label, why)
    if pixel is None:
        cu, cv = u.mean(), v.mean()
        k = int(np.argmin((u - cu) ** 2 + (v - cv) ** 2))
        pixel = (int(u[k]), int(v[k]))

    pts = unproject(img.depth_m, img.intrinsics, img.world_from_camera, u, v)
    # the top: the highest point, or (a noisy camera) a high quantile of the heights
    top = float(pts[:, 2].max() if top_quantile >= 1.0 else np.quantile(pts[:, 2], top_quantile))
    height = top - table_z_m
    if height <= 0:
        raise LocateError(label, f"its top (z = {top:.3f} m) is not above the table")
    xy = pts[:, :2]
    hull = footprint_hull(xy)  # once: the rectangle and the fill are both read off it
    centre, (length, width), yaw = min_area_rectangle(hull)
    fill = polygon_area(hull) / max(length * width, 1e-12)
    # the points are pixel samples: the footprint's end facing the camera (and one lateral end)
    # is drawn exactly by the visible side walls, the far ends lie within a pixel inside the
    # silhouette, half a pixel's footprint on average: pad by that
    pad = 0.5 * float(np.median(img.depth_m[v, u])) / float(img.intrinsics[1, 1])
    length, width = length + pad, width + pad

    band = max(r.top_band_fraction * height, r.top_band_min_m)
    top_xy = xy[pts[:, 2] >= top - band]
    top_len, top_wid = _spans_along(top_xy, yaw)
    flat_top = (top_len + pad >= r.flat_top_ratio * length) and (
        top_wid + pad >= r.flat_top_ratio * width
    )
    shape = classify_extents(length, width, height, flat_top, r)
    position = (float(centre[0]), float(centre[1]), table_z_m + height / 2)
    in_base = None
    if base_pose is not None:
        in_base = tuple(float(x) for x in world_to_base(np.array(position), base_pose))
    return Located(
        body_id=body,
        position_world_m=position,
        pixel=pixel,
        extents_m=(length, width, height),
        shape_class=shape,
        n_points=len(u),
        yaw_rad=yaw,
        top_z_m=top,
        flat_top=flat_top,
        round_footprint=bool(fill < r.round_fill_max),
        position_base_m=in_base,
    )
