"""Object specs, the 55-object catalog (SPEC 9) and the validation messages (no pybullet)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from hinst import paths
from hinst.objects import (
    CATEGORIES,
    SHAPES,
    ObjectSpec,
    ObjectSpecError,
    UnknownObjectError,
    load_catalog,
    load_object_file,
    load_objects,
    object_from_dict,
    resolve_object,
)

MUG_YAML = """\
name: mug
shape: cylinder          # box | cylinder | sphere
size_m: [0.04, 0.09]     # box [x, y, z]; cylinder [radius, height]; sphere [radius]
mass_kg: 0.25
friction: 0.4
stiffness_n_per_m: 3000  # optional; omitted = rigid
crush_force_n: 15        # optional; omitted = does not break
"""

# fmt: off
UNSEEN = [
    "banana", "mango", "orange", "jujube", "egg", "strawberry_model", "carrot_model",
    "apple_model", "grape_model", "milk_box", "toothpaste", "gloves", "medicine_bottle_large",
    "medicine_bottle_small", "metal_bottle", "sponge_ball_large", "sponge_ball_small",
    "metal_ball", "paper_ball", "notebook", "medicine_box", "computer_mouse", "headphone_case",
    "power_adapter", "eyeglass_case", "pencil_case", "usb_data_cable", "flat_box", "paper_box",
    "plastic_cup", "hand_soap_bottle", "hand_cream", "balloon", "water_balloon", "bag",
    "stapler", "tape", "plastic_bottle", "facial_tissues_large", "facial_tissues_small", "can",
    "badminton_shuttlecock", "ping_pong_ball", "tennis_ball", "baseball", "bowl",
    "toy_dinosaur", "toy_tire", "toy_car", "doll", "building_block_star",
    "building_block_arch", "building_block_triangle",
]

# Every category list of SPEC 9, in full.
SPEC_CATEGORIES = {
    "calibration": {"paper_cup_empty", "paper_cup_water"},
    "unseen": set(UNSEEN),
    "slippery": {"metal_bottle", "metal_ball", "can", "egg", "toothpaste"},
    "rough": {"toy_dinosaur", "tennis_ball", "paper_ball", "doll", "eyeglass_case"},
    "hard": {
        "metal_bottle", "metal_ball", "strawberry_model", "apple_model", "grape_model",
        "medicine_bottle_large", "medicine_bottle_small", "building_block_star",
        "building_block_arch", "building_block_triangle", "toy_car",
    },
    "soft": {
        "paper_box", "sponge_ball_large", "sponge_ball_small", "water_balloon", "carrot_model",
        "gloves", "pencil_case", "usb_data_cable", "plastic_cup", "doll",
    },
    "irregular": {
        "badminton_shuttlecock", "power_adapter", "usb_data_cable", "computer_mouse",
        "hand_cream", "stapler", "bowl", "toy_dinosaur", "building_block_star", "banana",
    },
    "large": {
        "metal_bottle", "medicine_bottle_large", "sponge_ball_small", "hand_soap_bottle",
        "balloon", "facial_tissues_large",
    },
    "small": {"jujube", "sponge_ball_small", "headphone_case", "ping_pong_ball"},
    "heavy": {
        "water_balloon", "metal_bottle", "paper_cup_water", "metal_ball", "hand_soap_bottle",
        "hand_cream", "milk_box",
    },
    "fragile": {
        "balloon", "water_balloon", "badminton_shuttlecock", "egg", "paper_cup_empty",
        "paper_cup_water", "paper_box", "banana", "mango", "plastic_cup",
    },
}
# fmt: on

GOOD = {
    "name": "mug",
    "shape": "cylinder",
    "size_m": [0.04, 0.09],
    "mass_kg": 0.25,
    "friction": 0.4,
}


@pytest.fixture(scope="module")
def catalog() -> dict[str, ObjectSpec]:
    return load_catalog()


# -- the catalog ----------------------------------------------------------------------------------
def test_catalog_default_path_and_counts(catalog: dict[str, ObjectSpec]) -> None:
    assert paths.CATALOG.is_file()
    assert len(catalog) == 55
    assert sum("unseen" in s.categories for s in catalog.values()) == 53
    assert sum("calibration" in s.categories for s in catalog.values()) == 2
    assert list(catalog)[:2] == ["paper_cup_empty", "paper_cup_water"]


def test_unseen_objects_in_paper_order(catalog: dict[str, ObjectSpec]) -> None:
    assert [n for n, s in catalog.items() if "unseen" in s.categories] == UNSEEN


@pytest.mark.parametrize("category", sorted(SPEC_CATEGORIES))
def test_category_lists_match_spec(catalog: dict[str, ObjectSpec], category: str) -> None:
    members = {n for n, s in catalog.items() if category in s.categories}
    assert members == SPEC_CATEGORIES[category]


def test_every_category_is_used_and_known(catalog: dict[str, ObjectSpec]) -> None:
    assert set(SPEC_CATEGORIES) == set(CATEGORIES)
    for spec in catalog.values():
        assert set(spec.categories) <= set(CATEGORIES)


def test_fragile_objects_have_crush_force(catalog: dict[str, ObjectSpec]) -> None:
    for name in SPEC_CATEGORIES["fragile"]:
        spec = catalog[name]
        assert spec.crush_force_n is not None and spec.crush_force_n > 0, name
        assert spec.is_fragile


def test_every_object_is_documented_and_sane(catalog: dict[str, ObjectSpec]) -> None:
    for spec in catalog.values():
        assert spec.basis, spec.name
        assert spec.shape in SHAPES
        assert all(0.005 <= e <= 0.5 for e in spec.extents_m), spec.name
        assert 0 < spec.mass_kg <= 5 and 0 < spec.friction <= 2
        assert len(spec.color_rgba) == 4


def test_water_cup_is_the_empty_cup_plus_a_third_of_water(
    catalog: dict[str, ObjectSpec],
) -> None:
    empty, water = catalog["paper_cup_empty"], catalog["paper_cup_water"]
    assert empty.size_m == water.size_m
    assert 0.06 <= water.mass_kg - empty.mass_kg <= 0.11  # 1/3 of a ~250 ml cup of water


def test_long_things_lie(catalog: dict[str, ObjectSpec]) -> None:
    for name in ("banana", "carrot_model", "toothpaste"):
        spec = catalog[name]
        assert spec.shape == "cylinder" and spec.lying
        x, y, z = spec.extents_m
        assert x > y == z
    assert not catalog["metal_bottle"].lying


# -- the spec itself ------------------------------------------------------------------------------
def test_derived_helpers() -> None:
    upright = object_from_dict(GOOD)
    assert upright.extents_m == pytest.approx((0.08, 0.08, 0.09))
    assert upright.height_m == pytest.approx(0.09)
    assert upright.is_rigid and not upright.is_fragile
    assert upright.min_grip_force_n() == pytest.approx(0.25 * 9.81 / 0.4)
    assert upright.min_grip_force_n(g=10.0) == pytest.approx(6.25)
    lying = object_from_dict({**GOOD, "lying": True})
    assert lying.extents_m == pytest.approx((0.09, 0.08, 0.08))
    assert lying.height_m == pytest.approx(0.08)
    ball = object_from_dict({**GOOD, "shape": "sphere", "size_m": [0.02]})
    assert ball.extents_m == pytest.approx((0.04, 0.04, 0.04))
    box = object_from_dict({**GOOD, "shape": "box", "size_m": [0.1, 0.05, 0.02]})
    assert box.extents_m == pytest.approx((0.1, 0.05, 0.02))


def test_round_trip(catalog: dict[str, ObjectSpec]) -> None:
    for spec in catalog.values():
        d = spec.to_dict()
        assert isinstance(d["size_m"], list) and isinstance(d["categories"], list)
        assert object_from_dict(d) == spec
        assert ObjectSpec.from_dict(yaml.safe_load(yaml.safe_dump(d))) == spec


def test_name_normalised_and_numbers_floats() -> None:
    spec = object_from_dict({**GOOD, "name": "Coffee Mug-2", "mass_kg": 1})
    assert spec.name == "coffee_mug_2"
    assert isinstance(spec.mass_kg, float) and spec.size_m == (0.04, 0.09)


def test_frozen() -> None:
    spec = object_from_dict(GOOD)
    with pytest.raises(AttributeError):
        spec.mass_kg = 1.0  # type: ignore[misc]


def test_example_yaml_loads(tmp_path: Path) -> None:
    path = tmp_path / "mug.yaml"
    path.write_text(MUG_YAML)
    spec = load_object_file(path)
    assert spec == ObjectSpec(
        name="mug",
        shape="cylinder",
        size_m=(0.04, 0.09),
        mass_kg=0.25,
        friction=0.4,
        stiffness_n_per_m=3000.0,
        crush_force_n=15.0,
    )
    assert resolve_object(str(path)) == spec
    assert load_objects(path) == ([spec], [])


# -- validation messages --------------------------------------------------------------------------
BROKEN = [
    # (change to GOOD, field named, words that must appear in the message)
    ({"name": None}, "name", ["non-empty string"]),
    ({"name": "  "}, "name", ["non-empty string"]),
    ({"name": "mug!"}, "name", ["allowed", "lowercase"]),
    ({"shape": "cube"}, "shape", ["'cube' is not allowed", "box, cylinder, sphere"]),
    ({"size_m": [0.04]}, "size_m", ["cylinder needs [radius, height]"]),
    ({"shape": "box"}, "size_m", ["box needs [x, y, z]"]),
    ({"shape": "sphere"}, "size_m", ["sphere needs [radius]"]),
    ({"size_m": [0.04, -0.09]}, "size_m", ["positive"]),
    ({"size_m": [0.04, "tall"]}, "size_m", ["not a number", "cylinder needs"]),
    ({"size_m": [0.04, True]}, "size_m", ["not a number"]),
    ({"size_m": [0.3, 0.09]}, "size_m", ["0.005..0.5 m"]),
    ({"size_m": [0.04, 0.001]}, "size_m", ["0.005..0.5 m"]),
    ({"mass_kg": 0}, "mass_kg", ["out of range", "0 < mass_kg <= 5 kg"]),
    ({"mass_kg": 7.5}, "mass_kg", ["out of range", "0 < mass_kg <= 5 kg"]),
    ({"mass_kg": True}, "mass_kg", ["not a number", "0 < mass_kg <= 5 kg"]),
    ({"mass_kg": "5e-3"}, "mass_kg", ["not a number", "0.005"]),
    ({"friction": 0.0}, "friction", ["0 < friction <= 2"]),
    ({"friction": 2.5}, "friction", ["0 < friction <= 2"]),
    ({"friction": float("nan")}, "friction", ["finite"]),
    ({"stiffness_n_per_m": 0}, "stiffness_n_per_m", ["physical range", "10..1e+06 N/m"]),
    ({"stiffness_n_per_m": -10}, "stiffness_n_per_m", ["physical range", "10..1e+06 N/m"]),
    ({"stiffness_n_per_m": 5e7}, "stiffness_n_per_m", ["physical range", "10..1e+06 N/m"]),
    ({"crush_force_n": 0}, "crush_force_n", ["allowed: > 0 N"]),
    ({"crush_force_n": False}, "crush_force_n", ["not a number"]),
    ({"categories": ["squishy"]}, "categories", ["'squishy' is not allowed", "heavy, fragile"]),
    ({"categories": ["fragile"]}, "crush_force_n", ["fragile"]),
    ({"shape": "sphere", "size_m": [0.02], "lying": True}, "lying", ["only cylinders"]),
    ({"lying": "yes"}, "lying", ["allowed: true, false"]),
    ({"colour": [1, 0, 0, 1]}, "colour", ["unknown field", "color_rgba", "allowed fields"]),
    ({"color_rgba": [1, 0, 0]}, "color_rgba", ["four numbers"]),
    ({"color_rgba": [2, 0, 0, 1]}, "color_rgba", ["each 0..1"]),
    ({"basis": 3}, "basis", ["not a string"]),
]


@pytest.mark.parametrize(("change", "field", "words"), BROKEN)
def test_validation_names_field_and_allowed(change: dict, field: str, words: list[str]) -> None:
    with pytest.raises(ObjectSpecError) as info:
        object_from_dict({**GOOD, **change}, source="data/foo.yaml")
    err = info.value
    assert err.source == "data/foo.yaml"
    assert err.field == field
    msg = str(err)
    assert msg.startswith(f"data/foo.yaml: field '{field}': ")
    for word in words:
        assert word in msg


@pytest.mark.parametrize("missing", ["name", "shape", "size_m", "mass_kg", "friction"])
def test_missing_required_field(missing: str) -> None:
    d = {k: v for k, v in GOOD.items() if k != missing}
    with pytest.raises(ObjectSpecError) as info:
        object_from_dict(d)
    assert info.value.field == missing
    assert str(info.value).startswith(f"<dict>: field '{missing}': missing; required fields: ")


def test_shape_message_reads_exactly() -> None:
    with pytest.raises(ObjectSpecError) as info:
        object_from_dict({**GOOD, "shape": "cube"}, source="data/foo.yaml")
    assert str(info.value) == (
        "data/foo.yaml: field 'shape': 'cube' is not allowed; allowed: box, cylinder, sphere"
    )


def test_not_a_mapping() -> None:
    with pytest.raises(ObjectSpecError) as info:
        object_from_dict([1, 2, 3])  # type: ignore[arg-type]
    assert info.value.field is None and "expected a mapping" in str(info.value)


def test_direct_construction_is_validated() -> None:
    with pytest.raises(ObjectSpecError):
        ObjectSpec(name="x", shape="cone", size_m=(0.1,), mass_kg=1.0, friction=0.5)


# -- files ----------------------------------------------------------------------------------------
def test_broken_yaml_names_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text("name: mug\nshape: [cylinder\nmass_kg: 0.2\n")
    with pytest.raises(ObjectSpecError) as info:
        load_object_file(path)
    msg = str(info.value)
    assert str(path) in msg and "YAML does not parse" in msg and "line" in msg


def test_yaml_not_a_mapping_names_file(tmp_path: Path) -> None:
    path = tmp_path / "list.yaml"
    path.write_text("- a\n- b\n")
    with pytest.raises(ObjectSpecError) as info:
        load_object_file(path)
    assert str(path) in str(info.value) and "mapping" in str(info.value)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ObjectSpecError) as info:
        load_object_file(tmp_path / "nope.yaml")
    assert "file not found" in str(info.value)


def test_catalog_duplicate_names_rejected(tmp_path: Path) -> None:
    path = tmp_path / "cat.yaml"
    path.write_text(yaml.safe_dump({"objects": [GOOD, {**GOOD, "name": "Mug"}]}))
    with pytest.raises(ObjectSpecError) as info:
        load_catalog(path)
    assert info.value.field == "name" and "duplicate" in str(info.value)
    assert "objects[1]" in str(info.value)


def test_catalog_entry_error_names_entry(tmp_path: Path) -> None:
    path = tmp_path / "cat.yaml"
    path.write_text(yaml.safe_dump({"objects": [GOOD, {**GOOD, "name": "b", "friction": 3}]}))
    with pytest.raises(ObjectSpecError) as info:
        load_catalog(path)
    assert str(path) in info.value.source and "objects[1]" in info.value.source
    assert info.value.field == "friction"


def test_load_objects_folder(tmp_path: Path) -> None:
    (tmp_path / "a_good.yaml").write_text(MUG_YAML)
    (tmp_path / "b_broken.yml").write_text(MUG_YAML.replace("cylinder ", "cube "))
    (tmp_path / "notes.txt").write_text("ignored")
    specs, errors = load_objects(tmp_path)
    assert [s.name for s in specs] == ["mug"]
    assert len(errors) == 1
    assert "b_broken.yml" in str(errors[0]) and errors[0].field == "shape"


def test_load_objects_catalog_and_single_file(tmp_path: Path) -> None:
    specs, errors = load_objects(paths.CATALOG)
    assert len(specs) == 55 and errors == []
    broken = tmp_path / "x.yaml"
    broken.write_text("name: x\n")
    specs, errors = load_objects(broken)
    assert specs == [] and errors[0].field == "shape"


# -- resolving names ------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "text", ["tennis_ball", "Tennis Ball", "TENNIS-BALL", "  tennis ball ", "tennis - ball"]
)
def test_resolve_by_name(catalog: dict[str, ObjectSpec], text: str) -> None:
    assert resolve_object(text, catalog) is catalog["tennis_ball"]


def test_resolve_default_catalog() -> None:
    assert resolve_object("Paper cup water").name == "paper_cup_water"


def test_resolve_typo_suggests(catalog: dict[str, ObjectSpec]) -> None:
    with pytest.raises(UnknownObjectError) as info:
        resolve_object("tenis bal", catalog)
    err = info.value
    assert isinstance(err, KeyError)
    assert err.name == "tenis bal"
    assert err.suggestions[0] == "tennis_ball" and len(err.suggestions) <= 5
    assert str(err).startswith("unknown object 'tenis bal'; closest catalog names: tennis_ball")


def test_resolve_mugg_suggests_mug() -> None:
    small = {s.name: s for s in (object_from_dict(GOOD), object_from_dict({**GOOD, "name": "jug"}))}
    with pytest.raises(UnknownObjectError) as info:
        resolve_object("mugg", small)
    assert info.value.suggestions[0] == "mug"
    assert str(info.value).startswith("unknown object 'mugg'; closest catalog names: mug")


def test_resolve_yaml_path_that_does_not_exist(tmp_path: Path) -> None:
    with pytest.raises(ObjectSpecError) as info:
        resolve_object(str(tmp_path / "missing.yaml"))
    assert "missing.yaml" in str(info.value)


def _bad_object(_):
    d = {"name": "Bad Name!", "shape": "box", "size_m": [0.05] * 3, "mass_kg": 0.1, "friction": 0.5}
    return object_from_dict(d)


def test_a_bad_object_error_raised_in_a_worker_reaches_the_caller_whole():
    # a benchmark runs its pickups in worker processes: the error comes back by pickling, and
    # an exception that cannot be rebuilt broke the pool instead ("failed to un-serialize")
    import pickle

    from joblib import Parallel, delayed

    from hinst.perception import LocateError
    from hinst.tasks.graph_file import GraphFileError

    for err in (
        ObjectSpecError("objects.yaml", "mass_kg", "must be > 0"),
        LocateError(3, "no pixels of it in the frame"),
        GraphFileError("graph.yaml", 7, "unknown node"),
    ):
        back = pickle.loads(pickle.dumps(err))
        assert type(back) is type(err) and str(back) == str(err)
        assert back.__dict__ == err.__dict__
    with pytest.raises(ObjectSpecError, match="field 'name'") as info:
        Parallel(n_jobs=2)(delayed(_bad_object)(k) for k in range(2))
    assert info.value.field == "name"
