"""The house's layers, read from the source (AST): pybullet only under hinst/sim; the pure core
never reaches the simulator or the experiments; tasks and teaching never reach experiments, the
CLI or the plots; no import cycles."""

from __future__ import annotations

import networkx as nx
import pytest

from hinst.modules import all_modules, closure, imports_of

PURE = (
    "hinst.objects",
    "hinst.sensor",
    "hinst.cognition",
    "hinst.instinct",
    "hinst.controllers",
    "hinst.fixed_grip",
    "hinst.romano",
    "hinst.grasp",
    "hinst.hand_model",
    "hinst.geometry",
    "hinst.tooluse",
    "hinst.tool_policies",
    "hinst.tool_postures",
    "hinst.perception",
    "hinst.calibration",  # the thresholds file and ThresholdSVM
    "hinst.atomic",
    "hinst.paths",
)


def test_the_import_reader_sees_imports():
    # a reader that found nothing would pass every rule below: check it on known edges
    assert "pybullet" in imports_of("hinst.sim.world")
    assert "hinst.experiments.episode" in imports_of("hinst.experiments.pickup")
    assert "hinst.sim.world" in imports_of("hinst.experiments.pickup")  # a lazy import counts
    assert "hinst.experiments.pickup" in closure("hinst.experiments.benchmark")
    assert "hinst.sim" in closure("hinst.experiments.benchmark")  # package __init__ runs


def test_pybullet_only_under_sim():
    outside = [m for m in all_modules() if "pybullet" in imports_of(m)]
    assert outside and all(m.startswith("hinst.sim") for m in outside), outside


@pytest.mark.parametrize("module", PURE)
def test_pure_modules_never_reach_the_simulator_or_the_experiments(module):
    reached = closure(module)
    bad = sorted(m for m in reached if m.startswith(("hinst.sim", "hinst.experiments")))
    assert not bad, f"{module} reaches {bad}"
    assert not any("pybullet" in imports_of(m) for m in reached)


@pytest.mark.parametrize("package", ("hinst.tasks", "hinst.teaching"))
def test_tasks_and_teaching_stay_below_experiments_cli_and_plots(package):
    for module in (m for m in all_modules() if m.startswith(package)):
        bad = sorted(
            m
            for m in closure(module)
            if m.startswith(("hinst.experiments", "hinst.sim", "hinst.plots"))
            or m in ("hinst.cli", "hinst.cli_commands")
        )
        assert not bad, f"{module} reaches {bad}"


def test_the_grasp_planner_cannot_read_an_object_spec():
    # it plans from what the camera located (hinst.perception.Located), never the object's spec
    assert "hinst.objects" not in closure("hinst.grasp")
    assert "hinst.objects" not in closure("hinst.perception")


def test_no_import_cycles():
    g = nx.DiGraph()
    for m in all_modules():
        g.add_node(m)
        g.add_edges_from((m, d) for d in imports_of(m) if d.startswith("hinst"))
    cycles = list(nx.simple_cycles(g))
    assert not cycles, cycles[:5]
