"""The rule that names objects outside the hand's reach, and the tables that report them apart."""

import pandas as pd

from hinst.experiments.analysis import out_of_reach_objects, success_by_grasp, within_reach
from hinst.objects import object_from_dict
from hinst.reach import HandReach, out_of_reach


def _spec(**kw):
    d = {
        "name": "thing",
        "shape": "box",
        "size_m": [0.05, 0.05, 0.05],
        "mass_kg": 0.1,
        "friction": 0.5,
    }
    d.update(kw)
    return object_from_dict(d)


def test_wide_heavy_and_fitting_objects():
    reach = HandReach(max_width_m=0.12, max_squeeze_n=8.0)
    assert out_of_reach(_spec(), reach) is None
    # a flat book is squeezed across its thickness: it fits although 20 cm across
    assert out_of_reach(_spec(size_m=[0.2, 0.15, 0.03]), reach) is None
    assert out_of_reach(_spec(shape="sphere", size_m=[0.1]), reach).startswith("too wide")
    # 2 x 0.5 x 8 N = 8 N of friction: 0.8 kg (7.8 N) is held, 0.85 kg (8.3 N) is not
    assert out_of_reach(_spec(mass_kg=0.8), reach) is None
    assert out_of_reach(_spec(mass_kg=0.85), reach).startswith("too heavy")
    assert out_of_reach(_spec(mass_kg=0.8, friction=0.3), reach).startswith("too heavy")


def test_a_wide_flat_thing_is_held_by_the_edge_pinch_bound():
    # 25 x 18 cm: wider both ways than the fingers straddle, so only the pinch across its
    # thickness holds it; with a bound of 5 N a side (the default is 5.7 N) and mu 0.35 that is
    # 3.5 N of friction: a 0.35 kg plate (3.4 N) is held, a 0.4 kg one (3.9 N) is not, as
    # benchmarks/edge_hold.py's 7 mm plates ended
    reach = HandReach(max_width_m=0.126, max_squeeze_n=8.0, max_edge_squeeze_n=5.0)
    plate = {"size_m": [0.25, 0.18, 0.007], "friction": 0.35}
    assert out_of_reach(_spec(mass_kg=0.35, **plate), reach) is None
    why = out_of_reach(_spec(mass_kg=0.4, **plate), reach)
    assert why.startswith("too heavy for the edge pinch") and "2 x 0.35 x 5 N" in why
    # the same mass in a plate narrow enough to straddle from above meets the pinch's 8 N bound
    assert out_of_reach(_spec(mass_kg=0.4, size_m=[0.25, 0.1, 0.007], friction=0.35), reach) is None
    # the defaults: the held-out tablet (477 g, anodised aluminium) is out, the jigsaw box in
    tablet = _spec(mass_kg=0.477, size_m=[0.2486, 0.1795, 0.007], friction=0.35)
    assert out_of_reach(tablet).startswith("too heavy for the edge pinch")
    assert out_of_reach(_spec(mass_kg=0.5, size_m=[0.35, 0.25, 0.05], friction=0.5)) is None


def test_a_thing_lying_lower_and_narrower_than_the_pads_meet_is_too_thin():
    # pads of 12 mm radius, centres 12.5 mm over the table: they meet each other 24 mm apart,
    # and a round thing lying is touched first only if thicker than 12.5^2 / 24.5 = 6.38 mm
    def stick(d, **kw):
        return _spec(shape="cylinder", size_m=[d / 2, 0.2], lying=True, mass_kg=0.005, **kw)

    assert out_of_reach(stick(0.006)).startswith("too thin")  # a chopstick
    assert out_of_reach(stick(0.0063)).startswith("too thin")
    assert out_of_reach(stick(0.0065)) is None
    assert out_of_reach(stick(0.007)) is None  # a pencil
    # the same 6 mm rod standing is as high as the pads: met on its side
    assert out_of_reach(_spec(shape="cylinder", size_m=[0.003, 0.1], mass_kg=0.005)) is None
    # flat-sided: a 6 x 6 mm bar is met at its top edges, a 5 x 5 mm one is not; a wide thin
    # thing (a coaster) is met whatever its thickness (and the palm pushes it to the edge)
    assert out_of_reach(_spec(size_m=[0.2, 0.006, 0.006], mass_kg=0.005)) is None
    assert out_of_reach(_spec(size_m=[0.2, 0.005, 0.005], mass_kg=0.005)).startswith("too thin")
    assert out_of_reach(_spec(size_m=[0.1, 0.1, 0.005], mass_kg=0.005)) is None
    # the rule is the judge's: pads of another size move the limit
    big = HandReach(pad_radius_m=0.015, pad_centre_height_m=0.0155)
    assert out_of_reach(stick(0.0075), big).startswith("too thin")


def test_tables_report_out_of_reach_objects_apart():
    t = pd.DataFrame(
        {
            "object": ["a", "a", "b", "b"],
            "controller": ["hinst", "fixed", "hinst", "fixed"],
            "success": [True, False, True, False],
            "out_of_reach": ["", "", "too wide: 20 cm", "too wide: 20 cm"],
            "grasp_type": ["pinch", "pinch", "wrap", None],
        }
    )
    assert set(within_reach(t).object) == {"a"}
    apart = out_of_reach_objects(t)
    assert list(apart.index) == ["b"] and apart.loc["b", "hinst"] == 1.0
    assert apart.loc["b", "reason"].startswith("too wide")
    by = success_by_grasp(t)
    assert by.loc[("hinst", "wrap"), "success"] == 1.0
    assert by.loc[("fixed", "none"), "trials"] == 1


def test_the_edge_pinch_bound_is_the_squeeze_that_sorts_the_plates():
    from hinst.experiments.edge_hold import needed_squeeze_n, plate_bounds, separating_squeeze

    # two plates of mu 0.5 (needed squeeze = m g): held up to 0.5 kg and up to 0.55 kg; one
    # setting (0.45 kg of the first) lost in 2 of 3 trials, against the rest
    rows = []
    for thick, held_to, lost in ((7, 0.5, {0.45}), (15, 0.55, set())):
        for m in (0.4, 0.45, 0.5, 0.55, 0.6):
            for seed in range(3):
                ok = m <= held_to and not (m in lost and seed < 2)
                rows.append({"thickness_mm": thick, "friction": 0.5, "mass_kg": m, "success": ok})
    t = pd.DataFrame(rows)
    lo, hi, wrong, n = separating_squeeze(t)
    # F between 0.5 and 0.55 kg's squeezes sorts all but two (the first plate's lost 0.45 kg and
    # the second's held 0.55 kg); so does F between 0.55 and 0.6 kg's (the lost 0.45 and 0.55 kg
    # of the first): of ranges that tie, the lowest
    assert n == 10 and wrong == 2
    assert (lo, hi) == (needed_squeeze_n(0.5, 0.5), needed_squeeze_n(0.55, 0.5))
    b = plate_bounds(t).set_index("thickness_mm")
    assert b.loc[7, "held_up_to_kg"] == 0.5 and b.loc[7, "not_held_from_kg"] == 0.45
    assert b.loc[15, "held_up_to_kg"] == 0.55 and b.loc[15, "not_held_from_kg"] == 0.6
    assert abs(b.loc[15, "held_up_to_n"] - 0.55 * 9.81) < 1e-9
