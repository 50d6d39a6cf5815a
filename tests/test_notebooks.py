"""The quick reproduction: every numbered notebook runs and writes its figures."""

from __future__ import annotations

import pytest

from hinst import paths
from hinst.reproduce import notebooks, run_notebooks

pytestmark = pytest.mark.notebooks


def test_every_notebook_runs_quick_and_writes_figures(tmp_path):
    runs = run_notebooks(quick=True, figures_dir=tmp_path, log=lambda *_: None)
    assert [r.notebook for r in runs] == notebooks()
    for r in runs:
        assert r.ok, f"{r.notebook.name}: {r.error} (executed copy: {r.executed})"
        assert r.new_figures, f"{r.notebook.name} wrote no figure"
        assert all(p.stat().st_size > 5000 for p in r.new_figures)
    assert any(p.name == "fig3b_typical_signals.png" for p in tmp_path.iterdir())


def test_notebooks_are_thin():
    import json

    for nb in notebooks():
        cells = json.loads(nb.read_text())["cells"]
        code = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "code")
        assert "\ndef " not in "\n" + code and "\nclass " not in "\n" + code, nb.name
        assert any("parameters" in c["metadata"].get("tags", []) for c in cells), nb.name
    assert paths.NOTEBOOKS.is_dir()
