"""The task graph: tasks and objects, linked by plan, before and tool relations.

Paper: Experimental Section, "Task Planning and Task Graph", and Fig. 6B, S2; SPEC 1 and 8. The
paper built it in Neo4j; here it is a ``networkx.MultiDiGraph`` read from and written to an
editable YAML file (``data/task_graph.yaml``), with exports for Neo4j (:meth:`TaskGraph.to_cypher`)
and GraphML (:meth:`TaskGraph.to_graphml`).

- Entities (nodes, ``kind`` = ``task`` or ``object``), each with a name and ``aliases``. A leaf task
  lists the primitive ``calls`` that realise it (see :mod:`hinst.tasks.primitives`); a composite
  task has ``plan`` relations instead.
- ``plan`` (task -> subtask, attribute ``order``, optional ``args`` binding the subtask's
  placeholders): "a task requires the invocation of corresponding subtasks to be realized".
- ``before`` (object -> task, ``order``): "the task should be executed before manipulating the
  object" (``cake -> locate``).
- ``tool`` (object -> object): "a specific tool was needed to manipulate the object"
  (``cake -> tongs``).

Loading checks everything and raises :class:`GraphFileError` naming the file, the line (from
``yaml.compose`` node marks) and the problem. Saving is atomic (temporary file + ``os.replace``).
"""

from __future__ import annotations

import contextlib
import difflib
import json
import os
import stat
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import networkx as nx
import yaml

from hinst import paths
from hinst.tasks.language import BASE_VOCABULARY, lemmatize, phrase_key
from hinst.tasks.primitives import (
    NAME_RE,
    PLACEHOLDERS,
    SKILL_PREFIX,
    CallTemplate,
    is_skill,
    parse_call,
)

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

HEADER = """\
# The Hinst task graph (paper: Experimental Section "Task Planning and Task Graph", Fig. 6B, S2).
# Read and written by hinst.tasks.graph (TaskGraph.load / save); the planner adds tasks it learns
# from a human or an LLM, so this file is rewritten: keep notes in `description`, not in comments.
#
# tasks: name, aliases (words and phrases a command may use), and either `calls` (a leaf task: the
#   action-model-library primitives that realise it, with $placeholders) or plan relations.
#   Optional: for_each (repeat the task for every object it is about), ask {question, choices}
#   (ask the human, e.g. the food preference), params (default values of placeholders), bind
#   (object category -> placeholder a named object fills, e.g. {container: target}),
#   default_objects, holding (the object must be in the hand), about + specializes (a more
#   specific version of a task for these objects), internal (only reached through plan relations).
# objects: name, aliases, category; optional fixed (furniture or a person: never picked up),
#   skill (the learned skill that uses this tool), home (where tidying puts it), vessel (the
#   empty container it is), catalog (its name in data/objects.yaml, when it is there).
# relations: {from, relation, to, order, args}; relation is one of
#   plan   task -> subtask: the task invokes the subtask (in `order`; args bind its placeholders)
#   before object -> task: run the task before the object is handled (e.g. cake -> locate)
#   tool   object -> object: the tool needed to manipulate the object (e.g. cake -> tongs)
# Placeholders: $object $tool $target $source $person $surface $home.
"""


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


def _is_str_list(value: Any) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) and v.strip() for v in value)


def _suggest(name: str, candidates: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(candidates), n=3)
    return f" (did you mean {', '.join(close)}?)" if close else ""


def _check_name(name: Any, what: str) -> str:
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise GraphError(
            f"{what} name {name!r} must be lowercase letters, digits and _ (e.g. pick_up)"
        )
    return name


class _Dumper(yaml.SafeDumper):
    """Long strings (descriptions) in folded block style."""


def _represent_str(dumper: yaml.SafeDumper, value: str) -> yaml.ScalarNode:
    style = ">" if len(value) > 80 and "\n" not in value else None
    return dumper.represent_scalar("tag:yaml.org,2002:str", value, style=style)


_Dumper.add_representer(str, _represent_str)


class TaskGraph:
    """The task graph over a ``networkx.MultiDiGraph`` (attribute :attr:`g`).

    Node attributes: ``kind`` (task | object), ``aliases`` and the entity's other fields. Edge
    attributes: ``relation`` (plan | before | tool), ``order``, ``args`` (plan only).
    """

    def __init__(
        self,
        *,
        skills: Iterable[str] = (),
        rest: str | None = None,
        default_task: str | None = None,
        path: str | os.PathLike[str] | None = None,
    ) -> None:
        self.g: nx.MultiDiGraph = nx.MultiDiGraph()
        self.skills: tuple[str, ...] = tuple(skills)
        self.rest = rest
        self.default_task = default_task
        self.path: Path | None = Path(path) if path is not None else None
        self.lines: dict[str, int] = {}
        self._seq = 0
        self._lexicon: dict[tuple[str, ...], tuple[str, str]] | None = None
        self._vocabulary: frozenset[str] | None = None
        self._templates: dict[str, tuple[CallTemplate, ...]] = {}

    # ----------------------------------------------------------------- loading and saving
    @classmethod
    def load(cls, path: str | os.PathLike[str] | None = None) -> TaskGraph:
        """Read a graph file (default ``data/task_graph.yaml``)."""
        path = Path(path) if path is not None else paths.DATA / "task_graph.yaml"
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise GraphFileError(path, None, f"cannot read: {exc.strerror or exc}") from exc
        graph = cls.loads(text, source=str(path))
        graph.path = path
        return graph

    @classmethod
    def loads(cls, text: str, source: str = "<string>") -> TaskGraph:
        """Build a graph from YAML text; errors name ``source`` and the line."""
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
        return _Loader(source).build(cls, root)

    def copy(self) -> TaskGraph:
        """An independent copy (same path)."""
        other = TaskGraph(
            skills=self.skills, rest=self.rest, default_task=self.default_task, path=self.path
        )
        other.g = self.g.copy()
        for node in other.g.nodes:
            other.g.nodes[node].update(json.loads(json.dumps(dict(self.g.nodes[node]))))
        other.lines = dict(self.lines)
        other._seq = self._seq
        return other

    def to_dict(self) -> dict[str, Any]:
        """The file structure: version, skills, rest, default_task, tasks, objects, relations."""
        tasks = [self._entity_dict(n, TASK_KEYS) for n in self.tasks]
        objects = [self._entity_dict(n, OBJECT_KEYS) for n in self.objects]
        return {
            "version": FORMAT_VERSION,
            "skills": list(self.skills),
            "rest": self.rest,
            "default_task": self.default_task,
            "tasks": tasks,
            "objects": objects,
            "relations": [rel for _, rel in self._relation_dicts()],
        }

    def to_yaml(self) -> str:
        """The YAML text :meth:`save` writes (header comment, one relation per line)."""

        def dump(value: Any, flow: bool | None = None) -> str:
            return yaml.dump(
                value,
                Dumper=_Dumper,
                sort_keys=False,
                default_flow_style=flow,
                width=84,
                allow_unicode=True,
            )

        data = self.to_dict()
        out = [HEADER]
        for key in ("version", "skills", "rest", "default_task"):
            if data[key] is not None:
                out.append(dump({key: data[key]}, flow=None if key == "skills" else False))
        out.append("\ntasks:\n")
        out.append("\n".join(dump([t]) for t in data["tasks"]))
        out.append("\nobjects:\n")
        out.append("\n".join(dump([o]) for o in data["objects"]))
        out.append("\nrelations:\n")
        group = None
        for heading, rel in self._relation_dicts():
            if heading != group:
                out.append(f"# {heading}\n")
                group = heading
            line = dump(rel, flow=True).strip()
            out.append(f"- {line}\n")
        return "".join(out)

    def save(self, path: str | os.PathLike[str] | None = None) -> Path:
        """Write the graph atomically (temp file in the same folder, then ``os.replace``).

        A crash or error at any point leaves the previous file intact. Returns the path.
        """
        target = Path(path) if path is not None else self.path
        if target is None:
            raise GraphError("save(): no path given and the graph was not loaded from a file")
        text = self.to_yaml()
        TaskGraph.loads(text, source=f"{target} (about to be written)")  # never write garbage
        mode = 0o644
        with contextlib.suppress(OSError):
            mode = stat.S_IMODE(target.stat().st_mode)
        fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
                fh.flush()
                os.fsync(fh.fileno())
            os.chmod(tmp, mode)
            os.replace(tmp, target)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp)
            raise
        return target

    def to_graphml(self, path: str | os.PathLike[str]) -> Path:
        """Write GraphML (lists joined with '; ', mappings as JSON strings)."""
        out = nx.MultiDiGraph(name="hinst task graph")
        for node, attrs in self.g.nodes(data=True):
            flat: dict[str, Any] = {"name": node}
            for key, value in attrs.items():
                if value is None or key.startswith("_"):
                    continue
                if isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value):
                    flat[key] = "; ".join(value)
                elif isinstance(value, (dict, list, tuple)):
                    flat[key] = json.dumps(value)
                else:
                    flat[key] = value
            out.add_node(node, **flat)
        for u, v, attrs in self._edges():
            flat = {"relation": attrs["relation"], "order": int(attrs["order"])}
            if attrs.get("args"):
                flat["args"] = json.dumps(attrs["args"])
            out.add_edge(u, v, **flat)
        path = Path(path)
        nx.write_graphml(out, path)
        return path

    def to_cypher(self) -> str:
        """Neo4j statements (MERGE, safe to re-run) that rebuild this graph.

        Nodes get the labels ``Entity`` and ``Task`` or ``Object``; relationships are ``PLAN``,
        ``BEFORE`` and ``TOOL`` with an ``order`` property (and ``args`` as a JSON string).
        """

        def lit(value: Any) -> str:
            if isinstance(value, bool):
                return "true" if value else "false"
            if isinstance(value, (int, float)):
                return repr(value)
            if isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value):
                return "[" + ", ".join(lit(v) for v in value) + "]"
            if not isinstance(value, str):
                value = json.dumps(value, sort_keys=True)
            escaped = value.replace("\\", "\\\\").replace("'", "\\'").replace("\n", "\\n")
            return f"'{escaped}'"

        n_rel = sum(1 for _ in self._edges())
        lines = [
            f"// Hinst task graph: {len(self.tasks)} tasks, {len(self.objects)} objects, "
            f"{n_rel} relations.",
            "// Run with cypher-shell or paste into Neo4j Browser; MERGE makes it re-runnable.",
            "CREATE CONSTRAINT hinst_entity_name IF NOT EXISTS "
            "FOR (e:Entity) REQUIRE e.name IS UNIQUE;",
        ]
        for node, attrs in self.g.nodes(data=True):
            label = "Task" if attrs["kind"] == "task" else "Object"
            props = [
                f"e.{k} = {lit(v)}"
                for k, v in attrs.items()
                if k != "kind" and v not in (None, [], (), {}, False) and not k.startswith("_")
            ]
            sets = f" SET {', '.join(props)}" if props else ""
            lines.append(f"MERGE (e:Entity:{label} {{name: {lit(node)}}}){sets};")
        for u, v, attrs in self._edges():
            rel = attrs["relation"].upper()
            props = f"{{order: {int(attrs['order'])}}}"
            sets = f" SET r.args = {lit(attrs['args'])}" if attrs.get("args") else ""
            lines.append(
                f"MATCH (a:Entity {{name: {lit(u)}}}), (b:Entity {{name: {lit(v)}}}) "
                f"MERGE (a)-[r:{rel} {props}]->(b){sets};"
            )
        return "\n".join(lines) + "\n"

    # ----------------------------------------------------------------- editing
    def add_task(
        self,
        name: str,
        *,
        aliases: Sequence[str] = (),
        calls: Sequence[str] = (),
        plan: Sequence[str | tuple[str, Mapping[str, str]]] = (),
        **attrs: Any,
    ) -> None:
        """Add a task (leaf with ``calls``, or composite with ``plan`` subtasks in order).

        ``plan`` items are subtask names or ``(name, args)``. Other keyword arguments are the
        optional task fields (description, for_each, ask, params, bind, default_objects, about,
        specializes, holding, internal, source, command). Raises :class:`GraphError`; on error
        the graph is unchanged.
        """
        if calls and plan:
            raise GraphError(f"task {name!r}: give calls (a leaf) or plan (composite), not both")
        if not calls and not plan:
            raise GraphError(f"task {name!r} needs calls or plan subtasks")
        fields = {"aliases": list(aliases), "calls": list(calls), **attrs}
        self._add_entity("task", name, fields)
        try:
            for order, item in enumerate(plan, start=1):
                sub, args = (item, None) if isinstance(item, str) else item
                self.add_relation(name, "plan", sub, order=order, args=args)
            self._check_entity_refs(name)
            self.lexicon()
        except GraphError:
            self._remove(name)
            raise

    def add_object(self, name: str, *, aliases: Sequence[str] = (), **attrs: Any) -> None:
        """Add an object (fields: description, category, skill, home, vessel, catalog)."""
        self._add_entity("object", name, {"aliases": list(aliases), **attrs})
        try:
            self._check_entity_refs(name)
            self.lexicon()
        except GraphError:
            self._remove(name)
            raise

    def add_relation(
        self,
        src: str,
        relation: str,
        dst: str,
        *,
        order: int | None = None,
        args: Mapping[str, str] | None = None,
    ) -> None:
        """Add ``src -relation-> dst`` after checking kinds, order, args and cycles."""
        if relation not in RELATIONS:
            raise GraphError(
                f"unknown relation {relation!r}{_suggest(str(relation), RELATIONS)}; "
                f"known: {', '.join(RELATIONS)}"
            )
        for end in (src, dst):
            if not isinstance(end, str) or end not in self.g:
                raise GraphError(
                    f"{relation} relation {src!r} -> {dst!r}: {end!r} is not a defined entity"
                    + _suggest(str(end), self.g.nodes)
                )
        want_src, want_dst = RELATIONS[relation]
        if self.kind(src) != want_src or self.kind(dst) != want_dst:
            raise GraphError(
                f"{relation} relation {src!r} -> {dst!r} must go from a {want_src} to a "
                f"{want_dst} (got {self.kind(src)} -> {self.kind(dst)})"
            )
        if args is not None and relation != "plan":
            raise GraphError(
                f"{relation} relation {src!r} -> {dst!r}: only plan relations take args"
            )
        if args is not None:
            if not isinstance(args, Mapping):
                raise GraphError(f"plan relation {src!r} -> {dst!r}: args must be a mapping")
            for key, value in args.items():
                if key not in PLACEHOLDERS:
                    raise GraphError(
                        f"plan relation {src!r} -> {dst!r}: args key {key!r} is not a "
                        f"placeholder ({', '.join(PLACEHOLDERS)})"
                    )
                self._check_value(value, f"plan relation {src!r} -> {dst!r}: args {key}")
        same = [a for _, _, a in self._out(src, relation)]
        if order is None:
            order = max((a["order"] for a in same), default=0) + 1
        if isinstance(order, bool) or not isinstance(order, int) or order < 0:
            raise GraphError(f"{relation} relation {src!r} -> {dst!r}: order must be an int >= 0")
        if relation in ("plan", "before") and any(a["order"] == order for a in same):
            raise GraphError(
                f"{relation} relation {src!r} -> {dst!r}: {src!r} already has a {relation} "
                f"relation with order {order}"
            )
        if relation == "tool" and same:
            raise GraphError(f"tool relation {src!r} -> {dst!r}: {src!r} already has a tool")
        if relation in ("plan", "tool"):
            view = self._relation_view(relation)
            if src == dst or nx.has_path(view, dst, src):
                loop = [src] if src == dst else nx.shortest_path(view, dst, src)
                chain = " -> ".join([src, *loop]) if src != dst else f"{src} -> {src}"
                raise GraphError(f"{relation} relations form a cycle: {chain}")
        self._seq += 1
        attrs: dict[str, Any] = {"relation": relation, "order": order, "_seq": self._seq}
        if args:
            attrs["args"] = dict(args)
        self.g.add_edge(src, dst, **attrs)

    # ----------------------------------------------------------------- queries
    @property
    def tasks(self) -> list[str]:
        return [n for n, k in self.g.nodes(data="kind") if k == "task"]

    @property
    def objects(self) -> list[str]:
        return [n for n, k in self.g.nodes(data="kind") if k == "object"]

    @property
    def movable(self) -> list[str]:
        """Objects the hand may pick up (not ``fixed``)."""
        return [o for o in self.objects if not self.get(o, "fixed", False)]

    @property
    def tools(self) -> list[str]:
        """Objects used as tools (targets of tool relations, or category ``tool``)."""
        used = {v for _, v, a in self._edges() if a["relation"] == "tool"}
        return [o for o in self.objects if o in used or self.get(o, "category") == "tool"]

    def has_task(self, name: str) -> bool:
        return self.kind(name) == "task"

    def has_object(self, name: str) -> bool:
        return self.kind(name) == "object"

    def kind(self, name: str) -> str | None:
        return self.g.nodes[name]["kind"] if name in self.g else None

    def entity(self, name: str) -> dict[str, Any]:
        """A copy of the entity's attributes (KeyError if undefined)."""
        if name not in self.g:
            raise KeyError(f"no entity {name!r} in the task graph{_suggest(name, self.g.nodes)}")
        return {k: v for k, v in self.g.nodes[name].items() if not k.startswith("_")}

    def get(self, name: str, key: str, default: Any = None) -> Any:
        value = self.g.nodes[name].get(key, default) if name in self.g else default
        return default if value is None else value

    def aliases(self, name: str) -> list[str]:
        return list(self.get(name, "aliases", []))

    def subtasks(self, task: str) -> list[tuple[str, dict[str, str]]]:
        """The task's plan relations in order: ``(subtask, args)``."""
        rels = sorted(self._out(task, "plan"), key=lambda e: e[2]["order"])
        return [(v, dict(a.get("args") or {})) for _, v, a in rels]

    def before_tasks(self, obj: str) -> list[str]:
        """Tasks to run before ``obj`` is handled, in order."""
        return [v for _, v, a in sorted(self._out(obj, "before"), key=lambda e: e[2]["order"])]

    def tool_for(self, obj: str | None) -> str | None:
        """The tool needed to manipulate ``obj`` (tool relation), or None."""
        if obj is None or obj not in self.g:
            return None
        return next((v for _, v, _ in self._out(obj, "tool")), None)

    def skill_for(self, tool: str | None) -> str | None:
        return self.get(tool, "skill") if tool else None

    def calls(self, task: str) -> tuple[CallTemplate, ...]:
        """A leaf task's parsed call templates."""
        if task not in self._templates:
            self._templates[task] = tuple(parse_call(c) for c in self.get(task, "calls", []))
        return self._templates[task]

    def specializations(self, task: str) -> list[str]:
        return [t for t in self.tasks if self.get(t, "specializes") == task]

    def lexicon(self) -> dict[tuple[str, ...], tuple[str, str]]:
        """Every matchable phrase (lemmatized name or alias) -> ``(kind, entity)``.

        Raises :class:`GraphError` if two entities share a phrase.
        """
        if self._lexicon is None:
            lex: dict[tuple[str, ...], tuple[str, str]] = {}
            for node, attrs in self.g.nodes(data=True):
                phrases = list(attrs.get("aliases") or [])
                if not attrs.get("internal"):
                    phrases.insert(0, node)
                for phrase in phrases:
                    key = phrase_key(phrase)
                    if not key:
                        raise GraphError(f"{node!r}: alias {phrase!r} has no words", entity=node)
                    other = lex.get(key)
                    if other is not None and other[1] != node:
                        raise GraphError(
                            f"{attrs['kind']} {node!r}: alias {phrase!r} is already used by "
                            f"{other[0]} {other[1]!r}",
                            entity=node,
                        )
                    lex[key] = (attrs["kind"], node)
            self._lexicon = lex
            self._vocabulary = frozenset(
                {w for key in lex for w in key} | {lemmatize(w) for w in BASE_VOCABULARY}
            )
        return self._lexicon

    def vocabulary(self) -> frozenset[str]:
        """Lemmas the lemmatizer prefers: every word of the lexicon plus common verbs."""
        self.lexicon()
        assert self._vocabulary is not None
        return self._vocabulary

    def resolve(self, phrase: str, kind: str | None = None) -> str | None:
        """The entity a name or alias denotes, or None."""
        if phrase in self.g and (kind is None or self.kind(phrase) == kind):
            return phrase
        vocab = self.vocabulary()
        key = tuple(lemmatize(w, vocab) for w in phrase_key(phrase))
        entry = self.lexicon().get(key)
        if entry is None or (kind is not None and entry[0] != kind):
            return None
        return entry[1]

    def validate(self) -> None:
        """Check every cross-reference; raise :class:`GraphError` on the first problem."""
        for name in list(self.g.nodes):
            self._check_entity_refs(name)
        for key, what in (("rest", "object"), ("default_task", "task")):
            value = getattr(self, key)
            if value is not None and self.kind(value) != what:
                raise GraphError(f"{key}: {value!r} is not a defined {what}")
        for skill in self.skills:
            _check_name(skill, "skill")
        self.lexicon()

    # ----------------------------------------------------------------- internals
    def _edges(self) -> Iterable[tuple[str, str, dict[str, Any]]]:
        return sorted(self.g.edges(data=True), key=lambda e: e[2]["_seq"])

    def _out(self, node: str, relation: str) -> list[tuple[str, str, dict[str, Any]]]:
        if node not in self.g:
            return []
        return [
            (u, v, a) for u, v, a in self.g.out_edges(node, data=True) if a["relation"] == relation
        ]

    def _relation_view(self, relation: str) -> nx.DiGraph:
        view = nx.DiGraph()
        view.add_nodes_from(self.g.nodes)
        view.add_edges_from((u, v) for u, v, a in self._edges() if a["relation"] == relation)
        return view

    def _relation_dicts(self) -> list[tuple[str, dict[str, Any]]]:
        """Relations for the file, grouped: plan by task, then before, then tool."""
        node_rank = {n: i for i, n in enumerate(self.g.nodes)}
        rank = {"plan": 0, "before": 1, "tool": 2}
        edges = sorted(
            self._edges(),
            key=lambda e: (rank[e[2]["relation"]], node_rank[e[0]], e[2]["order"], e[2]["_seq"]),
        )
        out = []
        for u, v, a in edges:
            rel: dict[str, Any] = {"from": u, "relation": a["relation"], "to": v}
            if a["relation"] != "tool":
                rel["order"] = a["order"]
            if a.get("args"):
                rel["args"] = dict(a["args"])
            heading = f"{a['relation']}: {u}" if a["relation"] == "plan" else a["relation"]
            out.append((heading, rel))
        return out

    def _entity_dict(self, name: str, keys: Sequence[str]) -> dict[str, Any]:
        attrs = self.g.nodes[name]
        out: dict[str, Any] = {"name": name}
        for key in keys[1:]:
            value = attrs.get(key)
            if value in (None, False, [], {}, ()):
                continue
            out[key] = list(value) if isinstance(value, tuple) else value
        return out

    def _invalidate(self) -> None:
        self._lexicon = None
        self._vocabulary = None
        self._templates.clear()

    def _remove(self, name: str) -> None:
        if name in self.g:
            self.g.remove_node(name)
        self.lines.pop(name, None)
        self._invalidate()

    def _check_value(self, value: Any, where: str) -> None:
        if not isinstance(value, str) or not value:
            raise GraphError(f"{where}: {value!r} must be a $placeholder or an object name")
        if value.startswith("$"):
            if value[1:] not in PLACEHOLDERS:
                raise GraphError(
                    f"{where}: unknown placeholder {value} (known: "
                    + ", ".join("$" + p for p in PLACEHOLDERS)
                    + ")"
                )
        elif self.kind(value) != "object":
            raise GraphError(
                f"{where}: {value!r} is not a defined object{_suggest(value, self.objects)}"
            )

    def _add_entity(self, kind: str, name: Any, fields: Mapping[str, Any]) -> None:
        name = _check_name(name, kind)
        if name in self.g:
            first = self.lines.get(name)
            at = f" (first defined at line {first})" if first else ""
            raise GraphError(f"duplicate entity {name!r}{at}")
        keys = TASK_KEYS if kind == "task" else OBJECT_KEYS
        clean: dict[str, Any] = {"kind": kind}
        for key, value in fields.items():
            if key not in keys or key == "name":
                raise GraphError(
                    f"{kind} {name!r}: unknown field {key!r}{_suggest(key, keys)}; "
                    f"allowed: {', '.join(keys[1:])}"
                )
            if value is None:
                continue
            clean[key] = self._check_field(kind, name, key, value)
        clean.setdefault("aliases", [])
        self.g.add_node(name, **clean)
        self._invalidate()

    def _check_field(self, kind: str, name: str, key: str, value: Any) -> Any:
        where = f"{kind} {name!r}: {key}"
        if key in ("aliases", "calls", "default_objects", "about"):
            if not _is_str_list(value):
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
                or not _is_str_list(value.get("choices", []))
                or set(value) - {"question", "choices"}
            ):
                raise GraphError(f"{where} must be {{question: text, choices: [objects]}}")
            return {"question": value["question"], "choices": list(value.get("choices", []))}
        if key == "skill":
            if value not in self.skills:
                raise GraphError(
                    f"{where}: {value!r} is not in the skills list ({', '.join(self.skills)})"
                )
            return value
        if not isinstance(value, str) or not value.strip():
            raise GraphError(f"{where} must be a non-empty string")
        return value

    def _check_entity_refs(self, name: str) -> None:
        attrs = self.g.nodes[name]
        kind = attrs["kind"]
        where = f"{kind} {name!r}"

        def need(value: str, what: str, field_name: str) -> None:
            if self.kind(value) != what:
                pool = self.objects if what == "object" else self.tasks
                raise GraphError(
                    f"{where}: {field_name} {value!r} is not a defined {what}"
                    + _suggest(value, pool)
                )

        if kind == "task":
            has_calls = bool(attrs.get("calls"))
            has_plan = bool(self._out(name, "plan"))
            if has_calls and has_plan:
                raise GraphError(f"{where} has both calls and plan relations (choose one)")
            if not has_calls and not has_plan:
                raise GraphError(f"{where} has neither calls nor plan relations")
            for value in attrs.get("params", {}).values():
                self._check_value(value, f"{where}: params")
            for field_name in ("default_objects", "about"):
                for value in attrs.get(field_name, []):
                    need(value, "object", field_name)
            for value in attrs.get("ask", {}).get("choices", []):
                need(value, "object", "ask choice")
            if attrs.get("specializes"):
                need(attrs["specializes"], "task", "specializes")
            for template in self.calls(name):
                if is_skill(template.name) and template.name[len(SKILL_PREFIX) :] not in (
                    self.skills
                ):
                    raise GraphError(f"{where}: calls: unknown skill {template.name!r}")
                for param, value in template.args:
                    if param != "question":
                        self._check_value(value, f"{where}: calls: {template.render()}")
        else:
            for field_name in ("home", "vessel"):
                if attrs.get(field_name):
                    need(attrs[field_name], "object", field_name)


class _Loader:
    """YAML node tree -> TaskGraph, with line numbers for every problem."""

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

    @staticmethod
    def field_node(node: yaml.MappingNode, key: str) -> yaml.Node | None:
        for key_node, value_node in node.value:
            if isinstance(key_node, yaml.ScalarNode) and key_node.value == key:
                return value_node
        return None

    def items(self, node: yaml.Node | None, what: str) -> list[yaml.Node]:
        if node is None:
            return []
        if isinstance(node, yaml.ScalarNode) and node.value in ("", "~", "null"):
            return []
        if not isinstance(node, yaml.SequenceNode):
            raise self.fail(node, f"{what} must be a list")
        return list(node.value)

    def build(self, cls: type[TaskGraph], root: yaml.Node) -> TaskGraph:
        if not isinstance(root, yaml.MappingNode):
            raise self.fail(root, "the top level must be a mapping (version, tasks, objects, ...)")
        self.check_duplicate_keys(root)
        top: dict[str, yaml.Node] = {}
        for key_node, value_node in root.value:
            key = key_node.value
            if key not in TOP_KEYS:
                raise self.fail(
                    key_node,
                    f"unknown top-level key {key!r}{_suggest(str(key), TOP_KEYS)}; "
                    f"allowed: {', '.join(TOP_KEYS)}",
                )
            top[key] = value_node
        version = self.value(top["version"]) if "version" in top else FORMAT_VERSION
        if version != FORMAT_VERSION:
            raise self.fail(top.get("version"), f"version {version!r} (this reader: 1)")
        skills = self.value(top["skills"]) if "skills" in top else []
        if skills is None:
            skills = []
        if not _is_str_list(skills) or not all(NAME_RE.match(s) for s in skills):
            raise self.fail(top.get("skills"), "skills must be a list of names")
        scalars: dict[str, str | None] = {}
        for key in ("rest", "default_task"):
            value = self.value(top[key]) if key in top else None
            if value is not None and not isinstance(value, str):
                raise self.fail(top[key], f"{key} must be a name")
            scalars[key] = value
        graph = cls(skills=skills, rest=scalars["rest"], default_task=scalars["default_task"])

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
                    top[key], f"{key}: {value!r} is not a defined {what}{_suggest(value, pool)}"
                )
        try:
            graph.lexicon()
        except GraphError as exc:
            raise GraphFileError(self.source, graph.lines.get(exc.entity or ""), str(exc)) from None
        return graph


def load(path: str | os.PathLike[str] | None = None) -> TaskGraph:
    """Read the task graph (default ``hinst.paths.DATA / "task_graph.yaml"``)."""
    return TaskGraph.load(path)


def loads(text: str, source: str = "<string>") -> TaskGraph:
    """Build a task graph from YAML text."""
    return TaskGraph.loads(text, source)
