"""The benchmark runner: parallel, resumable, deterministic; bad input named; dask cluster."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from hinst.cli import main
from hinst.controllers import ControllerNameError, parse_controller
from hinst.experiments.benchmark import (
    BenchmarkError,
    TrialStore,
    make_trials,
    run_benchmark,
)

pytestmark = pytest.mark.sim


@pytest.fixture(scope="module")
def two_objects(catalog):
    return [catalog["tennis_ball"], catalog["building_block_arch"]]


def test_controller_names():
    assert parse_controller("HINST") == "hinst"
    assert parse_controller("fixed:0.50") == "fixed:0.5"
    with pytest.raises(ControllerNameError, match="valid: hinst, fixed, fixed:KP"):
        parse_controller("pid")
    with pytest.raises(ControllerNameError):
        parse_controller("fixed:-1")
    with pytest.raises(BenchmarkError, match="valid: hinst, fixed, fixed:KP"):
        make_trials([], ["pid"], 1)


def test_paired_seeds():
    trials = make_trials([], ["hinst"], 3)
    assert trials == []
    from hinst.objects import load_catalog

    t = make_trials([load_catalog()["egg"]], ["hinst", "fixed"], 2, base_seed=7)
    assert sorted({x.seed for x in t}) == [7000, 7001]  # trial k: same seed for each controller


def test_runs_resumes_and_repeats_exactly(tmp_path, two_objects):
    trials = make_trials(two_objects, ["fixed", "hinst"], 2, base_seed=1)
    a = run_benchmark(trials, tmp_path / "a", jobs=2, progress=False)
    assert len(a) == 8 and set(a.columns) >= {
        "object",
        "categories",
        "controller",
        "seed",
        "success",
        "failure",
        "duration_s",
        "peak_grip_force_n",
        "retries",
    }
    lines = (tmp_path / "a" / "trials.jsonl").read_text().splitlines()
    assert len(lines) == 8
    # resume: nothing left to do, same table
    b = run_benchmark(trials, tmp_path / "a", jobs=2, progress=False)
    assert (tmp_path / "a" / "trials.jsonl").read_text().splitlines() == lines
    assert a.drop(columns="wall_s").equals(b.drop(columns="wall_s"))
    # the same seed in a fresh folder gives the same results
    c = run_benchmark(trials, tmp_path / "c", jobs=1, progress=False)
    cols = ["object", "controller", "seed", "success", "failure", "peak_grip_force_n"]
    key = ["object", "controller", "seed"]
    pd.testing.assert_frame_equal(
        a[cols].sort_values(key).reset_index(drop=True),
        c[cols].sort_values(key).reset_index(drop=True),
    )


def test_interrupted_run_keeps_finished_trials(tmp_path, two_objects):
    trials = make_trials(two_objects, ["fixed"], 2)
    run_benchmark(trials[:3], tmp_path, jobs=1, progress=False)
    # a crash while writing left a torn last line
    with (tmp_path / "trials.jsonl").open("a") as f:
        f.write('{"key": "torn')
    assert len(TrialStore(tmp_path).load()) == 3
    table = run_benchmark(trials, tmp_path, jobs=1, progress=False)
    assert len(table) == 4
    rows = [
        json.loads(x)
        for x in (tmp_path / "trials.jsonl").read_text().splitlines()
        if x.startswith('{"key":"')
    ]
    assert len(rows) == 4


def test_folder_with_a_broken_object_runs_the_good_ones(tmp_path, capsys):
    objs = tmp_path / "objs"
    objs.mkdir()
    (objs / "good.yaml").write_text(
        "name: good_box\nshape: box\nsize_m: [0.05, 0.05, 0.05]\nmass_kg: 0.1\nfriction: 0.6\n"
    )
    (objs / "broken.yaml").write_text("name: broken\nshape: cube\nsize_m: [0.05]\n")
    code = main(
        [
            "benchmark",
            "--objects",
            str(objs),
            "--controllers",
            "fixed",
            "--trials",
            "1",
            "--out",
            str(tmp_path / "out"),
            "--jobs",
            "1",
            "--no-progress",
        ]
    )
    assert code == 0
    err = capsys.readouterr().err
    assert "broken.yaml" in err
    table = pd.read_csv(tmp_path / "out" / "results.csv")
    assert table.object.tolist() == ["good_box"]


def test_unknown_controller_on_the_command_line(tmp_path, capsys):
    code = main(["benchmark", "--controllers", "hinst,pid", "--out", str(tmp_path)])
    assert code == 2
    assert "valid: hinst, fixed" in capsys.readouterr().err


@pytest.mark.slow  # starts a local dask cluster (about 30 s)
def test_dask_backend_on_a_real_local_cluster(tmp_path, two_objects):
    from dask.distributed import LocalCluster

    trials = make_trials(two_objects[:1], ["fixed", "hinst"], 2, base_seed=3)
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        d = run_benchmark(
            trials,
            tmp_path / "dask",
            backend="dask",
            scheduler=cluster.scheduler_address,
            progress=False,
        )
    j = run_benchmark(trials, tmp_path / "joblib", jobs=1, progress=False)
    cols = ["object", "controller", "seed", "success", "peak_grip_force_n"]
    key = ["controller", "seed"]
    pd.testing.assert_frame_equal(
        d[cols].sort_values(key).reset_index(drop=True),
        j[cols].sort_values(key).reset_index(drop=True),
    )


def test_generate_objects_cli(tmp_path):
    assert main(["objects", "--generate", "4", "--seed", "2", "--out", str(tmp_path)]) == 0
    from hinst.objects import load_objects

    specs, errors = load_objects(tmp_path)
    assert len(specs) == 4 and not errors
    from hinst.generate import generate_objects

    assert generate_objects(4, 2) == generate_objects(4, 2)
    assert generate_objects(4, 2) != generate_objects(4, 3)


_RUN: list[str] = []


def _square(key: str, x: int) -> dict:
    _RUN.append(key)
    return {"key": key, "x": x * x}


def test_a_store_fills_only_the_calls_it_lacks_and_returns_them_in_order(tmp_path):
    # the benchmark scripts' resumable loop: a stored row is not run again
    store = TrialStore(tmp_path)
    store.append({"key": "b", "x": -1})  # stored before (by an earlier, interrupted run)
    calls = {k: (_square, k, x) for k, x in (("a", 2), ("b", 3), ("c", 4))}
    _RUN.clear()
    rows = store.fill(calls, jobs=1)
    assert [r["key"] for r in rows] == ["a", "b", "c"]
    assert [r["x"] for r in rows] == [4, -1, 16]  # b kept as stored
    assert sorted(_RUN) == ["a", "c"]
    _RUN.clear()
    assert store.fill(calls, jobs=1) == rows and _RUN == []  # a re-run runs nothing
    assert len(store.load()) == 3


def _labelled(label, name, seed, setting):
    key = f"{label}|{seed}|{format(setting, 'g') if isinstance(setting, float) else setting}"
    _RUN.append(key)
    return {"key": key, "name": name, "seed": seed, "setting": setting}


@pytest.mark.parametrize(("setting", "tag"), [(24.0, "24"), (0.5, "0.5"), ("on", "on")])
def test_a_sweep_runs_every_object_and_seed_of_a_setting_once(tmp_path, setting, tag):
    from hinst.experiments.sweeps import setting_trials

    objects = [("pen", "data/new_objects/pen.yaml"), ("notebook", "notebook")]
    _RUN.clear()
    rows = setting_trials(_labelled, objects, [0, 1], setting, tmp_path / "s", jobs=1)
    keys = [f"{o}|{s}|{tag}" for o in ("pen", "notebook") for s in (0, 1)]
    assert [r["key"] for r in rows] == keys and sorted(_RUN) == sorted(keys)
    assert rows[2]["name"] == "notebook" and rows[1]["seed"] == 1
    _RUN.clear()
    assert setting_trials(_labelled, objects, [0, 1], setting, tmp_path / "s", 1) == rows
    assert _RUN == []  # stored: a re-run runs nothing


def _judged(label, name, seed, setting):
    row = _labelled(label, name, seed, setting)
    row.update(object=label, success=seed % 2 == 0, failure=None if seed % 2 == 0 else "dropped")
    return row


def test_a_scripts_sweep_stores_each_setting_apart_and_prints_its_share(tmp_path, capsys):
    import argparse

    from hinst.experiments.sweeps import run_sweep

    args = argparse.Namespace(trials=2, seed=0, out=str(tmp_path), jobs=1)
    label = "sq {:g}".format

    def sweep():
        run_sweep(
            _judged,
            ["notebook"],
            ["pen"],
            args,
            [24.0, 0.0],
            "x",
            "edge pinch",
            "squeeze",
            label,
            len,
        )

    _RUN.clear()
    sweep()
    out = capsys.readouterr().out.splitlines()
    assert out[0] == f"edge pinch, hinst, 2 objects x 2 seeds; trials: {tmp_path}"
    assert out[1].startswith("  sq 24: picked  50.0%") and out[1].endswith("of 4")
    assert out[2].split() == ["notebook", "1", "of", "2", "(2);", "dropped", "1"]
    assert out[4].startswith("  sq 0: picked")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["squeeze-0", "squeeze-24"]
    assert len(_RUN) == 8
    _RUN.clear()
    sweep()
    assert _RUN == []  # stored: a re-run runs nothing


def test_the_benchmark_scripts_share_their_trial_options():
    import argparse

    from hinst.experiments.benchmark import add_trial_options

    ap = argparse.ArgumentParser()
    add_trial_options(ap, 2, "the study's 2")
    a = ap.parse_args([])
    assert (a.trials, a.seed, a.out, a.jobs) == (2, 0, None, -1)
    a = ap.parse_args(["--trials", "5", "--seed", "3", "--out", "x", "--jobs", "1"])
    assert (a.trials, a.seed, a.out, a.jobs) == (5, 3, "x", 1)
