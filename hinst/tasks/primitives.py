"""Primitive calls of the action model library, as the task planner emits them.

Paper: Experimental Section, "Task Planning and Task Graph" (verbs are "planned as a set of action
primitives from the action model library") and section 2.1 (the library holds visual locating,
object picking, approaching, hand movement, and skills learned by one-shot teaching); SPEC 1, 8.

A primitive call is plain data (:class:`PrimitiveCall`): a name and up to four slots. The planner
never runs code it was given; a call from the graph, an LLM or a human is checked here against the
known names, signatures and the graph's objects (:func:`validate_call`).

Signatures (``source`` is kept in :attr:`PrimitiveCall.object`, ``person`` in
:attr:`PrimitiveCall.target`, ``question`` in :attr:`PrimitiveCall.text`)::

    visual_locate(object)            approach(target)        move_hand(target)
    pick(object, tool=None)          place(object, target, tool=None)
    pour(source, target)             hand_over(object, person, tool=None)
    ask_human(question)              skill:NAME(object, tool=None)   # a learned skill

``tool`` on ``place``/``hand_over`` says the object is released from a held tool (the tool stays
in the hand, SPEC 4 "Release"). The pick's shape class (lump, cup, flat) is decided at run time by
visual locating, not here.

Call templates, as written in ``data/task_graph.yaml`` and typed by a human, use the same syntax
with ``$placeholders`` for the planner's bindings: ``pick($object, tool=$tool)``,
``pour($source, $target)``, ``ask_human("Which cup?")``.
"""

from __future__ import annotations

import json
import re
from collections.abc import Collection, Mapping
from dataclasses import dataclass

#: Each primitive's parameters in positional order.
PRIMITIVES: dict[str, tuple[str, ...]] = {
    "visual_locate": ("object",),
    "approach": ("target",),
    "pick": ("object", "tool"),
    "move_hand": ("target",),
    "place": ("object", "target", "tool"),
    "pour": ("source", "target"),
    "hand_over": ("object", "person", "tool"),
    "ask_human": ("question",),
}
#: Parameters that must be given.
REQUIRED: dict[str, tuple[str, ...]] = {
    "visual_locate": ("object",),
    "approach": ("target",),
    "pick": ("object",),
    "move_hand": ("target",),
    "place": ("object", "target"),
    "pour": ("source", "target"),
    "hand_over": ("object", "person"),
    "ask_human": ("question",),
}
SKILL_PREFIX = "skill:"
SKILL_PARAMS: tuple[str, ...] = ("object", "tool")
#: Which :class:`PrimitiveCall` field holds each parameter.
FIELD_OF: dict[str, str] = {
    "object": "object",
    "source": "object",
    "tool": "tool",
    "target": "target",
    "person": "target",
    "question": "text",
}
#: Placeholders a template may use; the planner binds them (see ``hinst.tasks.planner``).
PLACEHOLDERS: tuple[str, ...] = (
    "object",
    "tool",
    "target",
    "source",
    "person",
    "surface",
    "home",
)
#: Primitives that take hold of their ``object`` (they trigger ``before`` tasks and tools).
GRASPING = ("pick",)
#: Primitives that need their object in the hand and let go of it.
RELEASING = ("place", "hand_over")

NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
_CALL_RE = re.compile(r"^\s*((?:skill:)?[a-z][a-z0-9_]*)\s*\((.*)\)\s*$", re.DOTALL)
_KEY_RE = re.compile(r"^([a-z_]+)\s*=\s*(.*)$", re.DOTALL)


def is_skill(name: str) -> bool:
    """True for a learned-skill call name such as ``skill:tongs_pick``."""
    return name.startswith(SKILL_PREFIX) and bool(NAME_RE.match(name[len(SKILL_PREFIX) :]))


def params_of(name: str) -> tuple[str, ...]:
    """The parameters of primitive ``name`` (a skill takes ``object, tool``)."""
    if is_skill(name):
        return SKILL_PARAMS
    try:
        return PRIMITIVES[name]
    except KeyError:
        raise ValueError(
            f"unknown primitive {name!r}; known: {', '.join(PRIMITIVES)} and skill:NAME"
        ) from None


@dataclass(frozen=True)
class PrimitiveCall:
    """One step of a plan: a primitive of the action model library with its arguments."""

    name: str
    object: str | None = None
    tool: str | None = None
    target: str | None = None
    text: str | None = None

    def to_dict(self) -> dict[str, str | None]:
        return {
            "name": self.name,
            "object": self.object,
            "tool": self.tool,
            "target": self.target,
            "text": self.text,
        }

    def __str__(self) -> str:
        parts: list[str] = []
        for param in params_of(self.name) if _known_name(self.name) else ("object", "target"):
            value = getattr(self, FIELD_OF[param])
            if value is None:
                continue
            shown = json.dumps(value) if param == "question" else value
            parts.append(f"tool={shown}" if param == "tool" else shown)
        return f"{self.name}({', '.join(parts)})"


def _known_name(name: str) -> bool:
    return name in PRIMITIVES or is_skill(name)


@dataclass(frozen=True)
class CallTemplate:
    """A parsed call template: the primitive name and its raw arguments by parameter.

    A raw argument is ``$placeholder``, an object name (or, from a human, an alias), or for
    ``ask_human`` the question text.
    """

    name: str
    args: tuple[tuple[str, str], ...]

    def arg(self, param: str) -> str | None:
        return dict(self.args).get(param)

    def placeholders(self) -> list[str]:
        return [v[1:] for _, v in self.args if v.startswith("$")]

    def render(self) -> str:
        """Back to the template syntax (the form stored in the YAML file)."""
        shown = []
        for param, value in self.args:
            text = json.dumps(value) if param == "question" else value
            shown.append(f"{param}={text}" if param == "tool" else text)
        return f"{self.name}({', '.join(shown)})"

    def bind(self, values: Mapping[str, str | None]) -> PrimitiveCall:
        """Substitute placeholders from ``values``; a missing required one raises KeyError."""
        fields: dict[str, str | None] = {}
        for param, raw in self.args:
            value: str | None = raw
            if raw.startswith("$"):
                value = values.get(raw[1:])
                if value is None and param in REQUIRED.get(self.name, ("object",)):
                    raise KeyError(f"{self.render()}: placeholder {raw} has no value")
            fields[FIELD_OF[param]] = value
        return PrimitiveCall(self.name, **fields)


def _split_args(text: str) -> list[str]:
    """Split on commas outside quotes."""
    out: list[str] = []
    buf: list[str] = []
    quote = ""
    for ch in text:
        if quote:
            buf.append(ch)
            if ch == quote:
                quote = ""
        elif ch in "\"'":
            quote = ch
            buf.append(ch)
        elif ch == ",":
            out.append("".join(buf).strip())
            buf = []
        else:
            buf.append(ch)
    if quote:
        raise ValueError(f"unclosed quote in {text!r}")
    last = "".join(buf).strip()
    if last or out:
        out.append(last)
    return out


def _unquote(value: str) -> str:
    if len(value) >= 2 and value[0] == value[-1] and value[0] in "\"'":
        return value[1:-1]
    return value


def parse_call(text: str) -> CallTemplate:
    """Parse ``name(arg, key=arg)``; raise ValueError naming what is wrong.

    >>> parse_call("pick($object, tool=$tool)").args
    (('object', '$object'), ('tool', '$tool'))
    """
    m = _CALL_RE.match(text)
    if not m:
        raise ValueError(f"not a primitive call: {text!r} (write it as name(arg, ...))")
    name, inner = m.group(1), m.group(2)
    params = params_of(name)
    args: dict[str, str] = {}
    position = 0
    for raw in _split_args(inner):
        if not raw:
            raise ValueError(f"empty argument in {text!r}")
        km = _KEY_RE.match(raw)
        if km and not raw.startswith(("'", '"')):
            key, value = km.group(1), km.group(2).strip()
            if key not in params:
                raise ValueError(f"{name} has no parameter {key!r} (it takes {', '.join(params)})")
        else:
            if position >= len(params):
                raise ValueError(f"too many arguments in {text!r}: {name}({', '.join(params)})")
            key, value = params[position], raw
            position += 1
        if key in args:
            raise ValueError(f"parameter {key!r} given twice in {text!r}")
        value = _unquote(value).strip()
        if value.lower() in ("none", "null", ""):
            continue
        if value.startswith("$") and value[1:] not in PLACEHOLDERS:
            raise ValueError(
                f"unknown placeholder {value} in {text!r}; known: "
                + ", ".join("$" + p for p in PLACEHOLDERS)
            )
        args[key] = value
    missing = [p for p in REQUIRED.get(name, ("object",)) if p not in args]
    if missing:
        raise ValueError(f"{text!r} lacks {', '.join(missing)}: {name}({', '.join(params)})")
    ordered = tuple((p, args[p]) for p in params if p in args)
    return CallTemplate(name, ordered)


def validate_call(
    call: PrimitiveCall,
    objects: Collection[str],
    skills: Collection[str],
    tools: Collection[str] | None = None,
    movable: Collection[str] | None = None,
) -> list[str]:
    """Problems with ``call`` (empty when it is executable): names, slots, objects, tools.

    With ``movable``, the object a call takes into or releases from the hand must be in it.
    """
    errors: list[str] = []
    name = call.name
    if is_skill(name):
        if name[len(SKILL_PREFIX) :] not in skills:
            errors.append(f"unknown skill {name!r}; known: {', '.join(sorted(skills)) or 'none'}")
        params = SKILL_PARAMS
        required: tuple[str, ...] = ("object",)
    elif name in PRIMITIVES:
        params, required = PRIMITIVES[name], REQUIRED[name]
    else:
        return [f"unknown primitive {name!r}"]
    used = {FIELD_OF[p] for p in params}
    for field_name in ("object", "tool", "target", "text"):
        value = getattr(call, field_name)
        if value is not None and field_name not in used:
            errors.append(f"{name} takes no {field_name} (got {value!r})")
    for param in required:
        if getattr(call, FIELD_OF[param]) in (None, ""):
            errors.append(f"{name} needs a {param}")
    for field_name in ("object", "target", "tool"):
        value = getattr(call, field_name)
        if value is not None and field_name in used and value not in objects:
            errors.append(f"{name}: {value!r} is not an object of the graph")
    if call.tool is not None and tools is not None and call.tool in objects:
        if call.tool not in tools:
            errors.append(f"{name}: {call.tool!r} is not a tool")
    handles = name in GRASPING or name in RELEASING or name == "pour" or is_skill(name)
    if movable is not None and handles and call.object in objects and call.object not in movable:
        errors.append(f"{name}: {call.object!r} cannot be picked up (fixed)")
    if call.text is not None and not call.text.strip():
        errors.append(f"{name}: empty question")
    return errors
