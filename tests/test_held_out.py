"""The held-out objects' batches (data/new_objects_batches.yaml): the record covers every
held-out object once, bad records are refused with the file and field named, and the success
is split batch by batch, objects out of reach left out."""

import pandas as pd
import pytest

from hinst.experiments.analysis import success_by_batch
from hinst.experiments.headlines import held_out_batch_values
from hinst.held_out import HeldOutBatch, load_batches
from hinst.objects import ObjectSpecError, load_objects
from hinst.paths import NEW_OBJECTS


def test_every_held_out_object_file_loads():
    # a file that does not parse is refused by the held-out study (its first error is raised)
    specs, errors = load_objects(NEW_OBJECTS)
    assert errors == [] and len(specs) == len(list(NEW_OBJECTS.glob("*.yaml")))


def test_the_project_record_puts_every_held_out_object_in_exactly_one_batch():
    batches = load_batches()
    names = [n for b in batches for n in b.objects]
    assert sorted(names) == sorted(s.name for s in load_objects(NEW_OBJECTS)[0])
    assert len(names) == len(set(names))
    assert [b.name for b in batches] == [str(k) for k in range(1, len(batches) + 1)]  # in order


def _write(tmp_path, text: str):
    p = tmp_path / "batches.yaml"
    p.write_text(text)
    return p


_ROW = '  - {{name: "{n}", written: "2026-12-18", first_run: x, note: y, objects: {o}}}\n'


@pytest.mark.parametrize(
    ("rows", "field", "says"),
    [
        (
            _ROW.format(n=1, o="[a, b]") + _ROW.format(n=2, o="[b, c]"),
            "batches[1].objects",
            "'b' is already in batch 1",
        ),
        (_ROW.format(n=1, o="[a, b, c, d]"), "objects", "not in the held-out objects: d"),
        (_ROW.format(n=1, o="[a, b]"), "objects", "in no batch (add them to one): c"),
        ('  - {name: "1", objects: [a, b, c]}\n', "batches[0].written", "missing"),
        (
            "  - {name: 1, written: x, first_run: x, note: y, objects: a}\n",
            "batches[0].objects",
            "a list of object names",
        ),
    ],
)
def test_a_bad_batch_record_names_the_file_and_the_field(tmp_path, rows, field, says):
    path = _write(tmp_path, "batches:\n" + rows)
    with pytest.raises(ObjectSpecError) as e:
        load_batches(path, objects=["a", "b", "c"])
    assert e.value.field == field and says in e.value.problem
    assert str(path) in str(e.value)


def test_a_missing_batch_record_is_named(tmp_path):
    with pytest.raises(ObjectSpecError, match="no such file"):
        load_batches(tmp_path / "none.yaml", objects=[])


def test_the_held_out_success_is_split_by_batch_within_reach():
    batches = [
        HeldOutBatch("1", "2026-12-17", "x", "y", ("mug", "foam_ball")),
        HeldOutBatch("2", "2026-12-18", "x", "y", ("die",)),
        HeldOutBatch("3", "2026-12-18", "x", "y", ("walnut",)),  # not run (a quick run's subset)
    ]
    rows = [
        # object, controller, success, out of reach
        *[("mug", "hinst", k < 3, "") for k in range(4)],
        *[("mug", "fixed", k < 1, "") for k in range(4)],
        *[("foam_ball", "hinst", False, "too wide") for _ in range(4)],  # left out
        *[("die", "hinst", True, "") for _ in range(2)],
        *[("die", "fixed", False, "") for _ in range(2)],
    ]
    table = pd.DataFrame(rows, columns=["object", "controller", "success", "out_of_reach"])
    by = success_by_batch(table, batches)
    assert list(by.index) == ["1", "2", "3"] and by.loc["3", "objects"] == 0
    assert by.loc["1", "objects"] == 1 and by.loc["1", "hinst trials"] == 4
    assert by.loc["1", "hinst"] == pytest.approx(0.75) and by.loc["1", "fixed"] == 0.25
    assert by.loc["2", "hinst"] == 1.0 and by.loc["2", "hinst lo"] < 1.0
    v = held_out_batch_values(by, batches)["new_objects_by_batch"]
    assert v["value"]["1"]["hinst"]["n"] == 4 and v["value"]["2"]["fixed"] == 0.0
    assert "batch 2 (2026-12-18, 1 objects within reach): Hinst 100.0 %" in v["text"]
    assert "batch 3: no trials" in v["text"] and v["value"]["3"]["hinst"]["n"] == 0

    from hinst.plots import fig_held_out_batches

    ax = fig_held_out_batches(by, batches).axes[0]
    heights = sorted(round(b.get_height()) for b in ax.patches if b.get_height() == b.get_height())
    assert heights == [0, 25, 75, 100]
