"""hinst report: the README's results table from stored values, and --check."""

import json

import pytest

from hinst.cli import main
from hinst.experiments.headlines import rate
from hinst.report import (
    BEGIN,
    END,
    PaperRow,
    ReportError,
    load_values,
    results_table,
    save_values,
    update_readme,
)

ROWS = [
    PaperRow("hinst_success", "pickup, Hinst", "97.2 %", "03"),
    PaperRow("vt", "teaching, VT", "80 / 60 / 20 %", "06"),
]


def test_rate_text_and_interval():
    r = rate(45, 50)
    assert r["value"] == pytest.approx(0.9) and r["n"] == 50
    lo, hi = r["ci95"]
    assert lo < 0.9 < hi and hi - lo < 0.25
    assert r["text"].startswith("90.0 % (95 % CI")


def test_table_takes_each_row_from_its_notebooks_values(tmp_path):
    save_values(tmp_path, "03", {"hinst_success": rate(45, 50)}, quick=False)
    table = results_table(ROWS, load_values(tmp_path))
    lines = table.splitlines()
    assert "90.0 %" in lines[2] and "97.2 %" in lines[2]
    assert "not run yet" in lines[3]  # notebook 06 stored nothing


def test_quick_values_never_reach_the_readme(tmp_path):
    save_values(tmp_path, "03", {"hinst_success": rate(1, 2)}, quick=True)
    with pytest.raises(ReportError, match="quick run"):
        load_values(tmp_path)


def test_a_value_without_text_is_refused(tmp_path):
    with pytest.raises(ReportError, match="'x'"):
        save_values(tmp_path, "03", {"x": {"value": 1}}, quick=False)


def test_update_and_check_the_readme(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"# title\n\n{BEGIN}\nold table\n{END}\n\nmore text\n")
    changed, msg = update_readme(readme, "| new |", check=True)
    assert changed and "differs" in msg and "old table" in readme.read_text()
    changed, _ = update_readme(readme, "| new |")
    text = readme.read_text()
    assert changed and "| new |" in text and "old table" not in text and "more text" in text
    assert update_readme(readme, "| new |", check=True)[0] is False


def test_cli_check_exit_codes(tmp_path, capsys):
    figs = tmp_path / "figs"
    save_values(figs, "03", {"hinst_success": rate(9, 10)}, quick=False)
    readme = tmp_path / "README.md"
    readme.write_text(f"{BEGIN}\n{END}\n")
    args = ["report", "--figures", str(figs), "--readme", str(readme)]
    assert main([*args, "--check"]) == 1
    assert main(args) == 0
    assert main([*args, "--check"]) == 0
    assert "90.0 %" in readme.read_text()
    readme.write_text("no markers\n")
    assert main(args) == 2
    assert "markers" in capsys.readouterr().err
    doc = json.loads((figs / "values" / "03.json").read_text())
    doc["quick"] = True
    (figs / "values" / "03.json").write_text(json.dumps(doc))
    readme.write_text(f"{BEGIN}\n{END}\n")
    assert main(args) == 2


def test_a_missing_or_empty_values_folder_is_refused(tmp_path):
    with pytest.raises(ReportError, match="no such folder") as e:
        load_values(tmp_path / "nowhere")
    assert str(tmp_path / "nowhere" / "values") in str(e.value)
    (tmp_path / "figs" / "values").mkdir(parents=True)
    with pytest.raises(ReportError, match=r"no values files \(NN.json\)"):
        load_values(tmp_path / "figs")


def test_cli_names_the_folder_it_read_and_refuses_a_missing_one(tmp_path, capsys):
    figs = tmp_path / "figs"
    save_values(figs, "03", {"hinst_success": rate(9, 10)}, quick=False)
    readme = tmp_path / "README.md"
    readme.write_text(f"{BEGIN}\nold table\n{END}\n")
    assert main(["report", "--figures", str(figs), "--readme", str(readme)]) == 0
    assert f"rewritten from {figs / 'values'}/" in capsys.readouterr().out
    readme.write_text(f"{BEGIN}\nold table\n{END}\n")
    missing = tmp_path / "nonexistent"
    assert main(["report", "--figures", str(missing), "--readme", str(readme)]) == 2
    err = capsys.readouterr().err
    assert str(missing / "values") in err and "Traceback" not in err
    assert "old table" in readme.read_text()  # left alone, not rewritten to "not run yet"


def test_cli_names_a_missing_readme(tmp_path, capsys):
    figs = tmp_path / "figs"
    save_values(figs, "03", {"hinst_success": rate(9, 10)}, quick=False)
    missing = tmp_path / "nowhere" / "README.md"
    args = ["report", "--figures", str(figs), "--readme", str(missing), "--check"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert str(missing) in err and "cannot read the README" in err
