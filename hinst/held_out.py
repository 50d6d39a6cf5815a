"""The held-out objects' batches: when each object of ``data/new_objects/`` was written and how
it was first run (``data/new_objects_batches.yaml``).

A success rate over objects the project has since looked at while it changed its grasp rules
is not a test on unseen objects any more; one over a batch first run after the code it tests,
and not looked at since, is. :func:`load_batches` reads the record and checks it against the
held-out folder: every object in exactly one batch, no batch naming an object that is not
there.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from hinst import paths
from hinst.objects import ObjectSpecError, load_objects

__all__ = ["HeldOutBatch", "load_batches"]

_FIELDS = ("name", "written", "first_run", "note", "objects")


@dataclass(frozen=True)
class HeldOutBatch:
    name: str
    written: str  # ISO date
    first_run: str  # what first ran it
    note: str  # what was done with its objects since
    objects: tuple[str, ...]


def load_batches(
    path: str | Path | None = None, objects: list[str] | None = None
) -> list[HeldOutBatch]:
    """The batches in ``path`` (default: the project's record), checked against ``objects``
    (default: the names in ``data/new_objects/``). Raises :class:`ObjectSpecError` naming the
    file, the field and what is wrong."""
    path = Path(path or paths.NEW_OBJECT_BATCHES)
    if not path.exists():
        raise ObjectSpecError(str(path), None, "no such file")
    try:
        doc = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise ObjectSpecError(str(path), None, f"not valid YAML: {e}") from None
    rows = doc.get("batches") if isinstance(doc, dict) else None
    if not isinstance(rows, list) or not rows:
        raise ObjectSpecError(str(path), "batches", "a non-empty list of batches is required")
    if objects is None:
        objects = [s.name for s in load_objects(paths.NEW_OBJECTS)[0]]
    batches, seen = [], {}
    for i, row in enumerate(rows):
        where = f"batches[{i}]"
        if not isinstance(row, dict):
            raise ObjectSpecError(str(path), where, "each batch is a mapping")
        missing = [f for f in _FIELDS if f not in row]
        if missing:
            raise ObjectSpecError(
                str(path), f"{where}.{missing[0]}", f"missing; each batch has {', '.join(_FIELDS)}"
            )
        names = row["objects"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            raise ObjectSpecError(str(path), f"{where}.objects", "a list of object names")
        for n in names:
            if n in seen:
                raise ObjectSpecError(
                    str(path), f"{where}.objects", f"'{n}' is already in batch {seen[n]}"
                )
            seen[n] = row["name"]
        batches.append(
            HeldOutBatch(
                name=str(row["name"]),
                written=str(row["written"]),
                first_run=str(row["first_run"]),
                note=str(row["note"]),
                objects=tuple(names),
            )
        )
    unknown = sorted(set(seen) - set(objects))
    if unknown:
        raise ObjectSpecError(
            str(path), "objects", f"not in the held-out objects: {', '.join(unknown)}"
        )
    left_out = sorted(set(objects) - set(seen))
    if left_out:
        raise ObjectSpecError(
            str(path), "objects", f"in no batch (add them to one): {', '.join(left_out)}"
        )
    return batches
