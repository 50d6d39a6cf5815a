"""Task planning: a command -> a plan of primitive calls, from the graph, an LLM or a human.

Paper: section 2.1 (task planning, then action planning from the action model library) and
Experimental Section, "Task Planning and Task Graph" (verbs match tasks, nouns match objects; plan
relations decompose a task; ``before`` relations run a task before an object is handled; the tool
relation makes the robot pick the cake with tongs; the breakfast task asks the human's preference;
a task the graph lacks goes to a cloud LLM or a nearby human, and the graph is augmented); section
2.4 (the breakfast service). SPEC 1 and 8.

:func:`plan` expands the matched tasks depth-first in plan order. While expanding it tracks what
the hand holds, so that it can:

- run an object's ``before`` tasks (locate, approach) right before the object is picked up;
- fetch the tool of the ``tool`` relation first and pick the object with the tool's learned skill
  (``cake -> tongs``: ``pick(tongs)`` then ``skill:tongs_pick(cake, tool=tongs)``), release from
  the tool on ``place`` (``place(cake, plate, tool=tongs)``) and put the tool down on the ``rest``
  object when the hand is needed for something else or the plan ends;
- pick up an object a step needs in the hand (``transport``, ``place``, ``pour``, ``hand_over``).

A command the graph does not cover goes down the fallback chain: an LLM if one is configured
(:class:`~hinst.tasks.llm.LLMConfig`, off by default), else (or if it fails) the human through the
``ask`` callback; an accepted answer becomes a new task of the graph (the command's verb is its
alias), saved atomically, so the same command plans from the graph next time. With nobody to ask,
:class:`NeedHelp` is raised rather than a guess.
"""

from __future__ import annotations

import re
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from hinst.tasks.graph import GraphError, GraphFileError, TaskGraph, load
from hinst.tasks.language import NUMBERS, STOPWORDS, ParsedCommand, Segment, lemmatize, parse
from hinst.tasks.llm import LLMConfig, LLMError, ask_llm
from hinst.tasks.primitives import (
    FIELD_OF,
    NAME_RE,
    PRIMITIVES,
    SKILL_PREFIX,
    PrimitiveCall,
    is_skill,
    params_of,
    parse_call,
    validate_call,
)

AskFn = Callable[[str], str]
SOURCES = ("graph", "llm", "human")
MAX_DEPTH = 40
MAX_ASKS = 2
_CANCEL = {"", "no", "none", "cancel", "skip", "nothing", "stop", "n"}
_CALL_IN_TEXT_RE = re.compile(r"(?:skill:)?[a-z][a-z0-9_]*\s*\((?:[^()\"']|\"[^\"]*\"|'[^']*')*\)")


class NeedHelp(Exception):
    """The planner cannot plan the command and has nobody to ask.

    Attributes: ``command``, ``unknown_words``, ``known_tasks``, ``known_objects``.
    """

    def __init__(
        self,
        message: str,
        *,
        command: str = "",
        unknown_words: Sequence[str] = (),
        known_tasks: Sequence[str] = (),
        known_objects: Sequence[str] = (),
    ) -> None:
        super().__init__(message)
        self.command = command
        self.unknown_words = tuple(unknown_words)
        self.known_tasks = tuple(known_tasks)
        self.known_objects = tuple(known_objects)


class PlanError(RuntimeError):
    """The graph itself cannot be expanded (an unbound placeholder, a loop)."""


@dataclass(frozen=True)
class Plan:
    """A plan: the primitive calls in order, the task(s) it realises and where it came from.

    ``objects`` are the objects the calls use, in order of first use; ``source`` is ``graph``,
    ``llm`` or ``human`` (the last two: learned just now); ``questions`` are the (question,
    answer) pairs asked while planning; ``preference`` the foods chosen for the breakfast.
    """

    command: str
    calls: tuple[PrimitiveCall, ...]
    tasks: tuple[str, ...]
    objects: tuple[str, ...]
    source: str = "graph"
    preference: tuple[str, ...] = ()
    questions: tuple[tuple[str, str], ...] = ()
    notes: tuple[str, ...] = ()
    parsed: ParsedCommand | None = field(default=None, compare=False, repr=False)

    @property
    def steps(self) -> list[str]:
        return [str(c) for c in self.calls]


# --------------------------------------------------------------------------- graph helpers
def _uses_object(graph: TaskGraph, task: str, _seen: frozenset[str] = frozenset()) -> bool:
    """True if the task (not counting for_each subtasks) needs a bound ``$object``."""
    if task in _seen:
        return False
    templates = graph.calls(task)
    if templates:
        holding = graph.get(task, "holding", False)
        return holding or any("object" in t.placeholders() for t in templates)
    return any(
        "object" not in args
        and not graph.get(child, "for_each", False)
        and _uses_object(graph, child, _seen | {task})
        for child, args in graph.subtasks(task)
    )


def _consumes_objects(graph: TaskGraph, task: str, _seen: frozenset[str] = frozenset()) -> bool:
    """True if the objects a command names are what the task works on."""
    if task in _seen:
        return False
    if graph.get(task, "for_each", False) or _uses_object(graph, task):
        return True
    return any(
        "object" not in args and _consumes_objects(graph, child, _seen | {task})
        for child, args in graph.subtasks(task)
    )


def _pours(graph: TaskGraph, task: str, _seen: frozenset[str] = frozenset()) -> bool:
    """True if the task's expansion contains a pour primitive."""
    if task in _seen:
        return False
    if any(t.name == "pour" for t in graph.calls(task)):
        return True
    return any(_pours(graph, child, _seen | {task}) for child, _ in graph.subtasks(task))


def _has_default(graph: TaskGraph, task: str) -> bool:
    return bool(
        graph.get(task, "ask")
        or graph.get(task, "default_objects")
        or "object" in graph.get(task, "params", {})
    )


def _specialize(graph: TaskGraph, task: str, objects: Iterable[str]) -> str:
    present = set(objects)
    for special in graph.specializations(task):
        if present & set(graph.get(special, "about", [])):
            return special
    return task


def top_tasks(graph: TaskGraph, limit: int = 12) -> list[str]:
    """Tasks a command can name (not internal), composite ones first."""
    visible = [t for t in graph.tasks if not graph.get(t, "internal", False)]
    visible.sort(key=lambda t: bool(graph.calls(t)))
    return visible[:limit]


# --------------------------------------------------------------------------- the expander
class _Expander:
    """Depth-first expansion of tasks into primitive calls, tracking the hand."""

    def __init__(self, graph: TaskGraph) -> None:
        self.graph = graph
        self.calls: list[PrimitiveCall] = []
        self.held: str | None = None  # object in the hand (or in the held tool)
        self.held_tool: str | None = None
        self.prepared: set[str] = set()  # objects whose before tasks ran since last release
        self.rest = graph.rest or "table"

    # context -------------------------------------------------------------
    def with_object(self, ctx: dict[str, Any], obj: str, keep_tool: bool = False) -> dict:
        out = dict(ctx)
        out["object"] = obj
        out["objects"] = (obj,)
        if not keep_tool:
            out["tool"] = self.graph.tool_for(obj)
        out["home"] = self.graph.get(obj, "home") or self.rest
        return out

    def value(self, raw: str, ctx: dict[str, Any], where: str) -> str:
        if not raw.startswith("$"):
            return raw
        value = ctx.get(raw[1:])
        if value is None:
            raise PlanError(f"{where}: placeholder {raw} has no value")
        return value

    # tasks ---------------------------------------------------------------
    def task(self, name: str, ctx: dict[str, Any], depth: int = 0) -> None:
        if depth > MAX_DEPTH:
            raise PlanError(f"plan deeper than {MAX_DEPTH} at task {name!r} (a loop?)")
        ctx = dict(ctx)
        params = self.graph.get(name, "params", {})
        set_object = False
        for key, raw in params.items():
            if ctx.get(key) is None:
                ctx[key] = self.value(raw, ctx, f"task {name!r} params")
                set_object |= key == "object"
        if set_object:
            ctx = self.with_object(ctx, ctx["object"])
        if self.graph.get(name, "for_each", False):
            objects = ctx.get("objects") or tuple(self.graph.get(name, "default_objects", []))
            for obj in objects:
                self.body(name, self.with_object(ctx, obj), depth)
        else:
            self.body(name, ctx, depth)

    def body(self, name: str, ctx: dict[str, Any], depth: int) -> None:
        if self.graph.get(name, "holding", False) and ctx.get("object"):
            self.ensure_held(ctx["object"])
        templates = self.graph.calls(name)
        for template in templates:
            try:
                call = template.bind(ctx)
            except KeyError as exc:
                raise PlanError(f"task {name!r}: {exc.args[0]}") from None
            self.call(call, explicit_tool=template.arg("tool") is not None)
        if templates:
            return
        for child, args in self.graph.subtasks(name):
            child_ctx = dict(ctx)
            for key, raw in args.items():
                child_ctx[key] = self.value(raw, ctx, f"plan relation {name!r} -> {child!r}")
            if "object" in args:
                child_ctx = self.with_object(child_ctx, child_ctx["object"], "tool" in args)
            self.task(child, child_ctx, depth + 1)

    # calls ---------------------------------------------------------------
    def emit(self, call: PrimitiveCall) -> None:
        self.calls.append(call)

    def call(self, call: PrimitiveCall, explicit_tool: bool = False) -> None:
        name = call.name
        if name == "pick" or is_skill(name):
            assert call.object is not None
            tool = call.tool if explicit_tool else call.tool or self.graph.tool_for(call.object)
            if is_skill(name) and tool is None:
                skill = name[len(SKILL_PREFIX) :]
                tool = next((t for t in self.graph.tools if self.graph.skill_for(t) == skill), None)
            skill_name = name[len(SKILL_PREFIX) :] if is_skill(name) else None
            self.acquire(call.object, tool, skill=skill_name)
        elif name in ("place", "hand_over"):
            assert call.object is not None
            self.ensure_held(call.object)
            via = call.tool or (self.held_tool if self.held == call.object else None)
            self.emit(replace(call, tool=via))
            self.release(call.object)
        elif name == "pour":
            assert call.object is not None
            self.ensure_held(call.object)
            self.emit(call)
        elif name == "visual_locate":
            self.emit(call)
            if call.object is not None:
                self.prepared.add(call.object)
        else:
            self.emit(call)

    def prepare(self, obj: str, depth: int = 0) -> None:
        if obj in self.prepared:
            return
        self.prepared.add(obj)
        for task in self.graph.before_tasks(obj):
            self.task(task, self.with_object({}, obj), depth + 1)

    def acquire(self, obj: str, tool: str | None, skill: str | None = None) -> None:
        if self.held == obj:
            return
        if tool is not None and tool != obj:
            if self.held_tool != tool:
                self.free_hand()
                self.acquire(tool, None)
                self.held, self.held_tool = None, tool
            elif self.held is not None:
                self.put_down(self.held)
            self.prepare(obj)
            skill = skill or self.graph.skill_for(tool)
            name = f"{SKILL_PREFIX}{skill}" if skill else "pick"
            self.emit(PrimitiveCall(name, object=obj, tool=tool))
        else:
            self.prepare(obj)
            self.free_hand()
            self.emit(PrimitiveCall("pick", object=obj))
        self.held = obj

    def ensure_held(self, obj: str) -> None:
        if self.held != obj:
            self.acquire(obj, self.graph.tool_for(obj))

    def release(self, obj: str) -> None:
        if self.held == obj:
            self.held = None
        self.prepared.discard(obj)

    def put_down(self, obj: str) -> None:
        via = self.held_tool if self.held == obj else None
        self.emit(PrimitiveCall("place", object=obj, target=self.rest, tool=via))
        self.release(obj)

    def free_hand(self) -> None:
        if self.held is not None:
            self.put_down(self.held)
        if self.held_tool is not None:
            tool, self.held_tool = self.held_tool, None
            self.emit(PrimitiveCall("place", object=tool, target=self.rest))
            self.prepared.discard(tool)

    def finish(self) -> None:
        """Put a held tool back when nothing is held in it."""
        if self.held is None and self.held_tool is not None:
            self.free_hand()


# --------------------------------------------------------------------------- checks
def validate_calls(calls: Iterable[PrimitiveCall], graph: TaskGraph) -> list[str]:
    """Every problem that makes the calls not executable (empty list: executable)."""
    objects, tools, movable = set(graph.objects), set(graph.tools), set(graph.movable)
    errors = []
    for i, call in enumerate(calls, start=1):
        problems = validate_call(call, objects, graph.skills, tools, movable)
        errors.extend(f"step {i}: {e}" for e in problems)
    return errors


def _objects_in(calls: Iterable[PrimitiveCall]) -> tuple[str, ...]:
    seen: dict[str, None] = {}
    for call in calls:
        for value in (call.object, call.tool, call.target):
            if value is not None:
                seen.setdefault(value, None)
    return tuple(seen)


# --------------------------------------------------------------------------- planning
def _normalize_prefer(prefer: Sequence[str] | str | None) -> list[str] | None:
    if prefer is None:
        return None
    items = prefer.split(",") if isinstance(prefer, str) else list(prefer)
    return [p.strip() for p in items if p and p.strip()]


def _objects_from_answer(answer: str, graph: TaskGraph) -> list[str]:
    parsed = parse(answer, graph)
    return [o for seg in parsed.segments for o in seg.objects]


class _Planner:
    def __init__(
        self,
        text: str,
        graph: TaskGraph,
        prefer: list[str] | None,
        ask: AskFn | None,
    ) -> None:
        self.text = text
        self.graph = graph
        self.prefer = prefer
        self.ask = ask
        self.questions: list[tuple[str, str]] = []
        self.notes: list[str] = []
        self.preference: list[str] = []

    def question(self, question: str) -> str:
        assert self.ask is not None
        answer = self.ask(question)
        answer = "" if answer is None else str(answer)
        self.questions.append((question, answer))
        return answer

    def need_help(self, message: str, parsed: ParsedCommand) -> NeedHelp:
        if self.notes:
            message = f"{message} (Notes: {'; '.join(self.notes)}.)"
        return NeedHelp(
            message,
            command=self.text,
            unknown_words=parsed.unknown_words,
            known_tasks=top_tasks(self.graph),
            known_objects=self.graph.objects,
        )

    def segments(self, parsed: ParsedCommand) -> list[tuple[str, list[str]]]:
        """The tasks to plan with the objects named for each; empty: the graph has no task."""
        graph = self.graph
        segs = [(s.task, list(s.objects)) for s in parsed.segments]
        if not segs or all(t is None for t, _ in segs):
            objects = [o for _, objs in segs for o in objs]
            if not objects or parsed.unknown_words or graph.default_task is None:
                return []
            segs = [(graph.default_task, objects)]
            self.notes.append(f"no verb: the objects go to the default task {graph.default_task}")
        out: list[tuple[str, list[str]]] = []
        for i, (task, objects) in enumerate(segs):
            assert task is not None
            if (
                not objects
                and _consumes_objects(graph, task)
                and not _has_default(graph, task)
                and i + 1 < len(segs)
                and segs[i + 1][1]
            ):
                objects = list(segs[i + 1][1])
            out.append((_specialize(graph, task, objects), objects))
        return out

    def bind(self, task: str, objects: list[str]) -> tuple[dict[str, Any], list[str]]:
        """Objects whose category the task binds (``{container: target}``) fill placeholders.

        The last named object of a category fills its placeholder first ("put the plate on the
        table": table is the target, the plate is handled). For a task that pours, a container
        with a ``vessel`` stands for that vessel ("pour a glass of water" pours into the cup).
        Fixed objects (furniture, people) that nothing binds are ignored: they are never handled.
        """
        bind = self.graph.get(task, "bind", {})
        pours = _pours(self.graph, task)
        ctx: dict[str, Any] = {}
        handled: list[str] = []
        ignored: list[str] = []
        for obj in reversed(objects):
            param = bind.get(self.graph.get(obj, "category"))
            if param and param not in ctx:
                vessel = self.graph.get(obj, "vessel") if pours else None
                ctx[param] = vessel or obj
            elif self.graph.get(obj, "fixed", False):
                ignored.insert(0, obj)
            else:
                handled.insert(0, obj)
        if ignored:
            fixed = ", ".join(dict.fromkeys(ignored))
            self.notes.append(f"{task}: ignored {fixed} (fixed objects are never handled)")
        return ctx, handled

    def choose_objects(
        self, task: str, handled: list[str], parsed: ParsedCommand, bound: dict[str, Any]
    ) -> list[str] | None:
        """The objects the task works on, or None if it works on its own parameters."""
        graph = self.graph
        ask_spec = graph.get(task, "ask")
        if ask_spec:
            choices = list(ask_spec.get("choices", []))
            if self.prefer is not None:
                chosen = []
                for item in self.prefer:
                    obj = graph.resolve(item, "object")
                    if obj is None or (choices and obj not in choices):
                        raise self.need_help(
                            f"{task}: {item!r} is not one of the choices "
                            f"({', '.join(choices) or ', '.join(graph.objects)})",
                            parsed,
                        )
                    chosen.append(obj)
                if handled:
                    self.notes.append(f"prefer given: ignored {', '.join(handled)} of the command")
                self.preference = chosen
                return chosen
            if handled:
                self.preference = list(handled)
                return handled
            question = f"{ask_spec['question']} (choices: {', '.join(choices)})"
            return self.ask_objects(task, question, choices, parsed, preference=True)
        if not _consumes_objects(graph, task):
            if handled:
                self.notes.append(f"{task}: ignored {', '.join(dict.fromkeys(handled))}")
            return None
        if handled:
            return handled
        if bound.get("object") is not None:
            return []
        default = list(graph.get(task, "default_objects", []))
        if default:
            return default
        if "object" in graph.get(task, "params", {}):
            return []
        verb = task.replace("_", " ")
        return self.ask_objects(task, f"What should I {verb}?", [], parsed)

    def ask_objects(
        self,
        task: str,
        question: str,
        choices: list[str],
        parsed: ParsedCommand,
        preference: bool = False,
    ) -> list[str]:
        if self.ask is None:
            known = ", ".join(choices or self.graph.movable)
            raise self.need_help(
                f"{task} needs to know which objects: {question} Pass prefer=[...] or an ask "
                f"callback. Known: {known}.",
                parsed,
            )
        for _ in range(MAX_ASKS):
            objects = _objects_from_answer(self.question(question), self.graph)
            if choices:
                objects = [o for o in objects if o in choices]
            if objects:
                if preference:
                    self.preference = objects
                return objects
        raise self.need_help(f"{task}: no object I know in the answers to {question!r}", parsed)

    def expand(self, parsed: ParsedCommand) -> Plan | None:
        segs = self.segments(parsed)
        if not segs:
            return None
        exp = _Expander(self.graph)
        tasks = []
        for task, objects in segs:
            ctx, handled = self.bind(task, objects)
            chosen = self.choose_objects(task, handled, parsed, ctx)
            tasks.append(task)
            if ctx.get("object") is not None:
                ctx = exp.with_object(ctx, ctx["object"])
            if chosen is None:
                exp.task(task, ctx)
            elif self.graph.get(task, "for_each", False) or not _uses_object(self.graph, task):
                exp.task(task, {**ctx, "objects": tuple(chosen)})
            elif chosen:
                for obj in chosen:
                    exp.task(task, exp.with_object(ctx, obj))
            else:
                exp.task(task, ctx)
        exp.finish()
        errors = validate_calls(exp.calls, self.graph)
        if errors:
            raise PlanError(
                "the graph produced a plan that is not executable: " + "; ".join(errors)
            )
        if self.prefer is not None and not any(self.graph.get(t, "ask") for t in tasks):
            self.notes.append("prefer ignored: no task asks for a preference")
        if parsed.unknown_words:
            self.notes.append(f"words not understood: {', '.join(parsed.unknown_words)}")
        return Plan(
            command=self.text,
            calls=tuple(exp.calls),
            tasks=tuple(tasks),
            objects=_objects_in(exp.calls),
            source="graph",
            preference=tuple(self.preference),
            questions=tuple(self.questions),
            notes=tuple(self.notes),
            parsed=parsed,
        )


def plan(
    text: str,
    graph: TaskGraph,
    prefer: Sequence[str] | str | None = None,
    ask: AskFn | None = None,
    llm: LLMConfig | None = None,
    *,
    learn: bool = True,
) -> Plan:
    """Plan ``text`` with ``graph``.

    ``prefer``: the food preference for a task that asks for one (serve_breakfast), e.g.
    ``["cake", "egg"]``; when None the ``ask`` callback (question -> answer) is asked. ``llm``:
    the optional LLM fallback. ``learn``: add an accepted LLM or human plan to the graph and save
    it (to ``graph.path``); with False the graph is left unchanged.

    Raises :class:`NeedHelp` when the command cannot be planned and there is nobody to ask.
    """
    planner = _Planner(text, graph, _normalize_prefer(prefer), ask)
    parsed = parse(text, graph)
    result = planner.expand(parsed)
    if result is not None:
        return result
    return _fallback(planner, parsed, llm, learn)


def resolve_tasks(text: str | ParsedCommand, graph: TaskGraph) -> list[tuple[str, list[str]]]:
    """The tasks the graph would plan for a command, with the objects named for each.

    Empty when the graph has no task for it (the planner would fall back to an LLM or a human).
    No one is asked.
    """
    parsed = parse(text, graph) if isinstance(text, str) else text
    return _Planner(parsed.text, graph, None, None).segments(parsed)


# --------------------------------------------------------------------------- fallback
def _describe(parsed: ParsedCommand) -> str:
    parts = []
    if parsed.unknown_words:
        parts.append("I do not know " + ", ".join(repr(w) for w in parsed.unknown_words))
    if parsed.objects:
        parts.append("I know " + ", ".join(parsed.objects) + " but no task for them")
    if not parts:
        parts.append("I found nothing I know in it")
    return "; ".join(parts)


def _teach_question(text: str, parsed: ParsedCommand, graph: TaskGraph, error: str | None) -> str:
    sigs = "; ".join(f"{n}({', '.join(params_of(n))})" for n in PRIMITIVES)
    skills = ", ".join(f"skill:{s}(object)" for s in graph.skills)
    retry = f"That did not work ({error}). " if error else ""
    return (
        f"{retry}I don't know how to {text!r} ({_describe(parsed)}). Tell me the steps as "
        f"primitive calls separated by ';' ({sigs}; {skills}), e.g. "
        "'visual_locate(cup); pick(cup); hand_over(cup, human)', or name tasks I know ("
        + ", ".join(top_tasks(graph))
        + "). Objects: "
        + ", ".join(graph.objects)
        + ". Empty answer: cancel."
    )


def _resolve_arg(value: str, graph: TaskGraph) -> str:
    if value in graph.g:
        return value
    return graph.resolve(value, "object") or value


def parse_teaching(answer: str, graph: TaskGraph) -> tuple[str, list[Any]]:
    """A human's answer -> ``("calls", [PrimitiveCall])`` or ``("plan", [task names])``.

    Calls are written like in the graph file (``pick(cup); hand_over(cup, human)``; object
    aliases are allowed); tasks by name or alias (``deliver``). Raises ValueError.
    """
    found = _CALL_IN_TEXT_RE.findall(answer)
    if found:
        calls = []
        for text in found:
            template = parse_call(text)
            fields: dict[str, str | None] = {}
            for param, value in template.args:
                if value.startswith("$"):
                    raise ValueError(f"{text}: write object names, not placeholders")
                resolved = value if param == "question" else _resolve_arg(value, graph)
                fields[FIELD_OF[param]] = resolved
            calls.append(PrimitiveCall(template.name, **fields))
        errors = validate_calls(calls, graph)
        if errors:
            raise ValueError("; ".join(errors))
        return "calls", calls
    items = [i.strip() for i in re.split(r"[;,\n]|\bthen\b|\band\b", answer) if i.strip()]
    tasks = []
    for item in items:
        task = graph.resolve(item, "task")
        if task is None:
            raise ValueError(f"{item!r} is neither a primitive call nor a task I know")
        tasks.append(task)
    if not tasks:
        raise ValueError("no steps in the answer")
    return "plan", tasks


def _new_task_name(parsed: ParsedCommand, graph: TaskGraph) -> str:
    words = [
        w
        for w in parsed.lemmas
        if w.isalpha() and w not in STOPWORDS and w not in NUMBERS and len(w) > 1
    ]
    base = "_".join(words[:3]) or "learned_task"
    base = re.sub(r"[^a-z0-9_]", "", base) or "learned_task"
    if not NAME_RE.match(base):
        base = "task_" + base
    name, n = base, 2
    while name in graph.g:
        name, n = f"{base}_{n}", n + 1
    return name


def _template_of(call: PrimitiveCall, subject: str | None) -> str:
    shown = []
    for param in params_of(call.name):
        value = getattr(call, FIELD_OF[param])
        if value is None:
            continue
        if param == "question":
            shown.append('"' + value.replace('"', "'") + '"')
            continue
        text = "$object" if subject is not None and value == subject else value
        shown.append(f"tool={text}" if param == "tool" else text)
    return f"{call.name}({', '.join(shown)})"


def learn_task(
    graph: TaskGraph,
    parsed: ParsedCommand,
    kind: str,
    items: Sequence[Any],
    source: str,
) -> str:
    """Add the plan a human or an LLM gave for ``parsed`` as a new task; return its name.

    The task's alias is the command's first unknown word (its verb); if the command names exactly
    one object, that object becomes ``$object`` (the task is then for each object, by default
    that one), so "throw the egg" also teaches "throw the orange".
    """
    handled = [o for o in parsed.objects if graph.get(o, "category") != "person"]
    subject = handled[0] if len(handled) == 1 else None
    vocab = graph.vocabulary()
    aliases = []
    if parsed.unknown_words:
        verb = lemmatize(parsed.unknown_words[0], vocab)
        if graph.resolve(verb) is None:
            aliases.append(verb)
    name = _new_task_name(parsed, graph)
    attrs: dict[str, Any] = {
        "description": f"Learned from the {source} for the command {parsed.text!r}.",
        "source": source,
        "command": parsed.text,
    }
    if subject is not None:
        attrs.update(for_each=True, default_objects=[subject])
    if kind == "calls":
        templates = [_template_of(c, subject) for c in items]
        graph.add_task(name, aliases=aliases, calls=templates, **attrs)
    else:
        graph.add_task(name, aliases=aliases, plan=list(items), **attrs)
    return name


def _fallback(planner: _Planner, parsed: ParsedCommand, llm: LLMConfig | None, learn: bool) -> Plan:
    graph = planner.graph
    problems: list[str] = []
    answer: tuple[str, list[Any], str] | None = None
    if llm is not None:
        try:
            answer = ("calls", list(ask_llm(planner.text, graph, llm)), "llm")
        except LLMError as exc:
            problems.append(f"LLM: {exc}")
    if answer is None and planner.ask is not None:
        error = None
        for _ in range(MAX_ASKS):
            reply = planner.question(_teach_question(planner.text, parsed, graph, error))
            if reply.strip().lower() in _CANCEL:
                problems.append("the human gave no plan")
                break
            try:
                kind, items = parse_teaching(reply, graph)
            except ValueError as exc:
                error = str(exc)
                problems.append(f"human answer rejected: {error}")
                continue
            answer = (kind, items, "human")
            break
    if answer is None:
        tail = f" ({'; '.join(problems)})" if problems else ""
        raise planner.need_help(
            f"I cannot plan {planner.text!r}: {_describe(parsed)}{tail}. Known tasks: "
            + ", ".join(top_tasks(graph))
            + f"; known objects: {', '.join(graph.objects)}. Say it with a task I know, or "
            "teach me: ask interactively (an ask callback) or configure an LLM.",
            parsed,
        )
    kind, items, source = answer
    target = graph if learn else graph.copy()
    try:
        name = learn_task(target, parsed, kind, items, source)
    except GraphError as exc:
        raise planner.need_help(f"could not add the {source}'s plan: {exc}", parsed) from exc
    notes = list(problems) + [f"learned task {name!r} from the {source}"]
    if learn and target.path is not None:
        try:
            target.save()
            notes.append(f"saved to {target.path}")
        except OSError as exc:
            notes.append(f"could not save the graph: {exc}")
    relearned = _Planner(planner.text, target, planner.prefer, planner.ask)
    relearned.questions = list(planner.questions)
    relearned.notes = notes
    result = relearned.expand(parse(planner.text, target))
    if result is None or name not in result.tasks:
        # the command's words did not reach the new task (no alias): plan it directly
        objects = [o for o in parsed.objects if target.get(o, "category") != "person"]
        fake = ParsedCommand(
            text=planner.text,
            verbs=(),
            tasks=(name,),
            objects=tuple(objects),
            unknown_words=(),
            segments=(Segment(name, tuple(objects)),),
        )
        result = relearned.expand(fake)
        assert result is not None
    return replace(result, source=source, parsed=parsed)


# --------------------------------------------------------------------------- output
def plan_to_json(plan: Plan) -> dict[str, Any]:
    """A JSON-ready dict of the plan (``steps`` are the calls as text)."""
    return {
        "command": plan.command,
        "source": plan.source,
        "tasks": list(plan.tasks),
        "objects": list(plan.objects),
        "preference": list(plan.preference),
        "calls": [c.to_dict() for c in plan.calls],
        "steps": plan.steps,
        "questions": [{"question": q, "answer": a} for q, a in plan.questions],
        "notes": list(plan.notes),
    }


def _ask_stdin(question: str) -> str:
    print(question, file=sys.stderr)
    try:
        return input()
    except EOFError:
        return ""


def plan_cli(text: str, prefer: list[str] | None, interactive: bool) -> dict[str, Any]:
    """Everything ``hinst plan "COMMAND" [--prefer a,b] [--json]`` needs.

    Loads ``data/task_graph.yaml``, uses the LLM of ``HINST_LLM_BASE_URL`` if set, asks on stdin
    when ``interactive`` (questions go to stderr). Returns ``plan_to_json(plan)`` with
    ``ok: True``, or ``{"ok": False, "error": "need_help" | "graph_file" | "plan_error",
    "message": ...}``.
    """
    try:
        graph = load()
        result = plan(
            text,
            graph,
            prefer=prefer,
            ask=_ask_stdin if interactive else None,
            llm=LLMConfig.from_env(),
        )
    except NeedHelp as exc:
        return {
            "ok": False,
            "command": text,
            "error": "need_help",
            "message": str(exc),
            "unknown_words": list(exc.unknown_words),
            "known_tasks": list(exc.known_tasks),
        }
    except GraphFileError as exc:
        return {"ok": False, "command": text, "error": "graph_file", "message": str(exc)}
    except PlanError as exc:
        return {"ok": False, "command": text, "error": "plan_error", "message": str(exc)}
    return {"ok": True, **plan_to_json(result)}
