"""The README's results table, built from the values the notebooks' last full run stored.

Each notebook ends by writing its headline values to ``<figures>/values/<NN>.json``
(:func:`save_values`): for every key a ``text`` (what the table shows) and, where it is a number,
the ``value`` with its trial count ``n`` and 95 % interval. The paper's numbers live once, in
``data/paper.yaml``. ``hinst report`` writes the table between the README's markers
(:data:`BEGIN`, :data:`END`); ``hinst report --check`` exits non-zero when the README differs
from what the stored values give. Quick runs are refused: their values never reach the README.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from hinst import paths
from hinst.atomic import write_atomic

__all__ = [
    "BEGIN",
    "END",
    "PaperRow",
    "ReportError",
    "load_paper",
    "load_values",
    "results_table",
    "save_values",
    "update_readme",
    "values_folder",
]

BEGIN = "<!-- results:begin (hinst report writes this table; do not edit by hand) -->"
END = "<!-- results:end -->"
VALUES_DIR = "values"


class ReportError(ValueError):
    """Missing or malformed report input: the message names the file and the problem."""


@dataclass(frozen=True)
class PaperRow:
    key: str
    what: str
    paper: str
    notebook: str


def save_values(figures_dir: str | Path, notebook: str, values: dict, quick: bool) -> Path:
    """Write a notebook's headline values (``{key: entry}``, each entry with a ``text``)."""
    for key, entry in values.items():
        if not isinstance(entry, dict) or not isinstance(entry.get("text"), str):
            raise ReportError(f"notebook {notebook}, value {key!r}: needs a dict with a 'text'")
    out = paths.ensure(Path(figures_dir) / VALUES_DIR) / f"{notebook}.json"
    doc = {"notebook": notebook, "quick": bool(quick), "values": values}
    write_atomic(out, json.dumps(doc, indent=2, sort_keys=True, default=_jsonable) + "\n")
    return out


def _jsonable(x):
    if hasattr(x, "item"):  # numpy scalars
        return x.item()
    raise TypeError(f"not JSON: {type(x).__name__}")


def values_folder(figures_dir: str | Path | None = None) -> Path:
    """The folder the values are read from: ``<figures_dir>/values`` (default ``figures/``)."""
    return Path(figures_dir or paths.FIGURES) / VALUES_DIR


def load_values(figures_dir: str | Path | None = None) -> dict[str, dict[str, dict]]:
    """``{notebook: {key: entry}}`` from every ``values/*.json`` under ``figures_dir``; a missing
    folder, or one with no values files, raises :class:`ReportError` (the table would read
    "not run yet" in every row)."""
    folder = values_folder(figures_dir)
    if not folder.is_dir():
        raise ReportError(
            f"{folder}: no such folder; the values are stored there by a full run (hinst reproduce)"
        )
    files = sorted(folder.glob("*.json"))
    if not files:
        raise ReportError(
            f"{folder}: no values files (NN.json) in it; they are stored by a full run "
            "(hinst reproduce)"
        )
    found: dict[str, dict[str, dict]] = {}
    for f in files:
        try:
            doc = json.loads(f.read_text(encoding="utf-8"))
        except json.JSONDecodeError as e:
            raise ReportError(f"{f}: not valid JSON ({e})") from None
        if doc.get("quick"):
            raise ReportError(f"{f}: written by a quick run; the README takes full runs only")
        found[str(doc.get("notebook", f.stem))] = doc.get("values", {})
    return found


def load_paper(path: str | Path | None = None) -> list[PaperRow]:
    import yaml

    p = Path(path or paths.DATA / "paper.yaml")
    try:
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as e:
        raise ReportError(f"{p}: cannot read ({e})") from None
    rows = []
    for i, r in enumerate((doc or {}).get("rows", [])):
        missing = [f for f in ("key", "what", "paper", "notebook") if f not in r]
        if missing:
            raise ReportError(f"{p}: row {i}: missing field(s) {', '.join(missing)}")
        rows.append(PaperRow(str(r["key"]), str(r["what"]), str(r["paper"]), str(r["notebook"])))
    return rows


def results_table(rows: list[PaperRow], values: dict[str, dict[str, dict]]) -> str:
    """The markdown table: what, the paper, this reproduction (from ``values``), how to run it."""
    lines = [
        "| what | paper | this reproduction | notebook |",
        "|---|---|---|---|",
    ]
    for r in rows:
        entry = values.get(r.notebook, {}).get(r.key)
        ours = entry["text"] if entry else "not run yet (no stored value)"
        run = f"`hinst reproduce --only {r.notebook}`"
        lines.append(f"| {r.what} | {r.paper} | {_cell(ours)} | {run} |")
    return "\n".join(lines)


def _cell(text: str) -> str:
    return text.replace("|", "/").replace("\n", " ")


def update_readme(
    readme: str | Path | None = None,
    table: str | None = None,
    check: bool = False,
    figures_dir: str | Path | None = None,
) -> tuple[bool, str]:
    """Put ``table`` (default: built from the values under ``figures_dir``) between the README's
    markers. Returns (changed, message); with ``check`` the file is left alone. ``figures_dir``
    is the folder the message names as the table's source."""
    p = Path(readme or paths.ROOT / "README.md")
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as e:
        raise ReportError(f"{p}: cannot read the README ({e.strerror or e})") from None
    if BEGIN not in text or END not in text:
        raise ReportError(f"{p}: the markers are missing; add the lines\n{BEGIN}\n{END}")
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    if table is None:
        table = results_table(load_paper(), load_values(figures_dir))
    new = f"{head}{BEGIN}\n{table}\n{END}{tail}"
    if new == text:
        return False, f"{p}: the results table matches the stored values"
    if check:
        return True, f"{p}: the results table differs from the stored values; run hinst report"
    write_atomic(p, new)
    return True, f"{p}: results table rewritten from {values_folder(figures_dir)}/"
