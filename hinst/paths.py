"""Every project folder in one place.

The repository root is found from this file; ``HINST_ROOT`` overrides it (useful when the package
is installed somewhere else but should read and write a checkout's folders).
"""

from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(os.environ.get("HINST_ROOT", Path(__file__).resolve().parent.parent))
DATA = ROOT / "data"
FIGURES = ROOT / "figures"
NOTEBOOKS = ROOT / "notebooks"
RESULTS = ROOT / "results"  # long runs and caches; not committed
EXECUTED = NOTEBOOKS / "executed"  # the last full run's executed notebooks (committed)
CATALOG = DATA / "objects.yaml"
NEW_OBJECTS = DATA / "new_objects"  # held-out objects for the generalisation test
NEW_OBJECT_BATCHES = DATA / "new_objects_batches.yaml"  # when each held-out object was written
PRACTICE_OBJECTS = DATA / "practice_objects.yaml"  # the tongs teaching and practice objects
THRESHOLDS = DATA / "thresholds.json"
HANDS = DATA / "hands"


def ensure(path: Path) -> Path:
    """Create ``path`` (a folder) if needed and return it."""
    path.mkdir(parents=True, exist_ok=True)
    return path
