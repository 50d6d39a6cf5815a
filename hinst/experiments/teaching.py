"""One-shot teaching with tongs, skill learning and practice (paper Fig. 5, Table S2; SPEC 7).

A **demonstration** is a human hand moved through the tongs task (`tongs_demo_script`), with a
person's variability (each stretch of the motion 20 % faster or slower, each key position off by
a few millimetres; seeded), filmed at 30 Hz by a pinhole camera with detection noise, jitter and
dropped frames (`render_demo`) and read back exactly as a real video would be after the landmark
stage (`recover_demo`: EPnP pose, smoothing, fuzzy posture with hysteresis).

From it the robot takes the **key points** (where the gesture changes: grasp the tongs, squeeze
the object, release over the tray) and which object each acts on. As in the paper ("the
key-points' positions were aligned with the objects' positions", located beforehand with the
RGB-D camera), each key point is aligned with the object it belongs to: the robot puts its tool
where its *visual locating* (`hinst.perception.locate_object` on a rendered RGB-D frame) says the
object and the tray are, so its placement error is the locating error, not the demonstration's
(whose camera depth error alone is 1-3 cm; it is recorded beside each run). And it follows the
**gestures**:

* **VT** (vision only, :class:`GestureFollowerPolicy`, the paper's rule): relaxed -> picking
  starts a pick with a preset grip; forceful raises the grip as long as the gesture lasts;
  picking again holds it; relaxed lowers it gradually, as long as the gesture lasts, until the
  hand is open. No touch: how hard it grips and how far it opens depend on how long the human
  held each gesture.
* **VHT** (vision + Hinst, :class:`hinst.experiments.tongs.InstinctToolPolicy`): the same
  gestures trigger touch-driven behaviours: picking = a Hinst stable grasp of the tool;
  forceful = squeeze until the pressure/angle criterion reports the tool meeting the object;
  relaxed = controlled release until the separation inflection, keeping the tongs.

Both follow the same demonstration: its gestures, its timing, and where the robot's camera
locates the object and the tray for it (each demonstration has its own scene: the depth noise of
its RGB-D frame is seeded by the demonstration, so its locating errors differ, as they would from
one day to the next).

**Skill learning** stores the key points, the gestures and what the robot learned doing it (the
grip gains it used) as a JSON skill (:mod:`hinst.teaching.skills`); VHT also stores its
**interaction experience** (the grips that held the tool and the object, the criterion's contact
and separation inflections, the release timing, and the run's joint angles, grip gain and grip
force). **Practice** replays a skill on other objects: **VP** replays the recorded grip levels
with no touch; **VHP** replays the key points with the instinct and whatever tool-use experience
the skill file holds (:func:`practice` reads ``skill.interaction``). A VT skill holds none: VHP
after VT knows only its own grasp of the tongs, not that the object must be held through them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pandas as pd

from hinst.experiments.tongs import TongsTaskConfig, lemon, run_tongs
from hinst.objects import ObjectSpec, practice_objects
from hinst.teaching.demos import DemoScript, Keyframe, tongs_demo_script
from hinst.teaching.filming import (
    DemoNoise,
    RecoveredDemo,
    default_camera,
    recover_demo,
    render_demo,
)
from hinst.teaching.intent import Posture
from hinst.teaching.skills import KeyPoint, Skill, extract_key_points
from hinst.tool_policies import (
    InstinctToolConfig,
    ScriptedToolConfig,
    ScriptedToolPolicy,
    ToolLevel,
    ToolUseExperience,
    experience_of,
    instinct_policy,
    tool_command,
)
from hinst.tooluse import ToolPhase, ToolReading

KEY_NAMES = {
    "relaxed>picking": "grasp_tool",
    "picking>forceful": "squeeze",
    "forceful>relaxed": "release",
}
PRACTICE_OBJECTS = ("strawberry", "lemon", "sponge_ball", "bread", "cake")


# -- the scene and the demonstration ---------------------------------------------------------
@dataclass(frozen=True)
class Scene:
    """Where the tongs (their grip point), the object and the tray are (world, metres)."""

    task: TongsTaskConfig = TongsTaskConfig()

    def anchors(self, spec: ObjectSpec) -> dict[str, np.ndarray]:
        t = self.task
        grip = np.array(t.rack_hinge_m) - np.array([0.0, 0.0, t.grasp_below_hinge_m])
        obj = np.array([*t.object_xy_m, spec.extents_m[2] / 2])
        tray = np.array([*t.tray_xy_m, 0.0])
        return {"tongs": grip, "object": obj, "tray": tray}


@dataclass(frozen=True)
class HumanVariability:
    """How one person's demonstrations differ from each other."""

    tempo: float = 0.2  # each stretch between keyframes is up to this fraction faster/slower
    position_sigma_m: float = 0.004  # each key position is off by this much (per axis)


def human_demo_script(
    anchors: dict[str, np.ndarray], seed: int, variability: HumanVariability | None = None
) -> DemoScript:
    """The tongs demonstration as one person would do it this time (seeded)."""
    v = variability or HumanVariability()
    rng = np.random.default_rng(seed)
    base = tongs_demo_script(anchors["tongs"], anchors["object"], anchors["tray"])
    frames = []
    t = 0.0
    prev_t = None
    for kf in base.keyframes:
        if prev_t is not None:
            t += (kf.t_s - prev_t) * float(rng.uniform(1.0 - v.tempo, 1.0 + v.tempo))
        prev_t = kf.t_s
        shift = rng.normal(0.0, v.position_sigma_m, 3)
        frames.append(
            Keyframe(t, tuple(np.array(kf.wrist_xyz_m) + shift), kf.wrist_rotvec_rad, kf.posture)
        )
    return replace(base, keyframes=tuple(frames))


@dataclass(frozen=True)
class Demonstration:
    seed: int
    script: DemoScript
    recovered: RecoveredDemo
    key_points: tuple[KeyPoint, ...]  # seen by the camera
    ideal: tuple[KeyPoint, ...]  # of the nominal script (no person, no camera)
    frames: int
    observed_frames: int

    @property
    def errors_m(self) -> dict[str, np.ndarray]:
        """Key point (seen) minus key point (ideal), by name, world frame."""
        ideal = {k.name: np.array(k.offset_m) for k in self.ideal}
        return {
            k.name: np.array(k.offset_m) - ideal[k.name] for k in self.key_points if k.name in ideal
        }

    def key_time(self, name: str) -> float:
        for k in self.key_points:
            if k.name == name:
                return k.t_s
        raise KeyError(
            f"the demonstration has no '{name}' key point (gestures seen: "
            f"{[s[0] for s in self.gesture_segments()]})"
        )

    def gesture_segments(self) -> list[tuple[str, float, float]]:
        return [(p.value, a, b) for p, a, b in self.recovered.segments()]

    def gesture_at(self, t_s: float) -> str:
        i = int(np.clip(np.searchsorted(self.recovered.t_s, t_s), 0, len(self.recovered.t_s) - 1))
        return self.recovered.posture[i].value

    @property
    def end_s(self) -> float:
        return float(self.recovered.t_s[-1])


TOOL_REACH_M = 0.12  # the tongs' tips are this far below the hand (tongs_demo_script)


def _acting_point(wrist_at, segments):
    """Where the hand acts: the wrist, or once the tool is held the tool's tips below it."""
    t_tool = next((b for g, a, b in segments if g == "picking"), None)

    def at(t: float) -> np.ndarray:
        w = np.asarray(wrist_at(t), float)
        if t_tool is not None and t > t_tool + 1e-6:
            w = w - np.array([0.0, 0.0, TOOL_REACH_M])
        return w

    return at


def _script_key_points(script: DemoScript, anchors) -> tuple[KeyPoint, ...]:
    times = np.arange(0.0, script.duration_s, 1 / 30)
    post = [script.posture_at(t).value for t in times]
    segs, start = [], 0
    for i in range(1, len(post) + 1):
        if i == len(post) or post[i] != post[start]:
            segs.append((post[start], float(times[start]), float(times[i - 1])))
            start = i

    def wrist(t):
        return script.state_at(t).wrist_xyz_m

    return extract_key_points(segs, _acting_point(wrist, segs), anchors, KEY_NAMES)


def demonstrate(
    spec: ObjectSpec,
    seed: int,
    noise: DemoNoise | None = None,
    scene: Scene | None = None,
    variability: HumanVariability | None = None,
) -> Demonstration:
    """One human demonstration, filmed and read back."""
    scene = scene or Scene()
    anchors = scene.anchors(spec)
    script = human_demo_script(anchors, seed, variability)
    camera = default_camera((0.0, 0.0, 0.22))  # looking at the workspace of the task
    noise = noise if noise is not None else DemoNoise(drop_probability=0.05, world_scale_sigma=0.02)
    obs = render_demo(script, camera, noise, seed=seed)
    n_frames = int(math.floor(script.duration_s * camera.fps_hz + 1e-9)) + 1
    rec = recover_demo(obs, camera.K, camera.world_from_camera, n_frames=n_frames)

    def wrist_at(t):
        i = int(np.clip(np.searchsorted(rec.t_s, t), 0, len(rec.t_s) - 1))
        return rec.wrist_world_m[i]

    segs = [(p.value, a, b) for p, a, b in rec.segments()]
    seen = extract_key_points(segs, _acting_point(wrist_at, segs), anchors, KEY_NAMES)
    nominal = tongs_demo_script(anchors["tongs"], anchors["object"], anchors["tray"])
    return Demonstration(
        seed, script, rec, seen, _script_key_points(nominal, anchors), n_frames, len(obs)
    )


# -- the followers ---------------------------------------------------------------------------
@dataclass(frozen=True)
class GestureFollowerConfig:
    """VT: each gesture class has a preset robot grip; the grip moves between them at a fixed
    rate (gains in N m/rad, rates in N m/rad per second).

    The presets are generous to VT: the picking grip holds these tongs with their jaws still
    open (0.11 holds them, about 0.2 closes them on a lemon), the forceful one holds a lemon in
    them (about 0.85 needed)."""

    kp_pick_nm_per_rad: float = 0.15
    kp_forceful_nm_per_rad: float = 1.5
    kp_rate_per_s: float = 3.0  # the whole range in half a second, like a gesture transition
    kp_open_nm_per_rad: float = 0.02  # below this the hand is open
    grasp_hold_s: float = 0.5  # the pick is done after the gesture has held this long
    squeeze_hold_s: float = 0.6  # the squeeze is done this long after forceful began
    tick_s: float = 0.02


class GestureFollowerPolicy:
    """The VT follower: replays the demonstration's gestures, phase by phase, with no touch.

    The paper's rule: relaxed -> picking starts a pick; picking -> forceful raises the grip;
    picking held keeps it; -> relaxed lowers it gradually until the hand is open (released);
    back to picking while lowering holds the grip there.
    """

    name = "vt"

    def __init__(self, demo: Demonstration, config: GestureFollowerConfig | None = None) -> None:
        self.demo = demo
        self.config = config or GestureFollowerConfig()
        self.reset()

    def reset(self) -> None:
        self.kp = 0.0
        self.clock = 0.0
        self._phase: ToolPhase | None = None
        self._since = 0.0
        self._last = "relaxed"
        self.kp_tool: float | None = None
        self.kp_contact: float | None = None
        self.kp_release: float | None = None

    def experience(self) -> dict[str, float]:
        return experience_of(self.kp_tool, self.kp_contact, self.kp_release)

    def _enter(self, phase: ToolPhase) -> None:
        if self._phase is ToolPhase.GRASP_TOOL:
            self.kp_tool = self.kp
        if self._phase is ToolPhase.SQUEEZE:
            self.kp_contact = self.kp
        jump = {
            ToolPhase.GRASP_TOOL: "grasp_tool",
            ToolPhase.SQUEEZE: "squeeze",
            ToolPhase.RELEASE: "release",
        }.get(phase)
        if jump is not None:
            try:
                self.clock = self.demo.key_time(jump)
            except KeyError:
                pass  # the gesture was never seen: keep replaying where we are
        self._phase = phase
        self._since = 0.0

    def _limit(self) -> float:
        d = self.demo
        names = {k.name: k.t_s for k in d.key_points}
        if self._phase in (ToolPhase.APPROACH, ToolPhase.GRASP_TOOL, ToolPhase.CARRY):
            return names.get("squeeze", d.end_s) - 1e-3
        if self._phase in (ToolPhase.SQUEEZE, ToolPhase.LIFT, ToolPhase.MOVE):
            return names.get("release", d.end_s) - 1e-3
        return d.end_s

    def update(self, reading: ToolReading):
        c = self.config
        phase = reading.phase
        if phase is not self._phase:
            self._enter(phase)
        else:
            self._since += c.tick_s
            self.clock = min(self.clock + c.tick_s, self._limit())
        g = "relaxed" if phase is ToolPhase.APPROACH else self.demo.gesture_at(self.clock)
        step = c.kp_rate_per_s * c.tick_s
        if g == "forceful":
            target = c.kp_forceful_nm_per_rad
        elif g == "picking":
            # a pick from relaxed goes to the picking grip; picking after forceful, or during a
            # release, holds the grip where it is
            target = c.kp_pick_nm_per_rad if self._last == "relaxed" else self.kp
        else:
            target = 0.0
        if g != "picking" or self._last == "relaxed":
            self._last = (
                g if g != "picking" or self.kp >= c.kp_pick_nm_per_rad - 1e-9 else "relaxed"
            )
        if self.kp < target:
            self.kp = min(target, self.kp + step)
        elif self.kp > target:
            self.kp = max(target, self.kp - step)
        closure = 1.0 if self.kp > c.kp_open_nm_per_rad else 0.0
        stable = {
            ToolPhase.GRASP_TOOL: self._since >= c.grasp_hold_s and g == "picking",
            ToolPhase.SQUEEZE: self._since >= c.squeeze_hold_s,
        }.get(phase, True)
        released = phase is ToolPhase.RELEASE and self.clock >= self.demo.end_s - 1e-3
        if phase is ToolPhase.RELEASE:
            self.kp_release = self.kp
        return tool_command(self.kp, closure, stable=stable, released=released)


# -- teaching and practice ---------------------------------------------------------------------
@dataclass
class TeachingRun:
    mode: str  # VT | VHT | VP | VHP
    object: str
    seed: int
    picked_tongs: bool
    picked_object: bool
    released: bool
    failure: str | None
    frames: int
    observed_frames: int
    key_error_mm: dict[str, float] = field(default_factory=dict)  # the demonstration's key points
    skill: Skill | None = None
    # how far off (mm) the robot's own sensing was: the object and the tray located by its camera
    # ("squeeze", "release") and the pads of the tongs it holds ("pads"); recorded by the judge
    sensed_error_mm: dict[str, float] = field(default_factory=dict)
    # the grip gain the squeeze reached where the tool met the object (VHT: the contact
    # inflection; VT: the forceful gesture's grip), None if it never did
    contact_kp_nm_per_rad: float | None = None

    @property
    def steps_done(self) -> tuple[bool, bool, bool]:
        """Success up to each of the paper's three steps (each needs the ones before): the
        tongs picked, the object picked with them, the object released."""
        tongs = bool(self.picked_tongs)
        obj = tongs and bool(self.picked_object)
        return tongs, obj, obj and bool(self.released)

    def row(self) -> dict:
        d = {
            k: getattr(self, k)
            for k in (
                "mode",
                "object",
                "seed",
                "picked_tongs",
                "picked_object",
                "released",
                "failure",
                "frames",
                "observed_frames",
                "contact_kp_nm_per_rad",
            )
        }
        for name, v in self.key_error_mm.items():
            d[f"{name}_error_mm"] = v
        for name, v in self.sensed_error_mm.items():
            d[f"sensed_{name}_error_mm"] = v
        return d


def _record(mode, spec, seed, result, error_mm, frames=0, observed=0, skill=None) -> TeachingRun:
    """The run's record; ``error_mm``: how far off (mm) the demonstration's key points were."""
    return TeachingRun(
        mode,
        spec.name,
        seed,
        result.picked_tongs,
        result.picked_object,
        result.released,
        result.failure,
        frames,
        observed,
        dict(error_mm),
        skill,
        dict(result.locating_error_mm),
        result.kp_contact_nm_per_rad,
    )


def teach(
    mode: str,
    seed: int,
    spec: ObjectSpec | None = None,
    noise: DemoNoise | None = None,
    scene: Scene | None = None,
) -> TeachingRun:
    """One teaching trial: a fresh demonstration, the robot following it with VT or VHT."""
    mode = mode.upper()
    if mode not in ("VT", "VHT"):
        raise ValueError(f"teaching mode must be VT or VHT, got {mode!r}")
    spec = spec or lemon()
    scene = scene or Scene()
    demo = demonstrate(spec, seed, noise, scene)
    seen = {k.name for k in demo.key_points}
    missing = [n for n in ("grasp_tool", "squeeze", "release") if n not in seen]
    # VHT: at each key gesture the instinct sets the grip; the forceful gesture (the squeeze key
    # point) is what shows it that the object is to be held through the tool
    policy = (
        GestureFollowerPolicy(demo)
        if mode == "VT"
        else instinct_policy(squeeze_through_tool="squeeze" in seen)
    )
    result, trace = run_tongs(policy, spec, seed=seed, config=scene.task)
    found = policy.experience()
    learned = {
        name: found[key]
        for name, key in (
            ("tool_kp_nm_per_rad", "kp_tool_nm_per_rad"),
            ("contact_kp_nm_per_rad", "kp_contact_nm_per_rad"),
            ("release_kp_nm_per_rad", "kp_release_nm_per_rad"),
        )
        if key in found
    }
    skill = Skill(
        name="tongs_pick_and_place",
        key_points=demo.key_points,
        learned=learned if mode == "VHT" else {f"vt_{k}": v for k, v in learned.items()},
        taught_with=mode,
        taught_steps={
            "picked_tongs": result.picked_tongs,
            "picked_object": result.picked_object,
            "released": result.released,
        },
        interaction=interaction_experience(result, trace) if mode == "VHT" else None,
        notes=f"taught on {spec.name}, demonstration seed {seed}"
        + (f"; the camera never saw the key point(s) {missing}" if missing else ""),
    )
    demo_error_mm = {k: round(1000 * float(np.linalg.norm(v)), 1) for k, v in demo.errors_m.items()}
    return _record(
        mode, spec, seed, result, demo_error_mm, demo.frames, demo.observed_frames, skill
    )


RECORD_COLUMNS = ("t_s", "angle_sum_rad", "pressure_sum_v", "kp_nm_per_rad", "hand_force_n")


def interaction_experience(result, trace: pd.DataFrame, every: int = 5) -> dict | None:
    """A VHT run's interaction experience for the skill file: the grips it found, the
    criterion's inflections (time, phase, output), when the release began and when the
    separation came, and every ``every``-th tick of its joint-angle sum, pressure sum, grip
    gain and grip force. None when the run never found the tool's and the object's grips."""
    if result.kp_tool_nm_per_rad is None or result.kp_contact_nm_per_rad is None:
        return None
    grips = {
        "kp_tool_nm_per_rad": float(result.kp_tool_nm_per_rad),
        "kp_contact_nm_per_rad": float(result.kp_contact_nm_per_rad),
    }
    if result.kp_release_nm_per_rad is not None:
        grips["kp_release_nm_per_rad"] = float(result.kp_release_nm_per_rad)
    rel = trace[trace.phase == "release"]
    t_release = float(rel.t_s.iloc[0]) if len(rel) else None
    sep = [t for t, ph, out in result.events if ph == "release" and out < 0]
    rec = trace.iloc[::every]
    return {
        "grips": grips,
        "inflections": [[round(float(t), 3), ph, int(out)] for t, ph, out in result.events],
        "release_started_s": t_release,
        "separation_after_s": (sep[0] - t_release) if sep and t_release is not None else None,
        "record": {c: [round(float(v), 5) for v in rec[c]] for c in RECORD_COLUMNS},
    }


def practice(
    mode: str, skill: Skill, spec: ObjectSpec, seed: int, scene: Scene | None = None
) -> TeachingRun:
    """Replay a learned skill on ``spec``: VP (recorded grip levels, no touch) or VHP (the key
    points with the instinct, and the tool-use experience the skill holds, if any)."""
    mode = mode.upper()
    if mode not in ("VP", "VHP"):
        raise ValueError(f"practice mode must be VP or VHP, got {mode!r}")
    scene = scene or Scene()
    names = {k.name for k in skill.key_points}
    missing = {"grasp_tool", "squeeze", "release"} - names
    if missing:
        raise ValueError(
            f"skill {skill.name} lacks the key point(s) {sorted(missing)}: "
            "the demonstration never showed those gestures; teach it again"
        )
    learned = skill.learned
    if mode == "VP":
        tool = learned.get("tool_kp_nm_per_rad", learned.get("vt_tool_kp_nm_per_rad", 0.1))
        squeeze = learned.get(
            "contact_kp_nm_per_rad", learned.get("vt_contact_kp_nm_per_rad", tool)
        )
        if "contact_kp_nm_per_rad" in learned:  # VHT learned the grip at contact; it held with
            squeeze *= 1.0 + InstinctToolConfig().contact_margin  # the instinct's margin on top
        release = learned.get("release_kp_nm_per_rad", learned.get("vt_release_kp_nm_per_rad", 0.0))
        policy = ScriptedToolPolicy(
            ScriptedToolConfig(
                grasp=ToolLevel(1.0, tool),
                squeeze=ToolLevel(1.0, squeeze),
                release=ToolLevel(1.0 if release > 0.02 else 0.0, release),
            )
        )
    else:
        policy = skill_policy(skill)
    result, _ = run_tongs(policy, spec, seed=seed, config=scene.task)
    return _record(mode, spec, seed, result, {})


def skill_policy(skill: Skill):
    """VHP's finger policy for a skill: the instinct, with the tool-use experience the skill
    file holds (a VHT skill), or without it (a VT skill: the tongs are held, nothing squeezes
    through them)."""
    grips = skill.tool_use()
    tool_use = (
        ToolUseExperience(
            grips["kp_tool_nm_per_rad"],
            grips["kp_contact_nm_per_rad"],
            grips.get("kp_release_nm_per_rad"),
        )
        if grips
        else None
    )
    return instinct_policy(tool_use=tool_use, squeeze_through_tool=tool_use is not None)


@lru_cache(maxsize=4)
def taught_tongs_skill(seed: int = 0) -> Skill:
    """The room's tongs skill when none is given: taught by VHT from the synthetic
    demonstration ``seed`` on the lemon (as ``hinst teach --demo synthetic --mode vht``)."""
    return teach("VHT", seed).skill


STEP_COLUMNS = ("pick tongs", "pick object with tongs", "release onto tray")


def _step_table(runs: list[TeachingRun]) -> pd.DataFrame:
    return pd.DataFrame(
        [
            {
                "mode": r.mode,
                "object": r.object,
                **dict(zip(STEP_COLUMNS, r.steps_done, strict=True)),
            }
            for r in runs
        ]
    )


def step_rates(runs: list[TeachingRun]) -> pd.DataFrame:
    """Success up to each step, per mode (the paper's Fig. 5B bars)."""
    return _step_table(runs).groupby("mode", sort=False)[list(STEP_COLUMNS)].mean()


__all__ = [
    "Demonstration",
    "GestureFollowerConfig",
    "GestureFollowerPolicy",
    "HumanVariability",
    "PRACTICE_OBJECTS",
    "Posture",
    "Scene",
    "TeachingRun",
    "demonstrate",
    "practice",
    "step_rates",
    "teach",
]


#: Fig. S6's three runs: the policy, and the paper's outcome it stands for
FIG_S6_RUNS = (
    "instinct (paper: success)",
    "opens too little (paper: failed to release)",
    "opens fully (paper: tongs dropped)",
)


def figS6_runs(seed: int = 0, spec: ObjectSpec | None = None) -> dict[str, tuple]:
    """The three outcomes of Fig. S6, each from a real run of the tongs task on the lemon,
    named for the policy and the paper's outcome it stands for: the instinct's release (meant to
    stop opening at its release inflection: the paper's success; it does not release the lemon
    here, the README's known gap), one that never opens enough (failed to release) and one that
    opens fully, past the release inflection (tongs dropped). How each truly ended is in its
    result."""
    spec = spec or lemon()
    runs = {
        FIG_S6_RUNS[0]: instinct_policy(),
        FIG_S6_RUNS[1]: ScriptedToolPolicy(ScriptedToolConfig(release=ToolLevel(1.0, 1.0))),
        FIG_S6_RUNS[2]: ScriptedToolPolicy(ScriptedToolConfig(release=ToolLevel(0.0, 0.08))),
    }
    return {name: run_tongs(policy, spec, seed=seed) for name, policy in runs.items()}


def teaching_study(demos: int = 20, seed: int = 0, spec: ObjectSpec | None = None):
    """VT and VHT teaching over ``demos`` demonstrations each; returns (runs, skills by mode)."""
    runs: list[TeachingRun] = []
    skills: dict[str, Skill] = {}
    for mode in ("VT", "VHT"):
        for k in range(demos):
            r = teach(mode, seed * 1000 + k, spec)
            runs.append(r)
            # the skill kept is the first demonstration's (one-shot learning)
            skills.setdefault(mode, r.skill)
    return runs, skills


def practice_study(
    skills: dict[str, Skill],
    trials: int = 5,
    seed: int = 0,
    objects: tuple[str, ...] = PRACTICE_OBJECTS,
) -> list[TeachingRun]:
    """VP and VHP practice of each taught skill on each practice object."""
    cat = practice_objects()
    runs = []
    for taught, skill in skills.items():
        for mode in ("VP", "VHP"):
            for name in objects:
                for k in range(trials):
                    r = practice(mode, skill, cat[name], seed * 1000 + k)
                    r.mode = f"{mode} after {taught}"
                    runs.append(r)
    return runs


def per_object_rates(runs: list[TeachingRun]) -> pd.DataFrame:
    """Table S2: success up to each step, per practice mode and object."""
    return _step_table(runs).groupby(["mode", "object"], sort=False).mean()
