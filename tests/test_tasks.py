"""Task graph, command understanding and planning (paper: "Task Planning and Task Graph", 2.4)."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import threading
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import networkx as nx
import pytest

from hinst import paths
from hinst.tasks import planner as planner_module
from hinst.tasks.graph import GraphError, GraphFileError, TaskGraph, load, loads
from hinst.tasks.language import lemmatize, parse, strip_polite, tokenize
from hinst.tasks.llm import LLMConfig, LLMError, calls_from_answer
from hinst.tasks.planner import (
    NeedHelp,
    Plan,
    parse_teaching,
    plan,
    plan_request,
    plan_to_json,
    validate_calls,
)
from hinst.tasks.primitives import PrimitiveCall, parse_call
from hinst.tasks.score import format_score, score_planner

GRAPH_FILE = paths.DATA / "task_graph.yaml"
TEACH = "visual_locate(cup); pick(cup); hand_over(cup, human)"


@pytest.fixture(scope="module")
def graph() -> TaskGraph:
    return load()


@pytest.fixture
def graph_copy(tmp_path: Path) -> TaskGraph:
    """The project's graph, loaded from a copy in tmp_path (safe to learn into)."""
    target = tmp_path / "task_graph.yaml"
    shutil.copyfile(GRAPH_FILE, target)
    return load(target)


class Asker:
    """A scripted human: answers in order, records the questions."""

    def __init__(self, *answers: str) -> None:
        self.answers = list(answers)
        self.questions: list[str] = []

    def __call__(self, question: str) -> str:
        self.questions.append(question)
        return self.answers.pop(0) if self.answers else ""


def names(p: Plan) -> list[str]:
    return [c.name for c in p.calls]


# --------------------------------------------------------------------------- the graph
def test_graph_loads_with_the_papers_entities(graph: TaskGraph) -> None:
    for task in (
        "serve_breakfast",
        "pour_water",
        "deliver_medicine",
        "pick_up",
        "transport",
        "locate",
        "approach",
        "place",
        "hand_over",
        "tidy_table",
    ):
        assert graph.has_task(task), task
    for obj in (
        "cake",
        "egg",
        "orange",
        "bread",
        "tongs",
        "cup",
        "water_cup",
        "medicine_box",
        "tray",
        "plate",
    ):
        assert graph.has_object(obj), obj
    assert graph.tool_for("cake") == "tongs"
    assert graph.tool_for("egg") is None
    assert graph.before_tasks("cake")[0] == "locate"
    assert [t for t, _ in graph.subtasks("serve_breakfast")] == ["pick_up", "transport", "place"]
    assert graph.resolve("morning meal") == "serve_breakfast"
    assert graph.resolve("pills") == "medicine_box"
    assert graph.resolve("mug") == "cup"
    assert isinstance(graph.g, nx.MultiDiGraph)
    kinds = {k for _, k in graph.g.nodes(data="kind")}
    relations = {r for _, _, r in graph.g.edges(data="relation")}
    assert kinds == {"task", "object"} and relations == {"plan", "before", "tool"}


def test_yaml_round_trip(graph: TaskGraph, tmp_path: Path) -> None:
    again = loads(graph.to_yaml(), "roundtrip")
    assert again.to_dict() == graph.to_dict()
    saved = graph.save(tmp_path / "g.yaml")
    assert load(saved).to_dict() == graph.to_dict()


def test_graphml_and_cypher_exports(graph: TaskGraph, tmp_path: Path) -> None:
    path = graph.to_graphml(tmp_path / "g.graphml")
    back = nx.read_graphml(path)
    assert set(back.nodes) == set(graph.g.nodes)
    assert back.number_of_edges() == graph.g.number_of_edges()
    assert back.nodes["cake"]["kind"] == "object"
    cypher = graph.to_cypher()
    for entity in graph.g.nodes:
        assert f"{{name: '{entity}'}}" in cypher, entity
    assert cypher.count("MERGE (a)-[r:") == graph.g.number_of_edges()
    assert "[r:TOOL {order: 1}]" in cypher or "[r:TOOL {order:" in cypher
    assert "MERGE (e:Entity:Task {name: 'serve_breakfast'})" in cypher


def test_editing_api_validates(graph: TaskGraph) -> None:
    g = graph.copy()
    with pytest.raises(GraphError, match="unknown relation"):
        g.add_relation("cake", "needs", "tongs")
    with pytest.raises(GraphError, match="not a defined entity"):
        g.add_relation("serve_breakfast", "plan", "juggle")
    with pytest.raises(GraphError, match="cycle"):
        g.add_relation("pick_up", "plan", "serve_breakfast")
    with pytest.raises(GraphError, match="unknown primitive"):
        g.add_task("juggle", calls=["juggle($object)"])
    with pytest.raises(GraphError, match="duplicate entity"):
        g.add_task("locate", calls=["visual_locate($object)"])
    with pytest.raises(GraphError, match="already used"):
        g.add_task("grab_it", aliases=["bring"], calls=["pick($object)"])
    assert "grab_it" not in g.g and "juggle" not in g.g
    g.add_task("fetch_tray", aliases=["fetch the tray"], plan=["deliver"], default_objects=["tray"])
    assert g.subtasks("fetch_tray") == [("deliver", {})]
    assert graph.kind("fetch_tray") is None  # the copy is independent


# --------------------------------------------------------------------------- malformed files
MINI = """\
version: 1
skills: [tongs_pick]
rest: table
tasks:
- name: fetch
  aliases: [bring]
  for_each: true
  params: {person: human}
- name: pick_up
  calls: ['pick($object, tool=$tool)']
- name: hand_over
  calls: ['hand_over($object, $person)']
objects:
- name: cake
- name: tongs
  skill: tongs_pick
- name: table
  fixed: true
- name: human
  fixed: true
relations:
- {from: fetch, relation: plan, to: pick_up, order: 1}
- {from: fetch, relation: plan, to: hand_over, order: 2}
- {from: cake, relation: tool, to: tongs}
"""


def _with(line: str, after: str) -> tuple[str, int]:
    """MINI with ``line`` inserted after the line ``after``; returns (text, its line number)."""
    lines = MINI.splitlines()
    index = lines.index(after) + 1
    lines.insert(index, line)
    return "\n".join(lines) + "\n", index + 1


def test_mini_graph_is_valid() -> None:
    g = loads(MINI)
    p = plan("bring the cake", g)
    assert p.steps == [
        "pick(tongs)",
        "skill:tongs_pick(cake, tool=tongs)",
        "hand_over(cake, human, tool=tongs)",
        "place(tongs, table)",
    ]


@pytest.mark.parametrize(
    ("line", "after", "problem"),
    [
        (
            "- {from: cake, relation: needs, to: tongs}",
            "- {from: cake, relation: tool, to: tongs}",
            "unknown relation 'needs'",
        ),
        (
            "- {from: fetch, relation: plan, to: pick_upp, order: 3}",
            "- {from: cake, relation: tool, to: tongs}",
            "'pick_upp' is not a defined entity",
        ),
        (
            "- {from: hand_over, relation: plan, to: fetch, order: 1}",
            "- {from: cake, relation: tool, to: tongs}",
            "cycle: hand_over -> fetch -> hand_over",
        ),
        ("- name: cake", "  skill: tongs_pick", "duplicate entity 'cake'"),
        ("\t- name: egg", "- name: cake", "bad YAML"),
        ("  aliases: [carry]", "  params: {person: human}", "duplicate key 'aliases'"),
        ("  colour: red", "- name: cake", "unknown field 'colour'"),
        (
            "- {from: tongs, relation: plan, to: fetch}",
            "- {from: cake, relation: tool, to: tongs}",
            "must go from a task to a task",
        ),
    ],
)
def test_malformed_graph_names_file_and_line(line: str, after: str, problem: str) -> None:
    text, line_no = _with(line, after)
    with pytest.raises(GraphFileError) as info:
        loads(text, source="broken.yaml")
    err = info.value
    assert err.line == (line_no - 1 if problem.startswith("unknown field") else line_no)
    assert problem in str(err)
    assert str(err).startswith(f"broken.yaml, line {err.line}:")


def test_malformed_entity_level_problems_name_the_entity_line() -> None:
    text, line_no = _with(
        "- name: carry\n  aliases: [bring]\n  calls: [move_hand($target)]",
        "  calls: ['hand_over($object, $person)']",
    )
    with pytest.raises(GraphFileError, match="already used by task 'fetch'") as info:
        loads(text, "f.yaml")
    assert info.value.line == line_no
    text, line_no = _with("- name: idle", "  calls: ['hand_over($object, $person)']")
    with pytest.raises(GraphFileError, match="neither calls nor plan") as info:
        loads(text, "f.yaml")
    assert info.value.line == line_no
    with pytest.raises(GraphFileError, match="empty"):
        loads("", "f.yaml")


# --------------------------------------------------------------------------- language
@pytest.mark.parametrize(
    ("word", "lemma"),
    [
        ("eggs", "egg"),
        ("oranges", "orange"),
        ("boxes", "box"),
        ("glasses", "glass"),
        ("pieces", "piece"),
        ("tongs", "tongs"),
        ("brought", "bring"),
        ("bringing", "bring"),
        ("serving", "serve"),
        ("poured", "pour"),
        ("tidied", "tidy"),
        ("putting", "put"),
        ("located", "locate"),
    ],
)
def test_lemmatizer(graph: TaskGraph, word: str, lemma: str) -> None:
    assert lemmatize(word, graph.vocabulary()) == lemma


def test_polite_phrases_are_stripped() -> None:
    for text in ("could you please", "I'd like", "can you", "would you mind", "please"):
        rest, removed = strip_polite(tokenize(f"{text} bring the cake"))
        assert rest == ["bring", "the", "cake"], text
        assert removed


@pytest.mark.parametrize(
    ("text", "tasks", "objects"),
    [
        ("bring me two eggs and an orange", ("deliver",), ("egg", "orange")),
        ("Could you please fetch the boxes of medicine?", ("deliver",), ("medicine_box",)),
        ("I'd like two pieces of cake", (), ("cake",)),
        ("Would you mind pouring water into the glass", ("pour_water",), ("cup",)),
        ("he brought me a cup of water", ("deliver",), ("water_cup",)),
        ("serving breakfast now", ("serve_breakfast",), ()),
        ("hand me my pills", ("deliver",), ("medicine_box",)),
        ("I'm hungry", ("serve_breakfast",), ()),
        ("can you tidy up the kitchen table", ("tidy_table",), ("table",)),
    ],
)
def test_parse_plurals_synonyms_polite(
    graph: TaskGraph, text: str, tasks: tuple[str, ...], objects: tuple[str, ...]
) -> None:
    parsed = parse(text, graph)
    assert parsed.tasks == tasks
    assert parsed.objects == objects


def test_parse_counts_and_unknown_words(graph: TaskGraph) -> None:
    parsed = parse("bring me two eggs and an orange", graph)
    assert parsed.counts == {"egg": 2, "orange": 1}
    assert parsed.verbs == ("bring",)
    parsed = parse("sing a song", graph)
    assert parsed.unknown_words == ("sing", "song") and not parsed.understood


# --------------------------------------------------------------------------- planning
def _picks(p: Plan) -> list[PrimitiveCall]:
    return [c for c in p.calls if c.name == "pick" or c.name.startswith("skill:")]


def test_serve_breakfast_plan_follows_the_graph(graph: TaskGraph) -> None:
    p = plan("serve me breakfast", graph, prefer=["cake", "egg", "orange"])
    assert p.tasks == ("serve_breakfast",) and p.source == "graph"
    assert p.preference == ("cake", "egg", "orange")
    by_object = {c.object: c for c in _picks(p) if c.object != "tongs"}
    assert by_object["cake"] == PrimitiveCall("skill:tongs_pick", object="cake", tool="tongs")
    assert by_object["egg"] == PrimitiveCall("pick", object="egg")
    assert by_object["orange"] == PrimitiveCall("pick", object="orange")
    calls = list(p.calls)
    assert calls.index(PrimitiveCall("pick", object="tongs")) < calls.index(by_object["cake"])
    for food in ("cake", "egg", "orange"):
        i = calls.index(by_object[food])
        # located before it is picked, and no release of it in between
        assert PrimitiveCall("visual_locate", object=food) in calls[:i]
        after = calls[i + 1 :]
        j = next(k for k, c in enumerate(after) if c.name == "place" and c.object == food)
        assert PrimitiveCall("move_hand", target="human") in after[:j]
        assert after[j].target == "plate"
    assert PrimitiveCall("place", object="cake", target="plate", tool="tongs") in calls
    # the tongs go down before the egg is picked by hand
    assert calls.index(PrimitiveCall("place", object="tongs", target="table")) < calls.index(
        by_object["egg"]
    )
    assert not validate_calls(p.calls, graph)


def test_serve_breakfast_asks_the_preference(graph: TaskGraph) -> None:
    ask = Asker("an orange and some cake, please")
    p = plan("I'm hungry, serve me breakfast", graph, ask=ask)
    assert "breakfast" in ask.questions[0] and p.preference == ("orange", "cake")
    assert p.questions[0][1] == "an orange and some cake, please"
    assert [c.object for c in _picks(p)] == ["orange", "tongs", "cake"]
    with pytest.raises(NeedHelp, match="breakfast"):
        plan("serve me breakfast", graph)
    with pytest.raises(NeedHelp, match="not one of the choices"):
        plan("serve me breakfast", graph, prefer=["tongs"])


def test_pour_water_and_medicine_plans(graph: TaskGraph) -> None:
    p = plan("pour me a glass of water", graph)
    assert p.tasks == ("pour_water",)
    assert p.steps == [
        "visual_locate(cup)",
        "visual_locate(pitcher)",
        "approach(pitcher)",
        "pick(pitcher)",
        "pour(pitcher, cup)",
        "place(pitcher, table)",
    ]
    p = plan("hand me my pills", graph)
    assert p.tasks == ("deliver_medicine",)
    assert p.steps == [
        "visual_locate(medicine_box)",
        "approach(medicine_box)",
        "pick(medicine_box)",
        "approach(human)",
        "move_hand(human)",
        "hand_over(medicine_box, human)",
    ]
    p = plan("please pour water and then bring me my medicine", graph)
    assert p.tasks == ("pour_water", "deliver_medicine")


def test_plurals_synonyms_and_politeness_plan_the_same(graph: TaskGraph) -> None:
    base = plan("bring me the box of medicine", graph).steps
    for text in (
        "could you please bring me my pills",
        "would you mind fetching my medication",
        "I'd like my meds",
        "can you give me the medicine boxes",
    ):
        p = plan(text, graph)
        assert p.tasks == ("deliver_medicine",), text
        assert p.steps == base, text
    p = plan("bring me two eggs and an orange", graph)
    assert [c.object for c in _picks(p)] == ["egg", "egg", "orange"]
    assert plan("could you tidy the table", graph).tasks == ("tidy_table",)


def test_tool_relation_is_used_for_a_single_pick(graph: TaskGraph) -> None:
    p = plan("pick up the pieces of cake", graph)
    assert p.steps[-1] == "skill:tongs_pick(cake, tool=tongs)"
    p = plan("put the cake on the plate", graph)
    assert p.steps[-2:] == ["place(cake, plate, tool=tongs)", "place(tongs, table)"]


def test_need_help_without_anyone_to_ask(graph: TaskGraph) -> None:
    with pytest.raises(NeedHelp) as info:
        plan("sing a song", graph)
    message = str(info.value)
    assert "'sing'" in message and "'song'" in message
    assert "serve_breakfast" in message and "pour_water" in message
    assert info.value.unknown_words == ("sing", "song")
    with pytest.raises(NeedHelp, match="I know egg"):
        plan("throw the egg away", graph)


def test_human_answer_is_learned_saved_and_reused(graph_copy: TaskGraph) -> None:
    path = graph_copy.path
    assert path is not None
    before = path.read_text()
    ask = Asker(TEACH)
    first = plan("sing a song", graph_copy, ask=ask)
    assert first.source == "human"
    assert first.steps == ["visual_locate(cup)", "pick(cup)", "hand_over(cup, human)"]
    assert "sing a song" in ask.questions[0]
    text = path.read_text()
    assert text != before and "sing_song" in text
    again = load(path)
    assert again.aliases("sing_song") == ["sing"] and again.get("sing_song", "source") == "human"
    second = plan("sing a song", again)  # no one to ask: it must come from the graph
    assert second.source == "graph" and second.tasks == ("sing_song",)
    assert second.steps == first.steps


def test_learned_task_generalises_over_its_object(graph_copy: TaskGraph) -> None:
    ask = Asker("pick(egg); move_hand(table); place(egg, table)")
    first = plan("throw the egg", graph_copy, ask=ask)
    assert first.source == "human" and "pick(egg)" in first.steps
    second = plan("throw the orange", load(graph_copy.path))
    assert second.source == "graph"
    assert second.steps == [
        "visual_locate(orange)",
        "approach(orange)",
        "pick(orange)",
        "move_hand(table)",
        "place(orange, table)",
    ]


def test_bad_human_answers_are_rejected(graph: TaskGraph) -> None:
    with pytest.raises(ValueError, match="unknown primitive"):
        parse_teaching("juggle(cup)", graph)
    with pytest.raises(ValueError, match="not an object"):
        parse_teaching("pick(unicorn)", graph)
    with pytest.raises(ValueError, match="cannot be picked up"):
        parse_teaching("pick(table)", graph)
    assert parse_teaching("deliver", graph) == ("plan", ["deliver"])
    ask = Asker("launch(rocket)", "")
    with pytest.raises(NeedHelp, match="rejected"):
        plan("sing a song", graph.copy(), ask=ask, learn=False)
    assert len(ask.questions) == 2 and "did not work" in ask.questions[1]


def test_crash_during_save_leaves_the_file_intact(
    graph_copy: TaskGraph, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = graph_copy.path
    assert path is not None
    original = path.read_bytes()
    graph_copy.add_task("wave", aliases=["wave"], calls=['ask_human("Hello!")'])

    def crash(src: str, dst: str) -> None:
        raise OSError("simulated crash")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="simulated crash"):
        graph_copy.save()
    assert path.read_bytes() == original
    assert sorted(p.name for p in path.parent.iterdir()) == [path.name]  # no temp file left
    monkeypatch.undo()
    graph_copy.save()
    assert load(path).has_task("wave")


# --------------------------------------------------------------------------- the LLM fallback
@contextlib.contextmanager
def llm_server(body: bytes | str) -> Iterator[str]:
    """A local OpenAI-style endpoint answering every POST with ``body`` (str: as the message)."""
    if isinstance(body, str):
        payload = json.dumps({"choices": [{"message": {"role": "assistant", "content": body}}]})
        raw = payload.encode()
    else:
        raw = body
    seen: list[dict] = []

    class Handler(BaseHTTPRequestHandler):
        def do_POST(self) -> None:  # noqa: N802 (http.server API)
            length = int(self.headers.get("Content-Length", 0))
            seen.append(json.loads(self.rfile.read(length)))
            self.send_response(200)
            self.send_header("Content-Type", "application/json")
            self.send_header("Content-Length", str(len(raw)))
            self.end_headers()
            self.wfile.write(raw)

        def log_message(self, *args: object) -> None:
            pass

    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=server.serve_forever, args=(0.02,), daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join(timeout=5)
    assert seen and seen[0]["messages"][1]["content"] == "Command: sing a song"


def test_unreachable_llm_falls_back_to_the_human(graph: TaskGraph) -> None:
    llm = LLMConfig(base_url="http://127.0.0.1:9", model="m", api_key_env=None, timeout_s=0.5)
    ask = Asker(TEACH)
    p = plan("sing a song", graph.copy(), ask=ask, llm=llm, learn=False)
    assert p.source == "human" and len(ask.questions) == 1
    assert any("unreachable" in n for n in p.notes)


@pytest.mark.parametrize(
    "answer",
    [
        b"<html>garbage, not JSON</html>",
        "Sure! First you should sing loudly, then bow.",
        '[{"name": "launch_missiles", "object": "cake"}]',
        '[{"name": "pick", "object": "unicorn"}]',
        '[{"name": "pick", "object": "cup", "code": "import os"}]',
    ],
)
def test_nonsense_llm_answers_are_rejected(graph: TaskGraph, answer: bytes | str) -> None:
    ask = Asker(TEACH)
    with llm_server(answer) as url:
        llm = LLMConfig(base_url=url, model="m", api_key_env=None, timeout_s=5)
        p = plan("sing a song", graph.copy(), ask=ask, llm=llm, learn=False)
    assert p.source == "human" and len(ask.questions) == 1
    assert any(n.startswith("LLM:") for n in p.notes)


def test_a_valid_llm_answer_is_used_and_learned(graph_copy: TaskGraph) -> None:
    answer = "```json\n" + json.dumps([{"name": "ask_human", "text": "Which song?"}]) + "\n```"
    with llm_server(answer) as url:
        llm = LLMConfig(base_url=url + "/v1", model="m", api_key_env=None, timeout_s=5)
        p = plan("sing a song", graph_copy, llm=llm)
    assert p.source == "llm" and p.steps == ['ask_human("Which song?")']
    assert plan("sing a song", load(graph_copy.path)).source == "graph"


def test_llm_answer_validation(graph: TaskGraph) -> None:
    calls = calls_from_answer('[{"name": "pick", "object": "egg"}]', graph)
    assert calls == (PrimitiveCall("pick", object="egg"),)
    for bad in ("[]", "{}", "[1, 2]", '[{"name": "pick"}]', '[{"name": "pour", "object": "cup"}]'):
        with pytest.raises(LLMError):
            calls_from_answer(bad, graph)
    assert LLMConfig.from_env({}) is None
    cfg = LLMConfig.from_env({"HINST_LLM_BASE_URL": "http://x/v1", "HINST_LLM_TIMEOUT_S": "3"})
    assert cfg is not None and cfg.url == "http://x/v1/chat/completions" and cfg.timeout_s == 3


# --------------------------------------------------------------------------- output, CLI, score
def test_plan_to_json_and_call_syntax(graph: TaskGraph) -> None:
    p = plan("serve me breakfast", graph, prefer="cake,egg")
    data = plan_to_json(p)
    assert json.loads(json.dumps(data)) == data
    assert data["tasks"] == ["serve_breakfast"] and data["source"] == "graph"
    assert data["calls"][0] == {
        "name": "visual_locate",
        "object": "tongs",
        "tool": None,
        "target": None,
        "text": None,
    }
    assert parse_call("pick($object, tool=$tool)").render() == "pick($object, tool=$tool)"
    with pytest.raises(ValueError, match="unknown placeholder"):
        parse_call("pick($thing)")


def test_plan_request(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv("HINST_LLM_BASE_URL", raising=False)
    out = plan_request("serve me breakfast", ["cake", "egg", "orange"])
    assert out["ok"] and out["tasks"] == ["serve_breakfast"]
    assert out == {
        "ok": True,
        **plan_to_json(plan("serve me breakfast", load(), "cake,egg,orange")),
    }
    out = plan_request("sing a song")
    assert not out["ok"] and out["error"] == "need_help" and "sing" in out["message"]
    assert set(out) == {"ok", "command", "error", "message", "unknown_words", "known_tasks"}
    assert out["unknown_words"] == ["sing", "song"] and "serve_breakfast" in out["known_tasks"]
    # with someone to ask: the answer is learned and saved to the graph (in a copy here)
    shutil.copyfile(GRAPH_FILE, tmp_path / "task_graph.yaml")
    monkeypatch.setattr(paths, "DATA", tmp_path)
    ask = Asker(TEACH)
    out = plan_request("sing a song", None, ask=ask)
    assert out["ok"] and out["source"] == "human" and "sing a song" in ask.questions[0]
    assert out["questions"] == [{"question": ask.questions[0], "answer": TEACH}]
    assert "sing_song" in (tmp_path / "task_graph.yaml").read_text()
    assert "sing_song" not in GRAPH_FILE.read_text()
    assert planner_module.load().path == tmp_path / "task_graph.yaml"
    (tmp_path / "task_graph.yaml").write_text("version: 1\ntasks: 3\n")
    out = plan_request("sing a song")
    assert out["error"] == "graph_file" and "line 2: tasks must be a list" in out["message"]


def test_cli_asks_on_stderr_and_reads_stdin(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from hinst.cli_commands import _ask_stdin

    monkeypatch.setattr("builtins.input", lambda *a: TEACH)
    assert _ask_stdin("What should I do?") == TEACH
    assert capsys.readouterr().err == "What should I do?\n"

    def eof(*a: object) -> str:
        raise EOFError

    monkeypatch.setattr("builtins.input", eof)
    assert _ask_stdin("Anyone?") == ""


def test_scorer_on_the_commands_file(graph: TaskGraph) -> None:
    score = score_planner(graph=graph)
    totals = score["totals"]
    print("\n" + format_score(score))
    assert totals["n"] >= 30 and totals["n_help"] >= 5
    assert totals["plan_success_rate"] >= 0.9
    assert totals["parsed_rate"] >= 0.9
    assert totals["executable"] == totals["n_planned"]
    assert graph.to_dict() == load().to_dict()  # scoring never changes the graph


def test_the_task_graph_figure_is_drawn_the_same_every_time():
    """Across processes too: set and dict orders follow the string hash seed, which differs per
    process unless pinned. The layout (the labels' positions) and the picture itself: drawn in
    a subgraph's set order, what overlapped what changed 4 pixels of it between seeds 1 and 2."""
    import os
    import subprocess
    import sys

    code = (
        "import hashlib\n"
        "import matplotlib; matplotlib.use('Agg')\n"
        "from hinst.plots import fig6b_task_graph\n"
        "from hinst.tasks.graph import load\n"
        "fig = fig6b_task_graph(load(), 'serve_breakfast')\n"
        "print(sorted((t.get_text(), *(round(v, 6) for v in t.get_position()))"
        " for t in fig.axes[0].texts))\n"
        "fig.canvas.draw()\n"
        "print(hashlib.sha256(bytes(fig.canvas.buffer_rgba())).hexdigest())\n"
    )
    outs = []
    for seed in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        run = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True
        )
        outs.append(run.stdout)
    assert "serve_breakfast" in outs[0]
    assert outs[0] == outs[1]
