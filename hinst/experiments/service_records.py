"""What the room reports of a plan it carries out: each primitive call's report, and the whole
plan's (:mod:`hinst.experiments.service`)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class StepReport:
    """One primitive call of a plan and how it went. ``simulated`` is False when the room does
    not simulate it (then it is never a success)."""

    call: str
    success: bool
    detail: str = ""
    t_s: float = 0.0
    simulated: bool = True
    primitive: str = ""
    object: str | None = None

    def __post_init__(self) -> None:
        if not self.simulated:
            self.success = False

    def to_dict(self) -> dict:
        return {
            "primitive": self.primitive or self.call.split("(")[0],
            "object": self.object,
            "call": self.call,
            "ok": bool(self.success),
            "simulated": self.simulated,
            "detail": self.detail,
            "t_s": self.t_s,
        }


def not_in_room(call: str, name: str) -> StepReport:
    """A step on something this room does not hold: reported, not simulated, never ok."""
    return StepReport(call, False, f"{name} is not in this room: not simulated", simulated=False)


@dataclass
class ServiceResult:
    command: str
    steps: list[StepReport] = field(default_factory=list)
    delivered: list[str] = field(default_factory=list)
    traces: dict[str, object] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        return all(s.success for s in self.steps)

    def to_dict(self) -> dict:
        return {
            "command": self.command,
            "success": self.success,
            "delivered": self.delivered,
            "simulated_steps": sum(s.simulated for s in self.steps),
            "steps": [s.to_dict() for s in self.steps],
        }
