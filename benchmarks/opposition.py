"""How hard does the thumb push against the fingers it opposes? (issue 11: the soap bar.)

A soap bar pinched from above was shoved 2 cm into the fingers by the thumb at the first touch;
the fingers gave way and met the bar 6 mm above the thumb, and the couple turned the bar over.
By the hand model (a quasi-static estimate), the thumb at its gain (``thumb_gain_factor`` / 3
per opposing finger, three times a finger's in a three-finger pinch) pushes about three times
the fingers together; scaling the thumb by that estimate starved the fingertip pinch (the
catalog fell to 79.6 %). This measures the push in the simulation instead.

For each grasp, an immovable box (a fixed body, so neither side can shove it) of each width is
planned by the grasp rule from a camera-like view of it (``hinst.grasp.choose_grasp``); the hand
closes on it with grip gain ``--kp`` for ``--hold-s`` and the fingertip pads' mean normal forces
over the last half of the hold are read. Prints, per close target and thumb factor, the thumb's
push against the fingers' together (their ratio: 1 = balanced). The close targets: 'meet', the
fingertips meeting on the squeeze axis (the studies' close for a round lump, a cup from the side,
a fingertip pinch and every wrap), and 'touch', the same with the stiffly held posture joints
kept where they are at the touch (the thumb's j12 and j13 otherwise turn on 0.25-0.6 rad at
4-10 cm across, and push with the stiff servo whatever the grip gain): the studies' close for a
box pinched from above (``GraspConfig.box_thumb_at_touch``) and, for every grasp, the option
``GraspConfig.posture_at_touch``. No object is tuned; nothing is stored.

Usage: python benchmarks/opposition.py [--widths 0.02,0.04,0.06,0.08] [--factors 1,2,3]
       [--kp 0.2] [--hold-s 1.0]
"""

from __future__ import annotations

import argparse


def measure(
    length_m: float,
    width_m: float,
    height_m: float,
    factor: float,
    kp: float,
    hold_s: float,
    posture_at_touch: bool = False,
):
    """(grasp kind, fingers in use, the fingers' summed push, the thumb's push) in newtons."""
    import numpy as np

    from hinst.grasp import GraspConfig, choose_grasp
    from hinst.perception import Located
    from hinst.sim.hand import HandConfig, SimHand
    from hinst.sim.world import World

    view = Located(
        body_id=1,
        position_world_m=(0.0, 0.0, height_m / 2),
        pixel=(0, 0),
        extents_m=(length_m, width_m, height_m),
        shape_class="lump",
        n_points=1000,
        yaw_rad=0.0,
        top_z_m=height_m,
        flat_top=True,
    )
    c = GraspConfig(posture_at_touch=posture_at_touch, box_thumb_at_touch=posture_at_touch)
    grasp = choose_grasp(view, c)
    with World() as w:
        box = w.add_box((length_m / 2, width_m / 2, height_m / 2), (0.0, 0.0, height_m / 2))
        hand = SimHand(
            w,
            np.array(grasp.palm_position_m),
            grasp.palm_orientation_xyzw,
            np.array(grasp.q_open),
            config=HandConfig(thumb_gain_factor=factor),
        )
        used = grasp.fingers_used
        hand.set_opposition(sum(used[:3]))
        hand.set_grip(np.array(grasp.q_close), kp)
        steps = round(hold_s / w.config.dt_s)
        for k in range(steps):
            hand.apply_servo()
            w.step()
            hand.accumulate_contacts(box)
            if k == steps // 2:
                hand.read_fingers()  # forget the closing half
        forces = [f.normal_force_n for f in hand.read_fingers()]
    fingers = sum(f for f, u in zip(forces[:3], used[:3], strict=True) if u)
    return grasp.kind, sum(used[:3]), fingers, forces[3]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("--widths", default="0.02,0.04,0.06,0.08", help="box widths across (m)")
    ap.add_argument("--factors", default="1,2,3", help="HandConfig.thumb_gain_factor values")
    ap.add_argument("--kp", type=float, default=0.2, help="grip gain (N m/rad)")
    ap.add_argument("--hold-s", type=float, default=1.0, help="how long the hand squeezes (s)")
    a = ap.parse_args(argv)
    widths = [float(v) for v in a.widths.split(",")]
    factors = [float(v) for v in a.factors.split(",")]
    # a 9 cm long box takes a pinch of every finger, a 3 cm one the fingertip pinch (or, at
    # 3.5 cm across and wider, the middle finger's pinch); both 5 cm tall
    shapes = [(0.09, w) for w in widths] + [(0.03, w) for w in widths if w <= 0.03]
    print(f"grip gain {a.kp} N m/rad, {a.hold_s} s; forces: the fingertip pads' mean normal force")
    print("close target: 'meet' = the fingertips meeting on the squeeze axis (the studies' for")
    print("all but a box pinched from above), 'touch' = the same with the posture joints held")
    print("where they touch (the studies' for a box pinched from above)")
    print("target  factor  kind       fingers  width_m  fingers_N  thumb_N  thumb/fingers")
    for at_touch in (False, True):
        for factor in factors:
            for length, width in shapes:
                kind, n, fingers, thumb = measure(
                    length, width, 0.05, factor, a.kp, a.hold_s, at_touch
                )
                ratio = thumb / fingers if fingers > 0 else float("nan")
                target = "touch" if at_touch else "meet"
                print(
                    f"{target:6s}  {factor:6.2f}  {kind:9s}  {n:7d}  {width:7.3f}  {fingers:9.2f}"
                    f"  {thumb:7.2f}  {ratio:13.2f}"
                )


if __name__ == "__main__":
    main()
