"""One-object learning: threshold calibration from four paper-cup pickups (paper "Grasping
Experiment", Fig. S5).

(Filled in below: the thresholds file; the SVM estimator and the learning procedure follow.)
"""

from __future__ import annotations

import json
from pathlib import Path

from hinst import paths
from hinst.cognition import Thresholds

THRESHOLDS_VERSION = 1


class ThresholdFileError(ValueError):
    """The thresholds file is missing or unreadable; the message says how to regenerate it."""


def load_thresholds(path: str | Path | None = None) -> Thresholds:
    """Read Uthresh1 / Uthresh2 from ``path`` (default ``data/thresholds.json``)."""
    path = Path(path) if path is not None else paths.THRESHOLDS
    fix = "regenerate it with `hinst calibrate`"
    if not path.exists():
        raise ThresholdFileError(f"{path}: no thresholds file; {fix}")
    try:
        d = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ThresholdFileError(f"{path}: not readable as JSON ({e}); {fix}") from e
    if not isinstance(d, dict):
        raise ThresholdFileError(f"{path}: expected a JSON object; {fix}")
    if d.get("version") != THRESHOLDS_VERSION:
        raise ThresholdFileError(
            f"{path}: field 'version' is {d.get('version')!r}, this hinst reads version "
            f"{THRESHOLDS_VERSION}; {fix}"
        )
    try:
        return Thresholds(
            pressure_v=float(d["pressure_threshold_v"]),
            interface_v=float(d["interface_threshold_v"]),
        )
    except KeyError as e:
        raise ThresholdFileError(f"{path}: field {e} is missing; {fix}") from e
    except (TypeError, ValueError) as e:
        raise ThresholdFileError(f"{path}: {e}; {fix}") from e
