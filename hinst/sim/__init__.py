"""Everything that imports pybullet lives in this package, and nothing outside it does.

pybullet prints its build time on import, straight to the C-level streams; importing it here
with file descriptors 1 and 2 silenced keeps the command's output clean.
"""

from __future__ import annotations

import ctypes
import os
import sys


def _quiet_import_pybullet() -> None:
    if "pybullet" in sys.modules:
        return
    sys.stdout.flush()
    sys.stderr.flush()
    saved = (os.dup(1), os.dup(2))
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        import pybullet  # noqa: F401

        try:
            ctypes.CDLL(None).fflush(None)
        except (OSError, AttributeError):
            pass
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        os.close(saved[0])
        os.close(saved[1])
        os.close(devnull)


_quiet_import_pybullet()
