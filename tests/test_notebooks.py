"""The quick reproduction: every numbered notebook runs, writes its figures and its headline
values, and those values lie in bands wide enough for the quick runs' few trials but narrow
enough to catch a broken sensor, controller, grasp or planner."""

from __future__ import annotations

import json

import pytest

from hinst import paths
from hinst.reproduce import notebooks, run_notebooks

pytestmark = pytest.mark.notebooks


def _v(values, key):
    return values[key]["value"]


def _signals(v):
    s = _v(v, "signals")
    assert v["signals"]["slip_past_uthresh2"], v["signals"]["text"]
    assert s["contact"]["interface_v"] > 0 and s["contact"]["pressure_v"] > 0
    assert s["disengage"]["interface_v"] < 0 and s["disengage"]["pressure_v"] < 0
    assert abs(s["maintain"]["interface_v"]) < s["slip"]["interface_v"] / 5


def _calibration(v):
    assert v["thresholds"]["above_3_sigma"]
    assert v["thresholds"]["time_to_threshold_s"]["pressure"] <= 0.2


def _pickup(v):
    hinst, fixed = _v(v, "hinst_success"), _v(v, "fixed_success")
    assert hinst >= 0.5 and hinst >= fixed, (hinst, fixed)
    assert 3.0 <= _v(v, "hinst_time") <= 12.0
    assert _v(v, "success_by_grasp")  # at least one grasp type was used and reported
    assert "balloon" in _v(v, "out_of_reach")  # 24 cm: wider than the hand opens


def _comparison(v):
    assert _v(v, "romano_success") >= 0.3
    assert 0.0 <= _v(v, "crushing")["hinst"] <= 0.1
    assert _v(v, "faults")["dead_sensor"] >= 0.3
    assert _v(v, "new_objects")["hinst"]["value"] >= 0.3


def _tongs(v):
    ends = _v(v, "tongs_runs")
    assert ends["opens too little (paper: failed to release)"] == "not_released"
    assert ends["opens fully (paper: tongs dropped)"] == "tongs_dropped"


def _teaching(v):
    assert _v(v, "vht")[0] >= 0.5 and _v(v, "vt")[0] >= 0.0
    assert _v(v, "vht")[1] >= _v(v, "vt")[1] - 0.34


def _practice(v):
    assert _v(v, "vhp_after_vht")[0] >= 0.5
    # a VT skill holds no interaction experience: VHP after VT cannot pick through the tongs
    assert _v(v, "vhp_after_vt")[1] <= 0.2 < _v(v, "vhp_after_vht")[1]


def _service(v):
    assert _v(v, "planner") >= 0.9
    assert _v(v, "service")  # every command was run in the room


BANDS = {
    "01": _signals,
    "02": _calibration,
    "03": _pickup,
    "04": _comparison,
    "05": _tongs,
    "06": _teaching,
    "07": _practice,
    "08": _service,
}


def _params():
    """Each notebook; 03 and 04 in one xdist group (``--dist loadgroup``): they share the quick
    catalog study, which 04 then reads from disk instead of running it again beside 03."""
    for nb in notebooks():
        marks = [pytest.mark.xdist_group("catalog")] if nb.stem[:2] in ("03", "04") else []
        yield pytest.param(nb, marks=marks, id=nb.stem)


@pytest.mark.parametrize("notebook", list(_params()))
def test_notebook_runs_quick_and_its_values_lie_in_bands(notebook, tmp_path):
    (run,) = run_notebooks(
        quick=True, only=[notebook.stem], figures_dir=tmp_path, log=lambda *_: None
    )
    assert run.ok, f"{notebook.name}: {run.error} (executed copy: {run.executed})"
    assert any(p.suffix == ".png" for p in run.new_figures), f"{notebook.name} wrote no figure"
    nn = notebook.stem[:2]
    doc = json.loads((tmp_path / "values" / f"{nn}.json").read_text())
    assert doc["quick"] is True and doc["notebook"] == nn
    BANDS[nn](doc["values"])


def test_every_notebook_has_bands_and_every_paper_row_a_notebook():
    from hinst.report import load_paper

    nns = {nb.stem[:2] for nb in notebooks()}
    assert nns == set(BANDS)
    assert {r.notebook for r in load_paper()} <= nns


def test_notebooks_are_thin():
    for nb in notebooks():
        cells = json.loads(nb.read_text())["cells"]
        code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        assert "\ndef " not in "\n" + code and "\nclass " not in "\n" + code, nb.name
        assert any("parameters" in c["metadata"].get("tags", []) for c in cells), nb.name
    assert paths.NOTEBOOKS.is_dir()
