"""Which objects are outside the hand's reach: a rule on an object's true size, mass and friction.

The benchmark reports objects outside the hand's reach apart from the rest instead of dropping
them, so a success rate over "objects within reach" says what it covers. The rule reads the
object's spec, so it is the judge's, never the planner's (the planner sees only the camera).

* **too wide**: the object's thinnest full extent (the widest it must be squeezed across, by
  any grasp of the repertoire: across the width from above, across the thickness at the table's
  edge) is more than the hand opens to, the widest fingertip-centre span
  (:attr:`hinst.grasp.GraspConfig.max_open_span_m`) less the two fingertip pads
  (:attr:`hinst.grasp.GraspConfig.max_straddle_m`);
* **too heavy**: its weight is more than friction can hold between the thumb and the fingers at
  the hand's strongest squeeze, ``m g > 2 mu F``, with ``F`` the thumb's maximum normal force
  under the 0.5 N m joint bound (:attr:`HandReach.max_squeeze_n`). A bound for the pinches: a
  wrap, whose palm and every finger press too, can hold more (the held-out 1 l carton, named so,
  was picked in most of its trials), so such an object is reported apart, not called unholdable;
* **too heavy for the edge pinch**: wider both ways across the table than the fingers straddle
  from above (:attr:`hinst.grasp.GraspConfig.max_straddle_m`), it is held only by the pinch
  across its thickness at the table's edge (the edge grasp: thumb below, fingers above, then
  tipped up to hang from the pinch, its weight along the fingers' plane), and its weight is
  more than ``2 mu F_edge`` (:attr:`HandReach.max_edge_squeeze_n`): measured on plates
  of 25 x 18 cm at the highest grip gain the controllers command (``benchmarks/edge_hold.py``),
  that pinch holds less than the thumb's bound from above;
* **too thin**: lying on the table, it is so low and narrow that the pinch's pads, closing on
  it from above with their centres as low as they go (a pad's radius and 0.5 mm over the table,
  :attr:`hinst.grasp.GraspConfig.min_tip_height_m`), meet each other before they meet it
  (:func:`pads_meet_it`): a round thing lying (a chopstick, a wire) thinner than
  ``h^2 / (r + h)`` (6.4 mm for pads of r = 12 mm at h = 12.5 mm). The repertoire moves such a
  thing only in that pinch (a stick is dragged to the table's edge in it: the palm would roll
  it); a wide thin thing (a card, a coin) is pushed by the palm and is not named.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hinst.grasp import GraspConfig
from hinst.hand_model import TIP_RADIUS_M
from hinst.objects import ObjectSpec

__all__ = ["HandReach", "out_of_reach", "pads_meet_it"]

G_M_S2 = 9.81


@dataclass(frozen=True)
class HandReach:
    """The hand's limits the rule uses. ``max_squeeze_n``: the thumb's normal force at its
    0.5 N m joint bound in the pinch (8-10 N measured in the simulated hand; the lower end).
    ``max_edge_squeeze_n``: the squeeze a side, ``m g / (2 mu)``, of the heaviest flat thing the
    edge pinch holds hanging, measured on plates of 25 x 18 cm, 7, 15 and 40 mm thick, friction
    0.35 and 0.5, at a constant grip gain of 3 N m/rad (``python benchmarks/edge_hold.py
    --thickness-mm 7,15,40 --masses-kg 0.3,0.35,...,0.65``, 3 seeds each): the plates held in
    most trials needed up to 4.9-6.3 N, those not held from 5.4-7.0 N; a squeeze between
    5.61 and 5.89 N sorts the most of the 48 plates as they ended (3 wrongly: the script
    prints it), and the rule takes 5.7 N. A bound of the hand, like ``max_squeeze_n``: the
    constant gain is the most Hinst's and the Romano peer's grip may reach.
    ``pad_radius_m`` and ``pad_centre_height_m``: the fingertip pads and how low their centres
    go over the table."""

    max_width_m: float = GraspConfig().max_straddle_m
    max_squeeze_n: float = 8.0
    max_edge_squeeze_n: float = 5.7
    pad_radius_m: float = TIP_RADIUS_M
    pad_centre_height_m: float = GraspConfig().min_tip_height_m


def pads_meet_it(spec: ObjectSpec, reach: HandReach | None = None) -> bool:
    """Whether two pads closing across ``spec`` lying on the table, their centres at
    ``pad_centre_height_m``, touch it before they touch each other (their centres ``2 r``
    apart). Round (a sphere, a cylinder lying) of radius ``a`` under the pads' height ``h``: the
    line of centres is ``r + a`` long and rises ``h - a``, so a pad's centre stops
    ``sqrt((r + a)^2 - (h - a)^2)`` from its axis, and it is met if that is more than ``r``:
    ``a > h^2 / (2 (r + h))``. Flat-sided (a box, a standing cylinder), ``w`` wide and ``t``
    high: a pad meets its top edge ``sqrt(r^2 - (h - t)^2)`` from its centre, and it is met if
    ``w / 2`` and that exceed ``r``; a side as high as the pads' centres always is."""
    c = reach or HandReach()
    r, h = c.pad_radius_m, c.pad_centre_height_m
    width = min(spec.extents_m[:2])
    height = spec.extents_m[2]
    if height >= h:
        return True
    round_section = spec.shape == "sphere" or (spec.shape == "cylinder" and spec.lying)
    if round_section:
        a = height / 2
        return (r + a) ** 2 - (h - a) ** 2 > r**2
    return width / 2 + math.sqrt(max(r**2 - (h - height) ** 2, 0.0)) > r


def out_of_reach(spec: ObjectSpec, reach: HandReach | None = None) -> str | None:
    """Why the hand cannot hold ``spec`` ("too wide: ...", "too heavy: ...", "too heavy for the
    edge pinch: ..." or "too thin: ..."), or None."""
    r = reach or HandReach()
    thinnest = min(spec.extents_m)
    if thinnest > r.max_width_m:
        return (
            f"too wide: {100 * thinnest:.1f} cm at its thinnest, the hand opens to "
            f"{100 * r.max_width_m:.1f} cm"
        )
    hold_n = 2 * spec.friction * r.max_squeeze_n
    weight_n = spec.mass_kg * G_M_S2
    if weight_n > hold_n:
        return (
            f"too heavy: {weight_n:.1f} N against at most {hold_n:.1f} N of friction "
            f"(2 x {spec.friction:g} x {r.max_squeeze_n:g} N)"
        )
    if min(spec.extents_m[:2]) > r.max_width_m:  # held only across its thickness, at the edge
        edge_n = 2 * spec.friction * r.max_edge_squeeze_n
        if weight_n > edge_n:
            return (
                f"too heavy for the edge pinch: {weight_n:.1f} N against at most {edge_n:.1f} N "
                f"of friction (2 x {spec.friction:g} x {r.max_edge_squeeze_n:g} N; "
                f"{100 * min(spec.extents_m[:2]):.1f} cm across, only the pinch across its "
                f"thickness holds it)"
            )
    if not pads_meet_it(spec, r):
        return (
            f"too thin: {1000 * min(spec.extents_m[1:]):.1f} mm lying, the pads "
            f"({1000 * r.pad_radius_m:.0f} mm) meet each other before it, their centres "
            f"{1000 * r.pad_centre_height_m:.1f} mm over the table"
        )
    return None
