"""Choosing a grasp from what the camera sees (pure numpy; no pybullet, no object spec).

The acquired "how to hold it" knowledge that the paper's robot gets from visual locating (paper
"The Action Model Library": length, width, height and the shape class of the point cloud, which
chooses how to pick: "flat -> push to the table edge first, then pick; cup -> grasp from the
side; lump -> grasp directly"). The planner's only input is a
:class:`hinst.perception.Located`, measured on a rendered RGB-D frame with the camera's noise;
nothing here reads the object's true size, shape or pose.

The grasp kinds, chosen by :func:`grasp_kind` (the documented rule):

* **pinch**: the precision pinch across the object's narrow horizontal extent, the fingers that
  reach it on one side and the opposed thumb on the other; cup-shaped objects from the side
  (palm vertical), lumps from above (palm down, below the equator of round things);
* **fingertip**: a pinch of the middle finger and the thumb alone, for small objects (narrower
  than ``small_width_m`` and shorter than the fingers' row), held below the equator when round,
  or as low as the 12 mm fingertips reach with their pads 0.5 mm over the table
  (``min_tip_height_m``; a grape's equator is 1.5 mm below that); a flat-topped one seen
  taller than 3.2 cm above its centre of mass, at ``wrap_grasp_height`` of its height but
  ``tip_below_top_m`` under its top at least (``fingertip_above_centre``; never lower than the
  pinch's own height): the object hangs from the two contacts instead of balancing on them;
* **wrap**: a power grasp for tall cup-shaped objects (bottles, cans) and large or bulky-looking
  lumps (wider than the pinch serves, or more than ``bulky_volume_m3`` of visible volume): the
  palm against the object and every finger closing round it, from the side for cup-shaped ones,
  from above for the rest (held at ``wrap_grasp_height`` of its height, above its centre of mass);
* **edge**: for flat objects, the paper's rule: the palm (fingers straight, out of the way) pushes
  the object to the table's edge until 4.5 cm of it overhangs, or 40 % of its length if it is
  short (so its centre of mass stays on the table), then the hand pinches the overhang from the
  side, the thumb below; a stick (a pen: :func:`is_a_stick`), which the palm would roll, is
  dragged there in a pinch from above and pinched beyond the edge at its middle height.

The hand is placed so that the pinch centre sits on the object's axis, or, where the thumb's
open tip would then lie inside the object's outline (it opens less far than the fingers), so
that the object's axis lies midway between the open tips (:func:`_centred_on_the_opening`).

After a failed attempt the retry may choose a firmer kind (``firmer``: a pinch becomes a wrap
if the whole row of fingers reaches the object, else it stays a pinch; an edge grasp pushes the
object as far over the edge as ``max_overhang_fraction`` allows), as well as a higher grip.

A grasp gives two finger postures from inverse kinematics of the hand model: ``q_open`` with
the fingertips outside the object by ``clearance_m`` and ``q_close``, the closed pinch (the
fingertips meeting on the squeeze axis), the same for every object of a kind. The grip controller
drives the joints towards ``q_close``; the object stops them, and the joint torque is then
``kp * (q_close - q)`` (up to the hand's torque limit): the same target angles for every object,
with the grip force set by ``kp`` (paper, "Control and Retry Strategy"). Letting go, the
fingers open back to ``q_open``, except a wrap round a round object's far half: its fingertips
open beyond the object's far side, ``q_release`` (opening back to the pre-shape, the thumb
behind the far half drew the object after it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from hinst.geometry import matrix_to_quaternion, pivoted
from hinst.hand_model import (
    POSTURE_JOINT,
    TIP_RADIUS_M,
    HandGeometry,
    finger_ik,
    forward_kinematics,
)
from hinst.perception import Located

GRASP_KINDS = ("pinch", "fingertip", "wrap", "edge")
PALM_FACE_X_M = 0.0111  # the palm's contact face in the hand frame (x = palm normal)
PALM_HALF_HEIGHT_M = 0.0565  # half the palm's width across the fingers' row (hand y)
PALM_CENTRE_Z_M = -0.0475  # the palm's centre along hand z (below the finger roots)


@dataclass(frozen=True)
class GraspConfig:
    """Geometry of the grasps (metres) and the rule that chooses them."""

    tip_depth_m: float = 0.08  # pinch: fingertip centres this far in front of the palm frame
    clearance_m: float = 0.022  # pre-shape: fingertips this far outside the surface
    closed_span_m: float = 2 * TIP_RADIUS_M  # close target: fingertip centres this far apart
    # the edge pinch across a thin thing's thickness: its close target at least this far past
    # the perceived touch (see _edge_close_span_m); 0: the pads touching, as for every pinch
    edge_min_squeeze_m: float = 2 * TIP_RADIUS_M
    finger_spread_m: float = 0.035  # index/ring tips at +-spread along the fingers' row
    # a retry's pinch from above of a thing shorter than the row (see choose_grasp): the index
    # and ring tips brought in to this far either side of the middle one, the pads side by side
    narrow_spread_m: float = 2 * TIP_RADIUS_M
    palm_clearance_m: float = 0.03  # palm underside above the object top (knuckles dip below it)
    # fingertip centre above the table: the pads pass 0.5 mm over it, so a small round object
    # is held as near its equator as the 12 mm tips allow (a grape's centre is 11 mm up)
    min_tip_height_m: float = TIP_RADIUS_M + 0.0005
    # side grasp, and the fingertip pinch raised above the centre of mass: fingertip centre at
    # least this far below the top
    tip_below_top_m: float = 0.016
    round_grasp_height: float = 0.75  # round objects: contact at this fraction of the radius
    # a wrap from above of a flat-topped lump: contact at this fraction of its height, above its
    # centre of mass (the pinch: at half), so the held object hangs below its contacts (stable)
    # instead of balancing on them, and the palm comes down close over its top
    wrap_grasp_height: float = 0.75
    # a fingertip pinch (two contacts) from above of a flat-topped lump: raised to
    # wrap_grasp_height of its height too, but at least tip_below_top_m under its top, so only
    # lumps taller than 2 x tip_below_top_m move (see _lump_contact_height); False: at half
    # its height, as the pinch
    fingertip_above_centre: bool = True
    approach_height_m: float = 0.10  # start of the approach this far from the grasp pose
    side_min_contact_m: float = 0.064  # side grasp: the palm (11.3 cm tall) clears the table
    hook_above_contact_m: float = 0.025  # use the hooked pre-shape if the top is this far above
    max_open_span_m: float = 0.15  # widest fingertip-centre span the hand opens to (IK reach)
    # an option, off by default (see hold_posture_at_touch): the close target keeps the stiffly
    # held posture joints where they are at the touch, so that only the grip gain squeezes
    posture_at_touch: bool = False
    # the same for a box pinched from above (flat-topped as seen), the rule's default (see
    # _thumb_held_at_touch); False: every pinch closes with the thumb's full push
    box_thumb_at_touch: bool = True
    # the rule (see grasp_kind)
    small_width_m: float = 0.035  # narrower than this: a fingertip pinch
    pinch_max_width_m: float = 0.085  # wider than this across: a wrap
    bulky_volume_m3: float = 4.0e-4  # a lump with more visible volume (400 cm3): a wrap
    # a wrap from the side whose closed fingertips would stop further than this short of their
    # targets on the object's far half (the inverse kinematics' worst miss) cannot close round
    # it: a thing as thin as a lip balm (15 mm) lies closer to the palm than the bent fingers
    # reach; half a pad. (From above, the fingers meet a wrapped lump's sides far out from the
    # palm, before their targets inside it: no such test.)
    wrap_max_reach_miss_m: float = 0.5 * TIP_RADIUS_M
    tall_aspect: float = 1.5  # a cup-shaped object this many times taller than wide: a wrap
    wrap_gap_m: float = 0.004  # wrap: the object's near side this far from the palm face
    # a pinch from the side (a cup) holds the object with its near side a wrap's gap from the
    # palm face, not at the fingertips' full depth (see _grasp_of_kind); False: at tip_depth_m
    side_pinch_at_palm: bool = True
    # a wrap from the side of a round footprint (a bottle, a can) closes its fingertips on the
    # object's far half, this fraction of its radius beyond its axis, so that the contact normals
    # lean towards the palm: the fingers pull it into the palm (a power grasp) instead of
    # pinching it across its axis (a box's flat side would give no such pull)
    wrap_far_side: float = 0.5
    # the robot's table, square (its edges at x, y = +-table_half_m, its top at z = 0); the edge
    # grasp pushes towards its +x edge
    table_half_m: float = 0.45
    edge_overhang_m: float = 0.045  # push until this much of the object hangs over the edge
    push_gap_m: float = 0.01  # the push starts with the palm this far behind the object
    push_clearance_m: float = 0.003  # the palm's lower edge this far above the table
    push_extra_m: float = 0.01  # push this much further than the overhang needs (it slides back)
    max_overhang_fraction: float = 0.4  # never push more of its length than this over the edge
    # a stick (see is_a_stick) is taken at the table's edge (off: pinched where it lies, as
    # before the rule; benchmarks/stick_drag.py); it is dragged there in a pinch from above,
    # turned in ``drag_turn_s`` until its axis is within ``stick_aligned_rad`` of the edge's normal
    stick_edge: bool = True
    stick_aligned_rad: float = math.radians(10.0)
    drag_turn_s: float = 1.0

    @property
    def max_straddle_m(self) -> float:
        """The widest object the open fingertips straddle: ``max_open_span_m`` less the two
        pads (the planner's edge rule and the judge's reach rule, :mod:`hinst.reach`)."""
        return self.max_open_span_m - 2 * TIP_RADIUS_M


@dataclass(frozen=True)
class Grasp:
    yaw_rad: float  # squeeze axis direction in the world (hand z)
    palm_position_m: tuple[float, float, float]
    palm_orientation_xyzw: tuple[float, float, float, float]
    q_open: tuple[float, ...]
    q_close: tuple[float, ...]
    contact_height_m: float
    width_m: float  # object width along the squeeze axis at the contact height
    reach_error_m: float  # worst IK miss of the close posture (0 = every tip reachable)
    shape_class: str = "lump"  # lump | cup | flat: what the camera classed it as
    fingers_used: tuple[bool, bool, bool, bool] = (True, True, True, True)
    approach_direction: tuple[float, float, float] = (0.0, 0.0, 1.0)  # away from the object
    kind: str = "pinch"  # one of GRASP_KINDS
    perceived_extents_m: tuple[float, float, float] = (0.0, 0.0, 0.0)  # length, width, height
    side: bool = False  # palm vertical (from the side) rather than palm down
    push_to_m: tuple[float, float] | None = None  # edge grasp: the palm's goal of the push or drag
    # the fingers' open end as the hand lets go (None: ``q_open``); see ``choose_grasp``
    q_release: tuple[float, ...] | None = None
    # edge grasp: the object's far edge (perceived) where it rests on the table, which the hand
    # tips it up about (None: not an edge grasp's pinch)
    pivot_m: tuple[float, float, float] | None = None
    hang_m: float = 0.0  # how far the object reaches beyond the pinch (perceived)
    # a stick's drag to the table's edge (see _stick_edge_grasp): the pinch from above turns by
    # this angle about the vertical through this point (the pinch centre), then the palm moves
    # to ``push_to_m``; None: not a drag
    drag: tuple[tuple[float, float, float], float] | None = None
    # the close holds the thumb's posture joints where they are at the touch (see
    # hold_posture_at_touch); False: they push on to the closed posture
    thumb_at_touch: bool = False

    def palm_backed_off(self, distance_m: float) -> np.ndarray:
        """The palm ``distance_m`` back along the approach direction (start of the approach)."""
        return np.array(self.palm_position_m) + distance_m * np.array(self.approach_direction)

    def to_json(self) -> dict:
        """What ``hinst pickup --json`` reports of the grasp."""
        return {
            "type": self.kind,
            "shape_class": self.shape_class,
            "perceived_extents_m": [round(float(v), 4) for v in self.perceived_extents_m],
            "from_side": self.side,
            "thumb_held_at_touch": self.thumb_at_touch,
            "fingers_used": [
                n
                for n, used in zip(
                    ("index", "middle", "ring", "thumb"), self.fingers_used, strict=True
                )
                if used
            ],
        }


def hand_orientation(
    yaw_rad: float, side: bool = False
) -> tuple[np.ndarray, tuple[float, float, float, float]]:
    """Rotation (hand -> world) with the fingers' squeeze axis (hand z) at ``yaw_rad``: palm
    down, or (``side``) palm facing horizontally, perpendicular to the squeeze axis."""
    z_h = np.array([math.cos(yaw_rad), math.sin(yaw_rad), 0.0])  # finger direction
    if side:
        x_h = np.array([-math.sin(yaw_rad), math.cos(yaw_rad), 0.0])  # palm faces the object
    else:
        x_h = np.array([0.0, 0.0, -1.0])  # palm normal points down
    y_h = np.cross(z_h, x_h)
    R = np.column_stack([x_h, y_h, z_h])
    return R, matrix_to_quaternion(R)


def _z_mid(tip_span_m: float) -> float:
    # where along the hand's z the pinch is centred: wide pinches sit further out (reach study)
    return 0.01 + 0.5 * min(max(tip_span_m - 0.12, 0.0), 0.06)


# postures that seed the IK (and pull its redundant freedom): closing, fingers half flexed and the
# thumb opposed; open, hooked fingers (proximal phalanx high, distal ones bent) that keep the
# whole finger clear of the object's top while the hand descends
_SEED_FINGER = np.array([0.0, 0.9, 0.6, 0.5])
_SEED_THUMB = np.array([1.3, 0.5, 0.5, 0.5])
_SEED_FINGER_OPEN = np.array([0.0, 0.3, 1.0, 0.9])
_SEED_THUMB_OPEN = np.array([1.3, 0.3, 0.3, 0.5])
# the push to the table's edge: fingers straight and the thumb turned in against the palm's side,
# so that only the palm's face meets the object (curled fingertips in front of the palm would
# land on a thin object's top and pin it to the table)
PUSH_POSTURE = (0.0, 0.0, 0.0, 0.0) * 3 + (0.26, 0.0, 0.0, 0.0)


@lru_cache(maxsize=512)
def _posture(
    tip_span_mm: int, depth_mm: int, spread_mm: int, opening: bool
) -> tuple[tuple[float, ...], float]:
    """IK for a pinch with fingertip centres ``tip_span`` apart (cached to the millimetre)."""
    g = HandGeometry()
    span, depth, spread = tip_span_mm / 1000, depth_mm / 1000, spread_mm / 1000
    zm = _z_mid(span)
    targets = (
        (depth, spread, zm + span / 2),
        (depth, 0.0, zm + span / 2),
        (depth, -spread, zm + span / 2),
        (depth, 0.0, zm - span / 2),
    )
    q: list[float] = []
    worst = 0.0
    seeds = (
        (_SEED_FINGER_OPEN,) * 3 + (_SEED_THUMB_OPEN,)
        if opening
        else (_SEED_FINGER,) * 3 + (_SEED_THUMB,)
    )
    for finger, target, seed in zip(g.fingers, targets, seeds, strict=True):
        qf, err = finger_ik(finger, np.array(target), seed)
        q.extend(float(v) for v in qf)
        worst = max(worst, err)
    return tuple(q), worst


POSTURE_JOINTS = tuple(i for i, posture in enumerate(POSTURE_JOINT) if posture)


def hold_posture_at_touch(
    q_close: tuple[float, ...], half_width_m: float, depth_mm: int, spread_mm: int
) -> tuple[float, ...]:
    """The close target with the posture joints where they are when the fingertips touch the
    object (half as wide as ``half_width_m`` across the squeeze axis; the pinch posture at that
    span): the rule's close for a box pinched from above (:func:`_thumb_held_at_touch`), and an
    option for every grasp (``GraspConfig.posture_at_touch``, not used by the studies).

    The posture joints are held by a stiff servo whatever the grip gain, and the thumb closes
    partly with two of them: between the touch and the fingertips meeting on the axis its j12
    and j13 turn 0.25-0.6 rad (4-10 cm across). So with the studies' close target the thumb
    pushes with the stiff servo: against a fixed box, 5.6-25 times the fingers
    together at its default gain, and still 4.9-8.2 times at a third of it
    (``benchmarks/opposition.py``). Held at the touch, its push falls to 1.8-2.9 times theirs
    (9 times at 8 cm across) and only partly follows its gain. In a pickup the thumb then no
    longer shoves the object into the fingers: the soap bar was picked 4 of 4 at once (it had
    turned over in the hand), but the catalog fell to 73.7 % (445 trials; the wrapped can,
    metal bottle and hand-soap bottle 0 of 10, the grape 2 of 10: the stiff push is what holds
    them today). Making j13 flex with the grip gain instead gave 89.0 % (365 trials) at a
    third of the thumb's gain: the thumb needs a rule of its own. Held for a box pinched from
    above alone, it changed no catalog trial's outcome for Hinst and won the held-out low wide
    boxes (see :func:`_thumb_held_at_touch`)."""
    touch_mm = round(2 * (half_width_m + TIP_RADIUS_M) * 1000)
    q_touch, _ = _posture(touch_mm, depth_mm, spread_mm, False)
    q = list(q_close)
    for i in POSTURE_JOINTS:
        q[i] = q_touch[i]
    return tuple(q)


def parked_hand(config: GraspConfig | None = None) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The hand's resting pose between tasks: palm down, fingers in an open pinch
    (orientation quaternion, joint angles)."""
    c = config or GraspConfig()
    q, _ = _posture(110, round(c.tip_depth_m * 1000), round(c.finger_spread_m * 1000), False)
    return hand_orientation(0.0)[1], q


# -- what the camera saw ----------------------------------------------------------------------
def _round(view: Located) -> bool:
    """A rounded top (a sphere or a lying cylinder): its cross-section is a circle of its height."""
    return not view.flat_top


def _half_width_at(view: Located, z_m: float) -> float:
    """Half the object's width across the squeeze axis at height ``z_m`` above the table."""
    _, width, height = view.extents_m
    if _round(view):
        r = height / 2
        return math.sqrt(max(r * r - (z_m - r) ** 2, 0.0))
    return width / 2


def _max_half_width_above(view: Located, z_m: float) -> float:
    if _round(view) and z_m <= view.extents_m[2] / 2:
        return view.extents_m[2] / 2
    return _half_width_at(view, z_m)


def _half_depth_at(view: Located, z_m: float) -> float:
    """Half the object's extent along its length (across the fingers' row) at ``z_m``."""
    length, width, _ = view.extents_m
    if _round(view) and length < 1.3 * width:  # a ball: the same circle both ways
        return _half_width_at(view, z_m)
    return length / 2


def visible_volume_m3(view: Located) -> float:
    length, width, height = view.extents_m
    box = length * width * height
    return box * (math.pi / 6 if _round(view) and length < 1.3 * width else 1.0)


def from_the_side(view: Located, config: GraspConfig | None = None) -> bool:
    """A cup-shaped object is taken from the side (the paper's rule) if the fingers reach round
    its middle from there: the palm stops at the object's end, so half its length, the palm's
    face and the wrap's gap must fit inside the fingertips' reach (``tip_depth_m`` less a pad).
    A standing box longer than that (a cereal box: 19 cm) is taken from above instead, where the
    fingers' row lies along it."""
    c = config or GraspConfig()
    if view.shape_class != "cup":
        return False
    reach = c.tip_depth_m - TIP_RADIUS_M - PALM_FACE_X_M - c.wrap_gap_m
    return view.extents_m[0] / 2 <= reach


def grasp_kind(view: Located, config: GraspConfig | None = None, firmer: bool = False) -> str:
    """The rule, on what the camera saw:

    * flat -> ``edge`` (push it to the table's edge, then pick the overhang); so is a lump too
      wide to straddle from above but thin enough to pinch across its thickness
      (:func:`_pinched_only_at_the_edge`), and a stick (:func:`is_a_stick`: a pen, a marker;
      dragged to the edge, then pinched at its middle height there);
    * cup-shaped and within the fingers' reach from the side (:func:`from_the_side`): a tall one
      (a bottle or a can: height >= ``tall_aspect`` x width) -> ``wrap`` from the side, the rest
      (a cup) -> ``pinch`` from the side (the paper's rule); a longer standing box is planned as
      a lump, from above;
    * a lump: narrower than ``small_width_m`` and shorter than the fingers' row (twice
      ``finger_spread_m``) -> ``fingertip``; wider than the pinch serves or bulky (more than
      ``bulky_volume_m3``) -> ``wrap`` from above; otherwise ``pinch`` (a long thin thing, a
      marker, takes every finger that reaches along it: two fingertips alone let it spin about
      the squeeze axis).

    A wrap from the side the fingers cannot close (its closed posture out of their reach by
    more than ``wrap_max_reach_miss_m``: a thing thinner than the bent fingers reach, held
    against the palm) is planned as a fingertip pinch if narrower than ``small_width_m``, else
    a pinch, from the side (:func:`choose_grasp`).

    ``firmer`` (a retry after a failed attempt): the edge grasp pushes the object as far over
    the edge as ``max_overhang_fraction`` allows (not just ``edge_overhang_m``), so the hand
    holds it nearer its centre of mass; a pinch or fingertip pinch becomes a wrap if
    the index and ring fingers reach the object from above (:func:`_row_reaches_from_above`,
    the pinch's own test of which fingers take part) and it is no narrower than
    ``small_width_m``; otherwise the retry keeps the grasp and grips harder, with the fingers'
    row brought in if that lets the index and ring fingers reach it (:func:`choose_grasp`)."""
    c = config or GraspConfig()
    if view.shape_class == "flat" or _pinched_only_at_the_edge(view, c) or is_a_stick(view, c):
        return "edge"
    length, width, height = view.extents_m
    if from_the_side(view, c):
        return "wrap" if firmer or height >= c.tall_aspect * width else "pinch"
    bulky = width > c.pinch_max_width_m or visible_volume_m3(view) > c.bulky_volume_m3
    # a wrap closes the whole row of fingers round the object: from above that needs the index
    # and ring fingers to reach it, else it is the same pinch with the palm pressed on top (a
    # 4 cm ball is squeezed out from under it)
    if bulky or (firmer and width >= c.small_width_m and _row_reaches_from_above(view, c)):
        return "wrap"
    if width < c.small_width_m and length < 2 * c.finger_spread_m:
        return "fingertip"
    return "pinch"


def is_a_stick(view: Located, config: GraspConfig | None = None) -> bool:
    """A lump no thicker than a fingertip both ways (its perceived width and height under the
    pad's diameter, 24 mm) and long enough that the edge rule's overhang holds a pinch beyond
    the table's edge (the overhang's middle a pad and 5 mm past it: 11 cm long at the rule's
    40 %). From above, the 12 mm fingertips meet such a thing at or above its middle height
    (their centres stay 12.5 mm over the table): round (a pen, 11 mm thick), its contacts lean
    24 degrees below horizontal and press it into the table instead of lifting it, inside a
    friction cone no wider (skin 1.0 x pen 0.45: 24 degrees). The camera cannot tell: it sees
    a pen 15 mm thick and flat-topped as often as round. So a stick is taken at the table's edge
    (:func:`_stick_edge_grasp`).

    So is a **strip**, a lump or flat thing as long, lower than a pad, wider than a stick but
    so narrow that the edge rule's push would leave less than a pad's radius of it over the
    edge (under 5.5 cm wide): the palm's push turns a long thing broadside, along the edge,
    and it then overhangs by the rule's share of its width (a 30 cm ruler 3 cm wide: 2 mm; a
    21 cm x 4.3 cm x 13 mm generated box: 7 mm), where the thumb's pad finds nothing to pinch
    below it; from above, the fingertips meet its top edges with their centres at or over its
    top. Dragged and turned like a stick, it overhangs along its length. The generated box was
    picked in 0 of its 3 benchmark trials before the rule (pinched from above) and in 3 of 3
    with it; the held-out ruler, dragged so, is lifted but not held (0 of 10 either way)."""
    c = config or GraspConfig()
    length, width, height = view.extents_m
    pad = 2 * TIP_RADIUS_M
    stick = view.shape_class == "lump" and max(width, height) < pad
    strip = (
        view.shape_class in ("lump", "flat")
        and height < pad
        and _overhang_wanted(width, c) < TIP_RADIUS_M
    )
    return (
        c.stick_edge
        and (stick or strip)
        and _overhang_wanted(length, c) >= 2 * (TIP_RADIUS_M + 0.005)
    )


def seen_on_the_table(view: Located, config: GraspConfig | None = None) -> bool:
    """Whether the camera sees the object on the robot's table: its footprint's centre within
    the square table (``table_half_m`` either side of its centre). (A thing whose top is not
    above the table's top is not located at all: :class:`hinst.perception.LocateError`.) The
    retry loop stops when it is not: a book caught on the table's edge with its middle past it
    is not grasped there."""
    c = config or GraspConfig()
    x, y = view.position_world_m[0], view.position_world_m[1]
    return max(abs(x), abs(y)) <= c.table_half_m


def _overhang_wanted(length_m: float, c: GraspConfig, firmer: bool = False) -> float:
    """How much of an object ``length_m`` long (along the push) the edge rule has overhang the
    table's edge: ``edge_overhang_m``, or less if it is short, so that its centre of mass stays
    on the table (``max_overhang_fraction`` of it, less ``push_extra_m``); a retry (``firmer``):
    as much of it as the rule allows, held nearer its centre of mass."""
    longest = c.max_overhang_fraction * length_m
    return longest - c.push_extra_m if firmer else min(c.edge_overhang_m, longest - c.push_extra_m)


def _pinched_only_at_the_edge(view: Located, c: GraspConfig) -> bool:
    """A lump too wide for the fingers to straddle from above (its narrow horizontal extent more
    than the widest fingertip-centre span less the two pads: 12.6 cm) but no thicker than
    that: only the edge grasp, across its thickness, holds it (a cereal box fallen on its
    broad face: 19 cm across, 6 cm thick). The reach rule (:mod:`hinst.reach`) counts the same
    two ways of squeezing an object."""
    _, width, height = view.extents_m
    return view.shape_class == "lump" and width > c.max_straddle_m >= height


def _lump_contact_height(view: Located, kind: str, c: GraspConfig) -> float:
    """Where the fingertips close on a lump taken from above (their centres' height)."""
    height = view.extents_m[2]
    if _round(view):
        z = c.round_grasp_height * height / 2
    else:
        fraction = c.wrap_grasp_height if kind == "wrap" else 0.5
        z = max(fraction * height, height + c.palm_clearance_m - (c.tip_depth_m - 0.011))
        if kind == "fingertip" and c.fingertip_above_centre:
            # two contacts leave the object free to swing about the line through them: held at
            # its middle height it balances on them (a standing C cell so held slipped out at
            # lift-off, or was set down on its side); held above its centre of
            # mass it hangs below them, as in the wrap. Not so high that the pad meets the top
            # edge (a 16 mm bottle cap pinched 1 mm under its top was never lifted)
            z = max(z, min(c.wrap_grasp_height * height, height - c.tip_below_top_m))
    return max(z, c.min_tip_height_m)


def _row_reaches_from_above(
    view: Located, c: GraspConfig, kind: str = "wrap", spread_m: float | None = None
) -> bool:
    """Whether the index and ring fingers, ``spread_m`` (default ``finger_spread_m``) either
    side of the middle one along the fingers' row, would meet the object in a ``kind`` grasp
    from above (see :func:`_fingers_that_reach`)."""
    z = _lump_contact_height(view, kind, c)
    return all(_fingers_that_reach(view, False, z, c, spread_m))


def _fingers_that_reach(
    view: Located, side: bool, z_contact: float, c: GraspConfig, spread_m: float | None = None
) -> tuple[bool, bool, bool, bool]:
    """Which of index, middle, ring, thumb meet the object (middle and thumb always do)."""
    margin = 0.5 * TIP_RADIUS_M
    spread = c.finger_spread_m if spread_m is None else spread_m
    if side:  # hand y is vertical: index above, ring below the middle finger
        top = view.extents_m[2] - margin
        index_ok = z_contact + spread <= top
        ring_ok = z_contact - spread >= c.min_tip_height_m
    else:  # hand y is horizontal, across the squeeze axis
        index_ok = ring_ok = spread <= _half_depth_at(view, z_contact) + margin
    return (index_ok, True, ring_ok, True)


def half_extent_along_x(view: Located) -> float:
    """Half the object's footprint along world x (from its length, width and yaw): a box's
    footprint if its top is flat, else an ellipse's (a round lump's yaw is ill-defined, and a
    box turned by it would be up to 41 % too wide)."""
    length, width, _ = view.extents_m
    c, s = math.cos(view.yaw_rad), math.sin(view.yaw_rad)
    if view.flat_top:
        return 0.5 * (abs(length * c) + abs(width * s))
    return 0.5 * math.hypot(length * c, width * s)


def _edge_close_span_m(thickness_m: float, c: GraspConfig) -> float:
    """The fingertip-centre span of the edge pinch's close target across a flat thing
    ``thickness_m`` thick (as seen): ``closed_span_m``, the pads touching, or, if that lies
    less than ``edge_min_squeeze_m`` past the touch (the pads' centres ``thickness + 2 r``
    apart), that far past it (the fingers' and thumb's targets overlap; the object stops them).

    The grip is the gain times how far the joints are short of their targets (the paper's
    "Control and Retry Strategy"), so with the pads-touching target a 5 mm thing is squeezed
    with a fifth of the force a 24 mm one gets at the same gain: the cork coaster's touch faded
    below the pressure threshold, the instinct read no contact and stopped raising the grip,
    and 3 of 10 trials were not lifted. A target a pad's diameter past the touch (about the
    squeeze the fingertip pinch gives a 22 mm grape) gives every thin thing at least that; a
    thing thicker than 24 mm keeps the pads-touching target."""
    touch = thickness_m + 2 * TIP_RADIUS_M
    return max(min(c.closed_span_m, touch - c.edge_min_squeeze_m), 0.0)


def _edge_grasp(view: Located, c: GraspConfig, q_pinch_open, firmer: bool = False) -> Grasp:
    """The flat object's edge grasp: a push towards the table's +x edge while too little of it
    overhangs, then a pinch of the overhang with the squeeze axis vertical (fingers above, the
    thumb below, the palm facing the table from beyond its edge)."""
    x, y = view.position_world_m[0], view.position_world_m[1]
    half_x = half_extent_along_x(view)
    front = x + half_x
    overhang = front - c.table_half_m
    thickness = view.extents_m[2]
    spread_mm = round(c.finger_spread_m * 1000)
    # a short object (a coiled cable) overhangs less, so its centre of mass stays on the table
    wanted = _overhang_wanted(2 * half_x, c, firmer)
    if overhang < wanted - 0.01:
        # the push: the palm upright and facing +x, its lower edge just above the table, flat
        # against the object's back (a rigid face does not ride over a thin object, as a
        # compliant fingertip would)
        x_h = np.array([1.0, 0.0, 0.0])
        z_h = np.array([0.0, -1.0, 0.0])
        R = np.column_stack([x_h, np.cross(z_h, x_h), z_h])  # hand y points up
        quat = matrix_to_quaternion(R)
        back = x - half_x
        palm = np.array(
            [
                back - c.push_gap_m - PALM_FACE_X_M,
                y - R[1] @ np.array([0.0, 0.0, PALM_CENTRE_Z_M]),
                PALM_HALF_HEIGHT_M + c.push_clearance_m,
            ]
        )
        distance = c.table_half_m + wanted + c.push_extra_m - front + c.push_gap_m
        return Grasp(
            yaw_rad=0.0,
            palm_position_m=tuple(float(v) for v in palm),
            palm_orientation_xyzw=quat,
            q_open=PUSH_POSTURE,
            q_close=PUSH_POSTURE,
            contact_height_m=thickness / 2,
            width_m=thickness,
            reach_error_m=0.0,
            shape_class=view.shape_class,
            approach_direction=(0.0, 0.0, 1.0),
            fingers_used=(False, False, False, False),
            kind="edge",
            perceived_extents_m=tuple(float(v) for v in view.extents_m),
            side=True,
            push_to_m=(float(palm[0] + distance), float(palm[1])),
        )
    # the pinch of the overhang: fingers point up (hand z = world z), the palm faces -x
    z_h = np.array([0.0, 0.0, 1.0])
    x_h = np.array([-1.0, 0.0, 0.0])
    R = np.column_stack([x_h, np.cross(z_h, x_h), z_h])
    quat = matrix_to_quaternion(R)
    half = thickness / 2
    target = np.array([c.table_half_m + min(overhang, wanted) / 2, y, half])
    z_mid = _z_mid(2 * (half + TIP_RADIUS_M))
    palm = target - R @ np.array([c.tip_depth_m, 0.0, z_mid])
    q_close, err = _posture(
        round(_edge_close_span_m(thickness, c) * 1000),
        round(c.tip_depth_m * 1000),
        spread_mm,
        False,
    )
    if c.posture_at_touch:
        q_close = hold_posture_at_touch(q_close, half, round(c.tip_depth_m * 1000), spread_mm)
    return Grasp(
        yaw_rad=math.pi / 2,  # the squeeze axis is vertical
        palm_position_m=tuple(float(v) for v in palm),
        palm_orientation_xyzw=quat,
        q_open=q_pinch_open,
        q_close=q_close,
        contact_height_m=half,
        width_m=thickness,
        reach_error_m=err,
        shape_class=view.shape_class,
        approach_direction=tuple(float(v) for v in -R[:, 0]),
        fingers_used=(True, True, True, True),
        kind="edge",
        perceived_extents_m=tuple(float(v) for v in view.extents_m),
        side=True,
        pivot_m=(float(x - half_x), float(y), 0.0),
        hang_m=float(target[0] - (x - half_x)),
    )


def _stick_edge_grasp(view: Located, c: GraspConfig, firmer: bool = False) -> Grasp:
    """A stick's edge grasp (:func:`is_a_stick`). The palm's push would roll a round one, so
    while its axis is not along the table edge's normal (within ``stick_aligned_rad``) or too
    little of it overhangs (the edge rule's overhang), the pinch from above at its centre drags
    it there: the hand turns it about the pinch centre until its axis is along +x, then moves
    it until its front end is as far past the edge as the palm's push would put it (``drag``,
    ``push_to_m``). Once over, the pinch of the overhang's middle at the stick's middle height,
    across its axis: the palm upright beyond its end, facing back along it, the middle finger
    on one side and the thumb on the other (the index passes above it, the ring below the
    table's top beyond its edge); held so, it cannot roll out, and the edge grasp's tip-up
    hangs it from the pinch."""
    length, width, height = view.extents_m
    x, y = view.position_world_m[0], view.position_world_m[1]
    yaw = view.yaw_rad  # in (-pi/2, pi/2]: the axis points towards +x
    ca, sa = math.cos(yaw), math.sin(yaw)
    wanted = _overhang_wanted(length, c, firmer)
    front_x = x + 0.5 * length * ca
    aligned = abs(yaw) <= c.stick_aligned_rad
    overhang = (front_x - c.table_half_m) / ca if aligned else 0.0  # along the axis
    extents = tuple(float(v) for v in view.extents_m)
    if not aligned or overhang < wanted - 0.01:
        # the drag presses the stick into the table: the thumb's full push (the pencil, seen
        # flat-topped, slipped out of a pinch held at the touch)
        g = _grasp_of_kind(view, c, "pinch", thumb_push=True)
        centre = np.array([x, y, g.contact_height_m])
        turned = pivoted(np.array(g.palm_position_m), centre, (0.0, 0.0, 1.0), -yaw)
        # once turned, its front end is at x + length / 2: on to where the push would put it
        palm = turned + np.array(
            [c.table_half_m + wanted + c.push_extra_m - (x + 0.5 * length), 0.0, 0.0]
        )
        return replace(
            g,
            kind="edge",
            perceived_extents_m=extents,
            push_to_m=(float(palm[0]), float(palm[1])),
            drag=(tuple(float(v) for v in centre), -yaw),
        )
    s_edge = (c.table_half_m - x) / ca  # along the axis from its centre: where it crosses the edge
    s_mid = 0.5 * (s_edge + 0.5 * length)  # the overhang's middle
    z_contact = height / 2
    target = np.array([x + s_mid * ca, y + s_mid * sa, z_contact])
    x_h = np.array([-ca, -sa, 0.0])  # the palm faces back along the axis
    z_h = np.array([-sa, ca, 0.0])  # the squeeze across it
    R = np.column_stack([x_h, np.cross(z_h, x_h), z_h])  # hand y points up
    half = width / 2
    depth_mm, spread_mm = round(c.tip_depth_m * 1000), round(c.finger_spread_m * 1000)
    open_span = min(2 * (half + TIP_RADIUS_M + c.clearance_m), c.max_open_span_m)
    q_open, _ = _posture(round(open_span * 1000), depth_mm, spread_mm, False)
    q_close, err = _posture(round(c.closed_span_m * 1000), depth_mm, spread_mm, False)
    joins = _fingers_that_reach(view, True, z_contact, c)
    q_close = _unused_fingers_open(q_open, q_close, joins)
    z_mid = _centred_on_the_opening(q_open, _z_mid(2 * (half + TIP_RADIUS_M)), half)
    palm = target - R @ np.array([c.tip_depth_m, 0.0, z_mid])
    return Grasp(
        yaw_rad=yaw + math.pi / 2,
        palm_position_m=tuple(float(v) for v in palm),
        palm_orientation_xyzw=matrix_to_quaternion(R),
        q_open=q_open,
        q_close=q_close,
        contact_height_m=z_contact,
        width_m=width,
        reach_error_m=err,
        shape_class=view.shape_class,
        approach_direction=tuple(float(v) for v in -x_h),
        fingers_used=joins,
        kind="edge",
        perceived_extents_m=extents,
        side=True,
        pivot_m=(float(x - 0.5 * length * ca), float(y - 0.5 * length * sa), 0.0),
        hang_m=float(s_mid + 0.5 * length),
    )


def _unused_fingers_open(q_open, q_close, joins) -> tuple[float, ...]:
    """The close posture with each finger that does not take part (``joins``: index, middle,
    ring, thumb) kept in its pre-shape."""
    return tuple(
        qc if joins[k // 4] else qo for k, (qo, qc) in enumerate(zip(q_open, q_close, strict=True))
    )


def _centred_on_the_opening(q_open, z_mid: float, half_open_m: float) -> float:
    """Where along the squeeze axis (hand z) the object's axis goes: the pinch centre
    ``z_mid``, unless the thumb's open tip would then lie inside the object's outline (half as
    wide as ``half_open_m`` above the contact, plus the tip's pad). The thumb opens less far
    than the fingers (a 10 cm box from the side: the thumb's tip 58 mm from the centre, the
    fingers' 87 mm, the box's side and a pad 63 mm), and it then lands on the face towards the
    palm instead of round it; the object's axis goes midway between the open tips instead."""
    tips = forward_kinematics(HandGeometry(), np.array(q_open))
    thumb, fingers = tips[3, 2], tips[1, 2]
    need = half_open_m + TIP_RADIUS_M
    if z_mid - thumb < need < fingers - z_mid:
        return float(0.5 * (thumb + fingers))
    return z_mid


def choose_grasp(
    view: Located,
    config: GraspConfig | None = None,
    firmer: bool = False,
    thumb_push: bool = False,
) -> Grasp:
    """Plan the grasp for the object the camera located (``view``), by :func:`grasp_kind`. A flat
    object's first grasp is the push to the table's edge (``push_to_m`` set); once it overhangs,
    the pinch of the overhang. ``thumb_push``: a box pinched from above closes with the thumb's
    full push, not held at the touch (:func:`_thumb_held_at_touch`; the pickup's last try after
    a pinch held so, :class:`hinst.experiments.pickup.PickupEpisode`).

    A retry (``firmer``) of a pinch or fingertip pinch from above whose index and ring tips, at
    ``finger_spread_m`` either side of the middle one, would miss the object (it is shorter
    along the row than they are apart, with half a pad's margin) brings them in to
    ``narrow_spread_m`` if they meet it there: a pinch of every finger. A standing D cell
    (34 mm across, 140 g) slid down between the middle finger and the thumb in every try of
    its first run (1 of 10 picked; traced, seed 0); with the row brought in, Hinst picked it
    in 10 of 10 trials (seeds 0-9) and 8 of 10 (seeds 1000-1009), against 1 and 1 without.
    The same probe lost one trial of 20 each of the eraser and the matchbox (low boxes the
    narrow row's tips meet at their ends) and changed no catalog outcome."""
    c = config or GraspConfig()
    kind = grasp_kind(view, c, firmer)
    if kind == "wrap":
        wrap = _grasp_of_kind(view, c, "wrap")
        if not wrap.side or wrap.reach_error_m <= c.wrap_max_reach_miss_m:
            return wrap
        # the fingers cannot close round it: the pinch the rule gives a thing of its width
        kind = "fingertip" if view.extents_m[1] < c.small_width_m else "pinch"
    if kind == "edge":
        if is_a_stick(view, c):
            return _stick_edge_grasp(view, c, firmer)
        half = view.extents_m[2] / 2
        span = min(2 * (half + TIP_RADIUS_M + c.clearance_m), c.max_open_span_m)
        q_open, _ = _posture(
            round(span * 1000), round(c.tip_depth_m * 1000), round(c.finger_spread_m * 1000), False
        )
        return _edge_grasp(view, c, q_open, firmer)
    spread = None  # the row's default spread
    if firmer and kind in ("pinch", "fingertip") and not from_the_side(view, c):
        wide = _row_reaches_from_above(view, c, kind)
        if not wide and _row_reaches_from_above(view, c, kind, c.narrow_spread_m):
            spread, kind = c.narrow_spread_m, "pinch"
    return _grasp_of_kind(view, c, kind, thumb_push, spread)


def _thumb_held_at_touch(view: Located, c: GraspConfig, kind: str, side: bool) -> bool:
    """Whether the close holds the posture joints where they are at the touch
    (:func:`hold_posture_at_touch`): for a box pinched from above (a ``pinch``, palm down, of a
    lump or cup the camera sees flat-topped), unless ``GraspConfig.box_thumb_at_touch`` is off.

    With the stiff close the thumb, driven by its posture joints, presses a box several times
    harder than the fingers opposite (``benchmarks/opposition.py``): it shoves the box along the
    table into them (a deck of cards 3 cm) and, in the lift, the fingers' contacts slide down
    its face while the thumb's stays near the top; the box turns about the fingers' row and
    falls out. That lost the low wide boxes: a deck of cards, a matchbox, a tealight, a hockey
    puck, a bar of soap. Held at the touch, the thumb squeezes with its grip gain. A round lump
    (a carrot, a mango) keeps the stiff close: its contacts lean, and the thumb's push is what
    holds it; so do the side pinch of a cup, every wrap (the can, the bottles:
    :func:`hold_posture_at_touch`) and a stick's drag (:func:`_stick_edge_grasp`)."""
    box_from_above = kind == "pinch" and not side and view.flat_top
    return c.posture_at_touch or (c.box_thumb_at_touch and box_from_above)


def _grasp_of_kind(
    view: Located,
    c: GraspConfig,
    kind: str,
    thumb_push: bool = False,
    spread_m: float | None = None,
) -> Grasp:
    """A pinch, fingertip pinch or wrap of the object where it lies (see :func:`choose_grasp`);
    ``thumb_push``: never hold the thumb at the touch (a stick's drag, the last try);
    ``spread_m``: the index and ring tips this far either side of the middle one along the
    fingers' row (default ``finger_spread_m``)."""
    length, width, height = view.extents_m
    x, y = view.position_world_m[0], view.position_world_m[1]
    squeeze_yaw = view.yaw_rad + math.pi / 2  # across the width (the narrow horizontal extent)
    side = from_the_side(view, c)  # cups from the side (the paper's rule), the rest from above
    if side:
        z_contact = min(max(height / 2, c.side_min_contact_m), height - c.tip_below_top_m)
        z_contact = max(z_contact, c.min_tip_height_m)
    else:
        z_contact = _lump_contact_height(view, kind, c)
    half = _half_width_at(view, min(z_contact, height))
    half_open = _max_half_width_above(view, z_contact)
    depth = c.tip_depth_m
    if kind == "wrap":  # the object against the palm (its side, or its top), fingers round it
        depth = PALM_FACE_X_M + c.wrap_gap_m + (half if side else height - z_contact)
    elif side and kind == "pinch" and c.side_pinch_at_palm:
        # pinched at the fingertips' full depth, its near side 3 cm from the palm, a heavy cup
        # slid in the hand as its weight came on, towards the palm and along the squeeze axis,
        # and was set down elsewhere (benchmarks/side_pinch_depth.py): the pinch holds it
        # where the palm would stop it
        depth = min(depth, PALM_FACE_X_M + c.wrap_gap_m + half)
    open_span = min(2 * (half_open + TIP_RADIUS_M + c.clearance_m), c.max_open_span_m)
    far_side = kind == "wrap" and side and view.round_footprint  # a flat face gives no pull
    tip_x = depth + (c.wrap_far_side * half if far_side else 0.0)
    depth_mm = round(tip_x * 1000)
    spread_m = c.finger_spread_m if spread_m is None else spread_m
    spread_mm = round(spread_m * 1000)
    hooked = not side and kind != "wrap" and height - z_contact > c.hook_above_contact_m
    q_open, _ = _posture(round(open_span * 1000), depth_mm, spread_mm, hooked)
    q_close, err = _posture(max(round(c.closed_span_m * 1000), 0), depth_mm, spread_mm, False)
    q_release = None
    if far_side:
        # letting go, the tips open outwards beyond the object's far side (a pad beyond it),
        # away from it: opening straight back to the pre-shape, the thumb behind the far half
        # drew a wrapped bottle after it, and the hand backing off dragged it away
        release_depth_m = depth + half + TIP_RADIUS_M
        q_release, _ = _posture(
            round(c.max_open_span_m * 1000), round(release_depth_m * 1000), spread_mm, False
        )
    if kind == "fingertip":
        joins = (False, True, False, True)
    elif kind == "wrap":
        joins = (True, True, True, True)
    else:
        joins = _fingers_that_reach(view, side, z_contact, c, spread_m)
    at_touch = not thumb_push and _thumb_held_at_touch(view, c, kind, side)
    if at_touch:
        q_close = hold_posture_at_touch(q_close, half, depth_mm, spread_mm)
    # a finger that does not take part keeps its pre-shape
    q_close = _unused_fingers_open(q_open, q_close, joins)
    R, quat = hand_orientation(squeeze_yaw, side=side)
    # palm so that the pinch centre (hand frame (depth, 0, z_mid)) sits on the object's axis,
    # or the middle of the open hand if the thumb would open inside the object's outline
    z_mid = _z_mid(2 * (half + TIP_RADIUS_M))
    z_mid = _centred_on_the_opening(q_open, z_mid, half_open)
    centre_h = np.array([depth, 0.0, z_mid])
    target = np.array([x, y, z_contact])
    palm = target - R @ centre_h
    return Grasp(
        yaw_rad=squeeze_yaw,
        palm_position_m=tuple(float(v) for v in palm),
        palm_orientation_xyzw=quat,
        q_open=q_open,
        q_close=q_close,
        contact_height_m=z_contact,
        width_m=2 * half,
        reach_error_m=err,
        shape_class=view.shape_class,
        approach_direction=tuple(float(v) for v in -R[:, 0]),
        fingers_used=joins,
        kind=kind,
        perceived_extents_m=(float(length), float(width), float(height)),
        side=side,
        q_release=q_release,
        thumb_at_touch=at_touch,
    )
