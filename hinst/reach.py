"""Which objects the hand can hold at all: a rule on an object's true size, mass and friction.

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
  under the 0.5 N m joint bound (:attr:`HandReach.max_squeeze_n`).
"""

from __future__ import annotations

from dataclasses import dataclass

from hinst.grasp import GraspConfig
from hinst.objects import ObjectSpec

__all__ = ["HandReach", "out_of_reach"]

G_M_S2 = 9.81


@dataclass(frozen=True)
class HandReach:
    """The hand's limits the rule uses. ``max_squeeze_n``: the thumb's normal force at its
    0.5 N m joint bound in the pinch (8-10 N measured in the simulated hand; the lower end)."""

    max_width_m: float = GraspConfig().max_straddle_m
    max_squeeze_n: float = 8.0


def out_of_reach(spec: ObjectSpec, reach: HandReach | None = None) -> str | None:
    """Why the hand cannot hold ``spec`` ("too wide: ..." or "too heavy: ..."), or None."""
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
    return None
