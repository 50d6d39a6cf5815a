"""Generated URDF text written once to a temp file named by its hash (pybullet loads files)."""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path


def cached_urdf(text: str, stem: str) -> Path:
    """The path of a file holding ``text``; written atomically the first time it is asked for."""
    digest = hashlib.sha1(text.encode()).hexdigest()[:12]
    path = Path(tempfile.gettempdir()) / f"{stem}_{digest}.urdf"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text)
        tmp.replace(path)
    return path
