"""What the robot senses of the tongs: where their hinge is on the holder, and where the pads
of the tongs it holds are (for the tongs episode, :mod:`hinst.experiments.tongs`, and the room
that runs its steps).

The tongs' make (:class:`hinst.sim.tools.TongsConfig`) is known to the robot; where they hang
and how they sit in its hand are not, so they are sensed:

* pad "b": arm "b" lies along the index, middle and ring fingertips (their places from the
  hand's pose and joint readings, through the hand's kinematics), which gives that arm's angle
  and, with the tongs' make, its pad (:func:`pad_from_fingertips`);
* the hinge, before the tongs are taken (in the room): the centre of their topmost points
  (their open arms' footprint is not centred under it), less the hinge block the tongs are
  made with (:func:`hinge_seen`);
* pad "a", on the thumb's arm: the centroid of its visible points in an RGB-D frame rendered
  with links, moved half the pad's thickness towards pad "b". One thumb contact fixes that arm's
  angle poorly (1 mm at the thumb is 4 mm at the pad), and the camera, looking along the tongs'
  closing axis, often sees pad "b" hidden behind arm "a".
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from hinst.hand_model import TIP_RADIUS_M
from hinst.perception import link_centroid, top_centre

if TYPE_CHECKING:
    from hinst.sim.tools import TongsConfig


def closing_axis(thumb_m: np.ndarray, finger_m: np.ndarray) -> np.ndarray:
    """The tongs' closing axis (horizontal, from the thumb's arm "a" to arm "b")."""
    u = np.asarray(finger_m, float) - np.asarray(thumb_m, float)
    u[2] = 0.0
    return u / np.linalg.norm(u)


def pad_from_fingertips(
    thumb_m: np.ndarray, row_m: np.ndarray, tongs: TongsConfig, below_hinge_m: float
) -> np.ndarray:
    """The centre of pad "b"'s inner face (world) from the fingertip centres that hold arm
    "b" (``row_m``: index, middle, ring) and the thumb's on arm "a".

    The tips touch the arm's outer face, one tip radius outside it. On tongs hanging from
    their hinge, that face runs ``w cos h + d sin h`` from the hinge's vertical plane at
    depth ``d`` below it (``w``: the hinge gap plus the arm's thickness; ``h``: the arm's
    angle from the vertical; :meth:`TongsConfig.outer_width_m`), so a line through the three
    tips gives ``h`` (its slope is ``sin h``) and the hinge's plane; the hinge is
    ``below_hinge_m`` above the thumb and the middle finger, where the grasp put them. The pad
    sits on the arm as the tongs are made (:meth:`TongsConfig.pad_face_local_m`)."""
    row = np.asarray(row_m, float)
    thumb = np.asarray(thumb_m, float)
    u = closing_axis(thumb, row[1])
    hinge_z = 0.5 * (thumb[2] + row[1][2]) + below_hinge_m
    depth = hinge_z - row[:, 2]
    face = row @ u - TIP_RADIUS_M
    slope, at_hinge = np.polyfit(depth, face, 1)
    h = math.asin(float(np.clip(slope, -1.0, 1.0)))
    plane = at_hinge - (tongs.hinge_gap_m + tongs.arm_thickness_m) * math.cos(h)
    x, z = tongs.pad_face_local_m()
    across = -(x * math.cos(h) + z * math.sin(h))  # the face's distance from the hinge's plane
    down = z * math.cos(h) - x * math.sin(h)
    centre = row.mean(axis=0)
    pad = centre - (centre @ u) * u + (plane + across) * u
    pad[2] = hinge_z + down
    return pad


def pads_sensed(
    tips_m: np.ndarray,
    frame: object,
    tongs_body: int,
    pad_links: tuple[int, int],
    tongs: TongsConfig,
    below_hinge_m: float,
) -> tuple[np.ndarray, np.ndarray]:
    """The centres of the pads' inner faces (world; arm "a", arm "b") from the four fingertip
    centres ``tips_m`` (index, middle, ring, thumb) and ``frame`` (with ``link_index``; the
    tongs are ``tongs_body``, their pads the links ``pad_links``)."""
    tips = np.asarray(tips_m, float)
    thumb, row = tips[3], tips[:3]
    pad_b = pad_from_fingertips(thumb, row, tongs, below_hinge_m)
    seen_a = link_centroid(frame, tongs_body, pad_links[0])
    pad_a = seen_a + 0.5 * tongs.pad_thickness_m * closing_axis(thumb, tips[1])
    return pad_a, pad_b


def hinge_seen(frame: object, tongs_body: int, top_z_m: float, tongs: TongsConfig) -> np.ndarray:
    """Where the hinge of hanging tongs is (world), from a frame: above the centre of their
    topmost points, ``top_z_m`` (their top as located) less the hinge block's half height and
    offset."""
    x, y, _ = top_centre(frame, tongs_body)
    return np.array([x, y, top_z_m - (tongs.hinge_offset_m + tongs.hinge_size_m[2] / 2)])
