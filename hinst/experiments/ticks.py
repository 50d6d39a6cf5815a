"""The 50 Hz task loop shared by the episodes: tick until a time is up or a command says so."""

from __future__ import annotations


class TickLoop:
    """Mixin: needs ``self.config.tick_s`` and ``self._step_tick(phase) -> command``."""

    def _wait(self, phase, duration_s: float, until=None):
        """Tick in ``phase`` for ``duration_s`` (at least one tick), or until ``until(cmd)``."""
        cmd = None
        for _ in range(max(1, round(duration_s / self.config.tick_s))):
            cmd = self._step_tick(phase)
            if until is not None and until(cmd):
                break
        return cmd
