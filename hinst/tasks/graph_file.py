"""The task-graph file: its schema, the field checks, the errors and the YAML loader.

Paper: Experimental Section, "Task Planning and Task Graph", and Fig. 6B, S2; SPEC 1 and 8. The
paper built its graph in Neo4j; here it is an editable YAML file (``data/task_graph.yaml``) whose
keys are listed below (:data:`TOP_KEYS`, :data:`TASK_KEYS`, :data:`OBJECT_KEYS`,
:data:`RELATION_KEYS`) and whose relations are :data:`RELATIONS`.

Loading checks everything and raises :class:`GraphFileError` naming the file, the line (from
``yaml.compose`` node marks) and the problem: YAML syntax, duplicate keys, unknown keys and
fields (with "did you mean"), field types (:func:`check_field`), then the graph's own checks of
entities, relations and cross-references, each mapped back to the line of its entry.

This module does not import :mod:`hinst.tasks.graph` (which imports it): the loader fills any
graph that has the :class:`LoadableGraph` methods, and :class:`~hinst.tasks.graph.TaskGraph` is
the one that does.
"""

from __future__ import annotations

import difflib
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol, TypeVar

import networkx as nx
import yaml

from hinst.tasks.primitives import NAME_RE, PLACEHOLDERS, parse_call

KINDS = ("task", "object")
RELATIONS: dict[str, tuple[str, str]] = {
    "plan": ("task", "task"),
    "before": ("object", "task"),
    "tool": ("object", "object"),
}
TOP_KEYS = ("version", "skills", "rest", "default_task", "tasks", "objects", "relations")
TASK_KEYS = (
    "name",
    "description",
    "aliases",
    "internal",
    "for_each",
    "holding",
    "ask",
    "params",
    "bind",
    "default_objects",
    "about",
    "specializes",
    "calls",
    "source",
    "command",
)
OBJECT_KEYS = (
    "name",
    "description",
    "aliases",
    "category",
    "fixed",
    "skill",
    "home",
    "vessel",
    "catalog",
)
RELATION_KEYS = ("from", "relation", "to", "order", "args")
FORMAT_VERSION = 1


class GraphError(ValueError):
    """An invalid entity, relation or graph (raised by the editing API).

    ``entity`` names the entity at fault when there is one.
    """

    def __init__(self, message: str, entity: str | None = None) -> None:
        super().__init__(message)
        self.entity = entity


class GraphFileError(GraphError):
    """A problem in a task-graph file.

    Attributes: ``source`` (the file), ``line`` (1-based, or None) and ``problem``.
    """

    def __init__(self, source: str | os.PathLike[str], line: int | None, problem: str) -> None:
        self.source = str(source)
        self.line = line
        self.problem = problem
        where = f"{self.source}, line {line}" if line is not None else self.source
        super().__init__(f"{where}: {problem}")

    def __reduce__(self):
        # rebuilt from its three parts, so a worker process can send it back whole
        return type(self), (self.source, self.line, self.problem)


def is_str_list(value: Any) -> bool:
    """True if ``value`` is a list of non-blank strings."""
    return isinstance(value, list) and all(isinstance(v, str) and v.strip() for v in value)


def suggest(name: str, candidates: Iterable[str]) -> str:
    """A hint naming the candidates close to ``name`` (" (did you mean a, b?)"), or ""."""
    close = difflib.get_close_matches(name, list(candidates), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def check_name(name: Any, what: str) -> str:
    """``name`` if it is a valid entity or skill name (``pick_up``); else GraphError."""
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise GraphError(
            f"{what} name {name!r} must be lowercase letters, digits and _ (e.g. pick_up)"
        )
    return name


def check_field(kind: str, name: str, key: str, value: Any, skills: Sequence[str]) -> Any:
    """The checked value of one entity field (a copy of lists and mappings); raises GraphError.

    ``skills`` are the graph's skill names (an object's ``skill`` must be one of them).
    """
    where = f"{kind} {name!r}: {key}"
    if key in ("aliases", "calls", "default_objects", "about"):
        if not is_str_list(value):
            raise GraphError(f"{where} must be a list of non-empty strings")
        if key == "calls":
            for call in value:
                try:
                    parse_call(call)
                except ValueError as exc:
                    raise GraphError(f"{where}: {exc}") from None
        return list(value)
    if key in ("internal", "for_each", "holding", "fixed"):
        if not isinstance(value, bool):
            raise GraphError(f"{where} must be true or false")
        return value
    if key in ("params", "bind"):
        if not isinstance(value, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in value.items()
        ):
            raise GraphError(f"{where} must be a mapping of names to names")
        for k, v in value.items():
            param = k if key == "params" else v
            if param not in PLACEHOLDERS:
                raise GraphError(
                    f"{where}: {param!r} is not a placeholder ({', '.join(PLACEHOLDERS)})"
                )
        return dict(value)
    if key == "ask":
        if (
            not isinstance(value, dict)
            or not isinstance(value.get("question"), str)
            or not is_str_list(value.get("choices", []))
            or set(value) - {"question", "choices"}
        ):
            raise GraphError(f"{where} must be {{question: text, choices: [objects]}}")
        return {"question": value["question"], "choices": list(value.get("choices", []))}
    if key == "skill":
        if value not in skills:
            raise GraphError(f"{where}: {value!r} is not in the skills list ({', '.join(skills)})")
        return value
    if not isinstance(value, str) or not value.strip():
        raise GraphError(f"{where} must be a non-empty string")
    return value


class LoadableGraph(Protocol):
    """What the loader needs of the graph it fills (:class:`~hinst.tasks.graph.TaskGraph` has it).

    ``_add_entity`` adds a task or object after :func:`check_field` on each field;
    ``_check_entity_refs`` checks an entity's references once every entity and relation is in.
    """

    g: nx.MultiDiGraph
    lines: dict[str, int]

    @property
    def tasks(self) -> list[str]: ...

    @property
    def objects(self) -> list[str]: ...

    def kind(self, name: str) -> str | None: ...

    def lexicon(self) -> dict[tuple[str, ...], tuple[str, str]]: ...

    def add_relation(
        self,
        src: str,
        relation: str,
        dst: str,
        *,
        order: int | None = None,
        args: Mapping[str, str] | None = None,
    ) -> None: ...

    def _add_entity(self, kind: str, name: Any, fields: Mapping[str, Any]) -> None: ...

    def _check_entity_refs(self, name: str) -> None: ...


G = TypeVar("G", bound=LoadableGraph)


def read_text(path: Path) -> str:
    """The text of a graph file; :class:`GraphFileError` if it cannot be read."""
    try:
        return path.read_text(encoding="utf-8")
    except OSError as exc:
        raise GraphFileError(path, None, f"cannot read: {exc.strerror or exc}") from exc


def build_graph(factory: Callable[..., G], text: str, source: str = "<string>") -> G:
    """Build a graph from YAML text; errors name ``source`` and the line.

    ``factory(skills=..., rest=..., default_task=...)`` makes the empty graph (the graph class).
    """
    try:
        root = yaml.compose(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        problem = getattr(exc, "problem", None) or str(exc)
        context = getattr(exc, "context", None)
        detail = f"{context}, {problem}" if context else problem
        raise GraphFileError(
            source, mark.line + 1 if mark else None, f"bad YAML: {detail}"
        ) from exc
    if root is None:
        raise GraphFileError(source, 1, "the file is empty")
    return _Loader(source).build(factory, root)


class _Loader:
    """YAML node tree -> graph, with line numbers for every problem."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.constructor = yaml.constructor.SafeConstructor()

    def fail(self, node: yaml.Node | None, problem: str) -> GraphFileError:
        line = node.start_mark.line + 1 if node is not None else None
        return GraphFileError(self.source, line, problem)

    def value(self, node: yaml.Node) -> Any:
        try:
            return self.constructor.construct_object(node, deep=True)
        except yaml.YAMLError as exc:
            raise self.fail(node, f"bad YAML value: {exc}") from exc

    def check_duplicate_keys(self, node: yaml.Node) -> None:
        if isinstance(node, yaml.MappingNode):
            seen: dict[Any, int] = {}
            for key_node, value_node in node.value:
                key = key_node.value if isinstance(key_node, yaml.ScalarNode) else id(key_node)
                if key in seen:
                    raise self.fail(key_node, f"duplicate key {key!r} (first at line {seen[key]})")
                seen[key] = key_node.start_mark.line + 1
                self.check_duplicate_keys(value_node)
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                self.check_duplicate_keys(item)

    def items(self, node: yaml.Node | None, what: str) -> list[yaml.Node]:
        if node is None:
            return []
        if isinstance(node, yaml.ScalarNode) and node.value in ("", "~", "null"):
            return []
        if not isinstance(node, yaml.SequenceNode):
            raise self.fail(node, f"{what} must be a list")
        return list(node.value)

    def build(self, factory: Callable[..., G], root: yaml.Node) -> G:
        if not isinstance(root, yaml.MappingNode):
            raise self.fail(root, "the top level must be a mapping (version, tasks, objects, ...)")
        self.check_duplicate_keys(root)
        top: dict[str, yaml.Node] = {}
        for key_node, value_node in root.value:
            key = key_node.value
            if key not in TOP_KEYS:
                raise self.fail(
                    key_node,
                    f"unknown top-level key {key!r}{suggest(str(key), TOP_KEYS)}; "
                    f"allowed: {', '.join(TOP_KEYS)}",
                )
            top[key] = value_node
        version = self.value(top["version"]) if "version" in top else FORMAT_VERSION
        if version != FORMAT_VERSION:
            raise self.fail(top.get("version"), f"version {version!r} (this reader: 1)")
        skills = self.value(top["skills"]) if "skills" in top else []
        if skills is None:
            skills = []
        if not is_str_list(skills) or not all(NAME_RE.match(s) for s in skills):
            raise self.fail(top.get("skills"), "skills must be a list of names")
        scalars: dict[str, str | None] = {}
        for key in ("rest", "default_task"):
            value = self.value(top[key]) if key in top else None
            if value is not None and not isinstance(value, str):
                raise self.fail(top[key], f"{key} must be a name")
            scalars[key] = value
        graph = factory(skills=skills, rest=scalars["rest"], default_task=scalars["default_task"])

        for kind, section in (("task", "tasks"), ("object", "objects")):
            for item in self.items(top.get(section), section):
                data = self.value(item)
                if not isinstance(data, dict):
                    raise self.fail(item, f"each entry of {section} must be a mapping")
                if "name" not in data:
                    raise self.fail(item, f"a {kind} without a name")
                fields = {k: v for k, v in data.items() if k != "name"}
                try:
                    graph._add_entity(kind, data["name"], fields)
                except GraphError as exc:
                    raise self.fail(item, str(exc)) from None
                graph.lines[data["name"]] = item.start_mark.line + 1

        for item in self.items(top.get("relations"), "relations"):
            data = self.value(item)
            if not isinstance(data, dict):
                raise self.fail(item, "each relation must be a mapping {from, relation, to}")
            unknown = set(data) - set(RELATION_KEYS)
            missing = [k for k in ("from", "relation", "to") if k not in data]
            if unknown or missing:
                detail = (
                    f"unknown key(s) {', '.join(sorted(map(str, unknown)))}"
                    if unknown
                    else f"missing {', '.join(missing)}"
                )
                raise self.fail(item, f"relation: {detail}; write {{from, relation, to, order}}")
            try:
                graph.add_relation(
                    data["from"],
                    data["relation"],
                    data["to"],
                    order=data.get("order"),
                    args=data.get("args"),
                )
            except GraphError as exc:
                raise self.fail(item, str(exc)) from None

        for name in list(graph.g.nodes):
            try:
                graph._check_entity_refs(name)
            except GraphError as exc:
                raise GraphFileError(self.source, graph.lines.get(name), str(exc)) from None
        for key, what in (("rest", "object"), ("default_task", "task")):
            value = scalars[key]
            if value is not None and graph.kind(value) != what:
                pool = graph.objects if what == "object" else graph.tasks
                raise self.fail(
                    top[key], f"{key}: {value!r} is not a defined {what}{suggest(value, pool)}"
                )
        try:
            graph.lexicon()
        except GraphError as exc:
            raise GraphFileError(self.source, graph.lines.get(exc.entity or ""), str(exc)) from None
        return graph
