"""One-shot teaching with tongs: demonstrations, VT vs VHT, skills, practice."""

from __future__ import annotations

import pytest

from hinst.experiments.teaching import (
    GestureFollowerPolicy,
    demonstrate,
    practice,
    step_rates,
    teach,
)
from hinst.experiments.tongs import lemon
from hinst.objects import practice_objects
from hinst.teaching.filming import DemoNoise
from hinst.teaching.skills import load_skill, save_skill
from hinst.tooluse import ToolPhase, ToolReading

pytestmark = pytest.mark.sim


def test_a_demonstration_yields_the_three_key_points():
    d = demonstrate(lemon(), seed=1)
    names = [k.name for k in d.key_points]
    assert names == ["grasp_tool", "squeeze", "release"]
    assert [k.relative_to for k in d.key_points] == ["tongs", "object", "tray"]
    assert d.observed_frames > 0.8 * d.frames


def test_demonstration_with_a_long_gap_still_teaches():
    noise = DemoNoise(drop_spans_s=((4.0, 5.5),))
    d = demonstrate(lemon(), seed=2, noise=noise)
    assert d.recovered.longest_gap_frames >= 40  # reported
    assert [k.name for k in d.key_points] == ["grasp_tool", "squeeze", "release"]
    run = teach("VHT", seed=2, noise=noise)
    assert run.picked_tongs


def test_vt_follower_rules_on_a_gesture_timeline():
    d = demonstrate(lemon(), seed=3)
    p = GestureFollowerPolicy(d)
    c = p.config

    def tick(phase, n=1):
        cmd = None
        for _ in range(n):
            cmd = p.update(ToolReading(0.0, [1.0] * 4, [0.6] * 4, [0.0] * 8, 0.0, phase))
        return cmd

    tick(ToolPhase.APPROACH, 5)
    assert p.kp == 0.0
    cmd = tick(ToolPhase.GRASP_TOOL, 40)  # picking: the preset picking grip
    assert p.kp == pytest.approx(c.kp_pick_nm_per_rad) and cmd.stable
    tick(ToolPhase.SQUEEZE, 40)  # forceful: up to the forceful grip
    assert p.kp == pytest.approx(c.kp_forceful_nm_per_rad)
    cmd = tick(ToolPhase.RELEASE, 200)  # relaxed: down to an open hand
    assert p.kp == 0.0 and cmd.closure == 0.0 and cmd.released


def test_vht_keeps_the_tongs_and_vt_drops_them_at_release(tmp_path):
    vht = teach("VHT", seed=0)
    vt = teach("VT", seed=0)
    assert (vht.picked_tongs, vht.picked_object) == (True, True)
    assert vht.failure in (None, "not_released")  # the tongs stay in the hand
    assert (vt.picked_tongs, vt.picked_object) == (True, True)
    assert not vt.released and vt.failure == "tongs_dropped"
    row = vht.row()  # the demonstration's key-point error and the robot's own sensing error
    assert row["squeeze_error_mm"] > 0 and 0 < row["sensed_pads_error_mm"] < 20
    rates = step_rates([vht, vt])
    assert rates.loc["VHT", "pick object with tongs"] == 1.0
    # the learned skill round-trips as JSON
    path = save_skill(vht.skill, tmp_path / "skill.json")
    again = load_skill(path)
    assert again == vht.skill and "tool_kp_nm_per_rad" in again.learned
    # VHT recorded its interaction experience; VT, by vision alone, has none
    grips = again.tool_use()
    assert grips["kp_contact_nm_per_rad"] > grips["kp_tool_nm_per_rad"] > 0
    assert len(again.interaction["record"]["angle_sum_rad"]) > 10
    assert vt.skill.interaction is None and vt.skill.tool_use() is None
    # practice on the lemon: what each skill file holds decides the second step
    lem = practice_objects()["lemon"]
    after_vht = practice("VHP", again, lem, seed=0)
    after_vt = practice("VHP", vt.skill, lem, seed=0)
    assert (after_vht.picked_tongs, after_vht.picked_object) == (True, True)
    assert after_vt.picked_tongs and not after_vt.picked_object


def test_bad_modes_are_named():
    with pytest.raises(ValueError, match="VT or VHT"):
        teach("VX", 0)


def test_teach_and_practice_on_the_command_line(tmp_path, capsys):
    import json

    from hinst.cli import main
    from hinst.paths import HANDS

    vt = tmp_path / "vt.json"
    assert (
        main(
            ["teach", "--demo", "synthetic", "--mode", "vt", "--seed", "0"]
            + ["--out", str(vt), "--json"]
        )
        == 0
    )
    d = json.loads(capsys.readouterr().out)
    assert [s["name"] for s in d["steps"]] == [
        "pick the tongs",
        "pick the object with them",
        "release it",
    ]
    assert d["interaction_experience"] is False and vt.exists()
    assert main(["practice", str(vt), "--object", "lemon", "--mode", "vhp", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["taught_with"] == "VT" and d["steps"][0]["success"] and not d["success"]
    # the robot's own sensing is recorded beside the outcome (the judge's measure, in mm)
    assert set(d["sensed_error_mm"]) == {"squeeze", "release", "pads"}
    assert all(0.0 < v < 20.0 for v in d["sensed_error_mm"].values()), d["sensed_error_mm"]
    # a real video of a hand: key points at its gesture changes, not a tongs skill
    video = tmp_path / "wave.json"
    assert (
        main(
            ["teach", str(HANDS / "video" / "asl_hand.25fps.mp4"), "--task", "wave"]
            + ["--out", str(video)]
        )
        == 0
    )
    skill = json.loads(video.read_text())
    assert skill["taught_with"] == "video" and len(skill["key_points"]) >= 2
    assert all(
        k["relative_to"] == "camera" and len(k["rotvec_rad"]) == 3 for k in skill["key_points"]
    )
    capsys.readouterr()
    assert main(["practice", str(video)]) == 2
    assert "lacks the key point" in capsys.readouterr().err
    (tmp_path / "no.json").write_text('{"format": "hinst-skill", "version": 1, "name": "old"}')
    assert main(["practice", str(tmp_path / "no.json")]) == 2
    assert "version 1" in capsys.readouterr().err
    assert main(["practice", str(vt), "--object", "pear"]) == 2
    assert "strawberry" in capsys.readouterr().err
