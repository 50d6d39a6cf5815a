"""The benchmark scripts explain themselves and refuse bad options by name (no simulation)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"
SCRIPTS = sorted(BENCHMARKS.glob("*.py"))


def run_script(script: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(script), *args], capture_output=True, text=True, timeout=120
    )


def test_there_are_benchmark_scripts():
    assert len(SCRIPTS) >= 9 and BENCHMARKS / "push_reaction.py" in SCRIPTS


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.stem)
def test_every_benchmark_script_has_a_help(script):
    out = run_script(script, "--help")
    assert out.returncode == 0, out.stderr
    assert "usage:" in out.stdout and len(out.stdout.splitlines()) > 5


@pytest.mark.parametrize(
    ("script", "args", "message"),
    [
        ("push_reaction", ("--carry-factors", "0.5"), "--carry-factors must each be >= 1"),
        (
            "push_reaction",
            ("--carry-factors", "two"),
            "--carry-factors: comma-separated numbers, got 'two'",
        ),
        ("push_reaction", ("--jumps", "5,x"), "--jumps: comma-separated whole numbers, got '5,x'"),
        ("push_reaction", ("--jumps", "-1"), "--jumps must be >= 0"),
        (
            "edge_squeeze",
            ("--squeeze-mm", "x"),
            "--squeeze-mm: comma-separated numbers of millimetres, got 'x'",
        ),
        ("edge_squeeze", ("--squeeze-mm", "0,60"), "--squeeze-mm must lie in 0..48 mm"),
        ("edge_squeeze", ("--trials", "0"), "--trials be >= 1"),
        ("edge_tip_up", ("--angles", "0,120"), "--angles must lie in 0..90 degrees"),
        ("edge_tip_up", ("--angles", "flat"), "--angles: comma-separated numbers of degrees"),
        ("side_pinch_depth", ("--at-palm", "yes"), "--at-palm: on, off or on,off (got 'yes')"),
        ("fingertip_resume", ("--wait-s", "3"), "--wait-s must lie in 0..2 s"),
        ("fingertip_resume", ("--wait-s", "x"), "--wait-s: comma-separated numbers of seconds"),
        ("edge_heavy", ("--controllers", "hinst,firm"), "--controllers: unknown controller 'firm'"),
        (
            "edge_heavy",
            ("--controllers", "fixed:-1"),
            "--controllers: controller 'fixed:-1': fixed:KP needs a finite grip gain KP > 0",
        ),
        ("edge_heavy", ("--trials", "0"), "--trials must be >= 1"),
        ("edge_hold", ("--friction", "x"), "--friction: comma-separated numbers of coefficients"),
        ("edge_hold", ("--masses-kg", "0.2,5"), "--masses-kg must lie in 0.01..3 kg"),
        ("edge_hold", ("--kp", "0"), "--kp must be > 0 N m/rad"),
        ("stick_drag", ("--rule", "maybe"), "--rule: on, off or on,off (got 'maybe')"),
        ("stick_drag", ("--trials", "0"), "--trials must be >= 1"),
        ("stick_drag", ("--jobs", "0"), "a number of workers is a positive integer"),
        ("push_reaction", ("--seed", "-3"), "a seed is a non-negative integer, got -3"),
        ("physics_presets", ("--jobs", "-2"), "a number of workers is a positive integer"),
        ("pickup_speed", ("--jobs", "0"), "a number of workers is a positive integer"),
        ("wrap_far_side", ("--jobs", "0"), "a number of workers is a positive integer"),
        ("light_bodies", ("--generate-seed", "-1"), "a seed is a non-negative integer, got -1"),
    ],
)
def test_a_benchmark_script_refuses_bad_options_by_name(script, args, message):
    out = run_script(BENCHMARKS / f"{script}.py", *args)
    assert out.returncode == 2
    assert message in out.stderr
