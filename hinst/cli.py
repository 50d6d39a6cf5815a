"""The ``hinst`` command. ``hinst --help`` lists the subcommands; each has its own ``--help``.

Bad input (an unknown object, a malformed object file, a missing thresholds file, ...) ends with
a one-line message naming the problem and exit status 2, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

EXIT_BAD_INPUT = 2

DESCRIPTION = """\
hinst: a simulated reproduction of the Hinst interactive-instinct robot (tactile grasping with a
four-finger hand in pybullet).

main job:   hinst reproduce            run every notebook, write every figure to figures/
one pickup: hinst pickup --object egg --controller fixed --json
"""


class BadInput(Exception):
    """A user error: printed as one line, exit status 2."""


def _controller(name: str, thresholds: Path | None):
    """A controller by name (:func:`hinst.controllers.make_controller`); bad names and a missing
    thresholds file are bad input."""
    from hinst.calibration import ThresholdFileError, load_thresholds
    from hinst.controllers import ControllerNameError, make_controller, parse_controller

    try:
        name = parse_controller(name)
        thr = load_thresholds(thresholds) if name == "hinst" else None
        return make_controller(name, thr)
    except (ControllerNameError, ThresholdFileError) as e:
        raise BadInput(str(e)) from e


def _object(name_or_path: str):
    from hinst.objects import ObjectSpecError, UnknownObjectError, resolve_object

    try:
        return resolve_object(name_or_path)
    except (UnknownObjectError, ObjectSpecError) as e:
        raise BadInput(str(e)) from e


# -- subcommands -----------------------------------------------------------------------------
def cmd_objects(args) -> int:
    from hinst.objects import load_catalog

    if args.generate is not None:
        from hinst.generate import generate_objects, write_objects

        if args.generate < 1:
            raise BadInput(f"--generate needs a positive number of objects, got {args.generate}")
        if args.out is None:
            raise BadInput("--generate needs --out DIR (the folder for the new YAML objects)")
        paths = write_objects(generate_objects(args.generate, args.seed), args.out)
        print(
            f"wrote {len(paths)} objects to {args.out}/ (seed {args.seed}); benchmark them with "
            f"hinst benchmark --objects {args.out}"
        )
        return 0
    from hinst.objects import ObjectSpecError

    try:
        cat = load_catalog(args.catalog)
    except ObjectSpecError as e:
        raise BadInput(str(e)) from e
    specs = [s for s in cat.values() if not args.category or args.category in s.categories]
    if args.json:
        print(json.dumps([s.to_dict() for s in specs], indent=1))
        return 0
    print(
        f"{'name':24s} {'shape':8s} {'extents (cm)':18s} {'mass g':>7s} {'mu':>5s} "
        f"{'k N/m':>7s} {'crush N':>7s}  categories"
    )
    for s in specs:
        ext = "x".join(f"{100 * e:.1f}" for e in s.extents_m)
        k = f"{s.stiffness_n_per_m:.0f}" if s.stiffness_n_per_m else "rigid"
        cr = f"{s.crush_force_n:.0f}" if s.crush_force_n else "-"
        print(
            f"{s.name:24s} {s.shape:8s} {ext:18s} {1000 * s.mass_kg:7.0f} {s.friction:5.2f} "
            f"{k:>7s} {cr:>7s}  {', '.join(s.categories)}"
        )
    print(f"\n{len(specs)} objects ({args.catalog or 'data/objects.yaml'})")
    return 0


def cmd_pickup(args) -> int:
    from hinst.experiments.pickup import run_pickup

    spec = _object(args.object)
    controller = _controller(args.controller, args.thresholds)
    for out in (args.trace, args.video):
        if out is not None and not Path(out).parent.exists():
            raise BadInput(f"cannot write {out}: folder {Path(out).parent} does not exist")
    result, trace = run_pickup(
        spec, controller, seed=args.seed, trace=args.trace is not None, video=args.video
    )
    if args.trace is not None:
        trace.to_csv(args.trace, index=False, float_format="%.6g")
    d = result.to_dict()
    if args.json:
        print(json.dumps(d))
    else:
        verdict = "success" if result.success else f"FAILED ({result.failure})"
        print(
            f"{spec.name} with {controller.name}: {verdict} in {result.duration_s:.2f} s "
            f"(simulated), peak grip {result.peak_grip_force_n:.2f} N "
            f"(least that holds it: {result.min_grip_force_n:.2f} N), retries {result.retries}"
        )
        for t in args.trace, args.video:
            if t:
                print(f"wrote {t}")
    return 0


def cmd_reproduce(args) -> int:
    from hinst.reproduce import main

    try:
        return main(args.quick, args.only, args.figures, args.seed)
    except ValueError as e:
        raise BadInput(str(e)) from e


def cmd_report(args) -> int:
    from hinst.report import ReportError, load_paper, load_values, results_table, update_readme

    try:
        table = results_table(load_paper(), load_values(args.figures))
        if args.print:
            print(table)
            return 0
        changed, message = update_readme(args.readme, table, check=args.check)
    except ReportError as e:
        raise BadInput(str(e)) from e
    print(message)
    return 1 if (args.check and changed) else 0


def cmd_calibrate(args) -> int:
    from dataclasses import replace

    from hinst import paths
    from hinst.calibration import CalibrationConfig, save_thresholds
    from hinst.experiments.one_object_learning import CalibrationError, calibrate

    cfg = CalibrationConfig(seed=args.seed)
    if args.safety_factor is not None:
        if args.safety_factor < 1.0:
            raise BadInput(f"--safety-factor must be >= 1, got {args.safety_factor}")
        cfg = replace(cfg, safety_factor=args.safety_factor)
    out = args.out or paths.THRESHOLDS
    if not Path(out).parent.exists():
        raise BadInput(f"cannot write {out}: folder {Path(out).parent} does not exist")
    quiet = args.json
    if not quiet:
        print(
            f"one-object learning: {len(cfg.cups)} pickups of the paper cup (seeds {cfg.seed}.."
            f"{cfg.seed + len(cfg.cups) - 1}) with fixed grips from {cfg.kp_grid[0]:g} N m/rad "
            "up, until every cup is lifted"
        )

    def told(kp, lifted):
        if not quiet:
            cups = ", ".join(
                f"{n.removeprefix('paper_cup_')} {'lifted' if ok else 'not held'}"
                for n, ok in zip(cfg.cups, lifted, strict=True)
            )
            print(f"  Kp {kp:<7g} {cups}")

    try:
        result = calibrate(cfg, progress=told)
    except CalibrationError as e:
        raise BadInput(str(e)) from e
    path = save_thresholds(result, out)
    d = result.to_json()
    if args.json:
        print(json.dumps(d, indent=1))
        return 0
    t = result.thresholds
    s = result.no_contact_sigma_v
    print(
        f"calibration grip (the strongest that lifts the empty cup and lets the cup with water "
        f"slip, twice each): "
        f"{result.calibration_kp_nm_per_rad:g} N m/rad"
    )
    for p in result.pickups:
        print(
            f"  {p['object']:16s} seed {p['seed']}: lift {p['lift_m'] * 100:.1f} cm, "
            f"{'held' if p['success'] else p['failure']}"
        )
    print(
        f"Uthresh1 (pressure):  {1000 * t.pressure_v:.2f} mV  "
        f"(3 sigma of no-contact noise: {3000 * s['pressure']:.2f} mV; "
        f"{'above' if result.above_3_sigma['pressure'] else 'NOT above'})"
    )
    print(
        f"Uthresh2 (interface): {1000 * t.interface_v:.2f} mV  "
        f"(3 sigma of no-contact noise: {3000 * s['interface']:.2f} mV; "
        f"{'above' if result.above_3_sigma['interface'] else 'NOT above'})"
    )
    tt = result.time_to_threshold_s
    print(
        f"after contact onset the change crosses the threshold within {tt['pressure']:.2f} s "
        f"(pressure) / {tt['interface']:.2f} s (interface), 90 % of onsets"
    )
    print(
        f"fixed-force baseline: {cfg.safety_factor:g} x {result.lifts_all_kp_nm_per_rad:g} "
        f"(the least grip that lifts all four cups) = {result.fixed_grip_kp_nm_per_rad:g} N m/rad"
    )
    print(f"wrote {path}")
    return 0


def cmd_benchmark(args) -> int:
    from hinst.experiments.benchmark import BenchmarkError, make_trials, run_benchmark
    from hinst.objects import ObjectSpecError, load_catalog, load_objects

    try:
        if args.objects == "catalog":
            specs, errors = list(load_catalog().values()), []
        else:
            if not Path(args.objects).exists():
                raise BadInput(f"--objects {args.objects}: no such file or folder")
            specs, errors = load_objects(args.objects)
    except ObjectSpecError as e:
        raise BadInput(str(e)) from e
    for e in errors:
        print(f"skipping a broken object: {e}", file=sys.stderr)
    if not specs:
        raise BadInput(f"--objects {args.objects}: no valid object to run")
    if args.only:
        keep = set(args.only.split(","))
        specs = [s for s in specs if s.name in keep]
    try:
        trials = make_trials(
            specs,
            args.controllers.split(","),
            args.trials,
            args.seed,
            faults=(args.fault or ("disturb" if args.disturb else "none")).split(",")
            + (["disturb"] if args.disturb and args.fault else []),
            physics=args.physics,
        )
        table = run_benchmark(
            trials,
            args.out,
            jobs=args.jobs,
            backend=args.backend,
            scheduler=args.scheduler,
            progress=not args.no_progress,
        )
    except BenchmarkError as e:
        raise BadInput(str(e)) from e
    except OSError as e:
        print(
            f"hinst benchmark: stopped: {e}. Every finished trial is saved in "
            f"{args.out}/trials.jsonl; run the same command again to resume.",
            file=sys.stderr,
        )
        return 1
    except Exception as e:  # a worker died (joblib TerminatedWorkerError, dask KilledWorker)
        if type(e).__name__ in ("TerminatedWorkerError", "KilledWorker", "CancelledError"):
            print(
                f"hinst benchmark: a worker died ({type(e).__name__}). Every finished trial "
                f"is saved in {args.out}/trials.jsonl; run the same command again to resume.",
                file=sys.stderr,
            )
            return 1
        raise
    summary = (
        table.groupby(["controller", "fault"])
        .agg(
            trials=("success", "size"),
            success=("success", "mean"),
            duration_s=("duration_s", "median"),
            retries=("retries", "mean"),
        )
        .reset_index()
    )
    print(summary.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    print(
        f"\n{len(table)} trials; table: {args.out}/results.csv; every trial: "
        f"{args.out}/trials.jsonl"
    )
    if errors:
        print(f"{len(errors)} broken object file(s) skipped (named above)", file=sys.stderr)
    return 0


def _ask_stdin(question: str) -> str:
    """Ask the human at the terminal: the question on stderr, the answer from stdin ("" at EOF)."""
    print(question, file=sys.stderr)
    try:
        return input()
    except EOFError:
        return ""


def cmd_plan(args) -> int:
    from hinst.tasks.planner import plan_request

    prefer = [p.strip() for p in args.prefer.split(",") if p.strip()] if args.prefer else None
    interactive = not args.no_ask and sys.stdin.isatty()
    d = plan_request(args.command_text, prefer, ask=_ask_stdin if interactive else None)
    if args.json:
        print(json.dumps(d, indent=1))
        return 0 if d["ok"] else EXIT_BAD_INPUT
    if not d["ok"]:
        raise BadInput(d["message"])
    print(f'plan for "{d["command"]}" (from the {d["source"]}): tasks {", ".join(d["tasks"])}')
    for k, step in enumerate(d["steps"], 1):
        print(f"  {k:2d}. {step}")
    for note in d.get("notes", []):
        print(f"  note: {note}")
    return 0


def cmd_serve(args) -> int:
    from hinst.experiments.service import serve

    prefer = [p.strip() for p in args.prefer.split(",") if p.strip()] if args.prefer else None
    interactive = prefer is None and sys.stdin.isatty()
    skill = None
    if args.skill:
        from hinst.teaching.skills import load_skill

        try:
            skill = load_skill(args.skill)
        except (OSError, ValueError) as e:
            raise BadInput(f"hinst serve --skill {args.skill}: {e}") from e
    try:
        result = serve(
            args.command_text,
            prefer,
            seed=args.seed,
            ask=_ask_stdin if interactive else None,
            skill=skill,
        )
    except ValueError as e:
        raise BadInput(str(e)) from e
    if args.json:
        print(json.dumps(result.to_dict(), indent=1))
        return 0
    for s in result.steps:
        mark = "ok  " if s.success else ("n/s " if not s.simulated else "FAIL")
        print(f"  {mark} {s.call:40s} {s.detail}")
    done = sum(s.success for s in result.steps)
    skipped = sum(not s.simulated for s in result.steps)
    print(
        f"{done}/{len(result.steps)} subtasks succeeded ({skipped} not simulated, marked n/s); "
        f"delivered to the human: {', '.join(result.delivered) or 'nothing'}"
    )
    return 0


STEP_NAMES = ("pick the tongs", "pick the object with them", "release it")


def _steps_json(run) -> dict:
    """A teaching or practice run as the paper's three steps (each needs the ones before)."""
    done = run.steps_done
    return {
        "mode": run.mode,
        "object": run.object,
        "seed": run.seed,
        "steps": [{"name": n, "success": bool(ok)} for n, ok in zip(STEP_NAMES, done, strict=True)],
        "success": bool(done[2]),
        "failure": run.failure,
        "sensed_error_mm": run.sensed_error_mm,
    }


def _print_steps(d: dict) -> None:
    for st in d["steps"]:
        print(f"  {'ok  ' if st['success'] else 'FAIL'} {st['name']}")
    print(
        f"{d['mode']} on {d['object']} (seed {d['seed']}): "
        + ("all three steps done" if d["success"] else f"failed ({d['failure'] or 'see steps'})")
    )


def _practice_object(name: str):
    from hinst.objects import practice_objects

    objs = practice_objects()
    if name not in objs:
        raise BadInput(f"--object {name!r}: not a practice object; choose from {', '.join(objs)}")
    return objs[name]


def cmd_teach(args) -> int:
    from hinst.teaching.skills import save_skill

    if args.video is not None:
        from hinst.teaching.tracking import TrackingError
        from hinst.teaching.video_skill import skill_from_video

        if args.demo is not None:
            raise BadInput("give a VIDEO or --demo synthetic, not both")
        try:
            skill = skill_from_video(args.video, args.task or args.video.stem, args.focal_px)
        except TrackingError as e:
            raise BadInput(str(e)) from e
        save_skill(skill, args.out)
        if args.json:
            print(json.dumps(skill.to_json(), indent=1))
        else:
            print(f"{args.video}: {len(skill.key_points)} key point(s) -> {args.out}")
            for k in skill.key_points:
                xyz = ", ".join(f"{v:+.3f}" for v in k.offset_m)
                print(f"  {k.t_s:6.2f} s  {k.name:20s} wrist ({xyz}) m in the camera frame")
        return 0
    if args.demo != "synthetic":
        raise BadInput("give a VIDEO, or --demo synthetic for a simulated demonstration")
    from hinst.experiments.teaching import teach

    run = teach(args.mode, args.seed, _practice_object(args.object))
    save_skill(run.skill, args.out)
    d = _steps_json(run) | {
        "skill": str(args.out),
        "key_error_mm": run.key_error_mm,
        "interaction_experience": run.skill.interaction is not None,
    }
    if args.json:
        print(json.dumps(d, indent=1))
    else:
        _print_steps(d)
        has = "with" if d["interaction_experience"] else "without"
        print(f"skill ({has} interaction experience) -> {args.out}")
    return 0


def cmd_practice(args) -> int:
    from hinst.experiments.teaching import practice
    from hinst.teaching.skills import SkillFileError, load_skill

    try:
        skill = load_skill(args.skill)
    except SkillFileError as e:
        raise BadInput(str(e)) from e
    spec = _practice_object(args.object)
    try:
        run = practice(args.mode, skill, spec, args.seed)
    except ValueError as e:
        raise BadInput(f"{args.skill}: {e}") from e
    d = _steps_json(run) | {"skill": str(args.skill), "taught_with": skill.taught_with}
    if args.json:
        print(json.dumps(d, indent=1))
    else:
        _print_steps(d)
    return 0


def cmd_track(args) -> int:
    from hinst.teaching.tracking import TrackingError, track_to_csv

    try:
        s = track_to_csv(args.input, args.out, focal_px=args.focal_px)
    except TrackingError as e:
        raise BadInput(str(e)) from e
    print(
        f"{s.source}: {s.frames} frame(s), a hand in {s.frames_with_hand} "
        f"({s.frames_without_hand} without); {s.rows} rows written to {s.out}"
    )
    return 0


# -- parser ----------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    fmt = argparse.RawDescriptionHelpFormatter
    ap = argparse.ArgumentParser(prog="hinst", description=DESCRIPTION, formatter_class=fmt)
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser(
        "reproduce",
        help="run every numbered notebook (papermill) and write the figures",
        description="Run notebooks/NN_*.ipynb with papermill. The full run writes figures and "
        "each notebook's headline values (figures/values/NN.json, read by hinst report) to "
        "figures/ and executed copies to notebooks/executed/ (both committed); --quick writes "
        "all of it under results/quick/ instead, never over the full run. Exit 1 if a notebook "
        "fails or writes no figure.",
        formatter_class=fmt,
    )
    p.add_argument("--quick", action="store_true", help="short runs (what CI does): quick=True")
    p.add_argument("--only", nargs="+", metavar="NN", help="only these notebooks, e.g. 01 03")
    p.add_argument("--figures", type=Path, metavar="DIR", help="write figures here instead")
    p.add_argument("--seed", type=int, default=0, help="base seed passed to every notebook")
    p.set_defaults(func=cmd_reproduce)

    p = sub.add_parser(
        "pickup",
        help="simulate one pickup of one object and report the outcome",
        description="Approach, grasp, lift 10 cm, carry 25 cm sideways, hold, set down, "
        "release. Success and failure mode are judged from the simulation (see README).",
        formatter_class=fmt,
    )
    p.add_argument(
        "--object",
        required=True,
        metavar="NAME_OR_YAML",
        help="a catalog name (hinst objects) or a YAML object file",
    )
    p.add_argument(
        "--controller",
        default="hinst",
        metavar="NAME",
        help="grip controller: hinst (tactile instinct), fixed (the pre-defined grip), "
        "fixed:KP (a fixed grip gain in N m/rad, e.g. fixed:0.5) or romano (Romano et al. "
        "2011 style slip servo); default hinst",
    )
    p.add_argument("--seed", type=int, default=0, help="seeds start pose and sensor noise")
    p.add_argument(
        "--thresholds",
        type=Path,
        metavar="FILE",
        help="hinst: thresholds file (default data/thresholds.json)",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--trace",
        type=Path,
        metavar="FILE.csv",
        help="write the per-tick trace (one row per finger per 20 ms tick)",
    )
    p.add_argument(
        "--video",
        type=Path,
        metavar="FILE.mp4",
        help="render the episode from a fixed camera (every 3rd tick)",
    )
    p.set_defaults(func=cmd_pickup)

    p = sub.add_parser(
        "benchmark",
        help="many seeded pickups of many objects with several controllers (parallel, resumable)",
        description="Run trials (object x controller x trial x fault) on all cores, write each "
        "finished trial to OUT/trials.jsonl at once, skip the ones already there (resume), and "
        "write the tidy table OUT/results.csv. Trial k has seed SEED*1000+k for every controller "
        "(a paired comparison). Controllers: hinst, fixed, fixed:KP (grip gain, N m/rad), romano. "
        "Faults: none, dead_sensor, noise_3x, dropout_0.2s, push, disturb (or --disturb).",
        formatter_class=fmt,
    )
    p.add_argument(
        "--objects",
        default="catalog",
        metavar="catalog|PATH",
        help="the catalog, a catalog file, one YAML object, or a folder of them",
    )
    p.add_argument(
        "--controllers",
        default="hinst,fixed",
        metavar="NAMES",
        help="comma-separated: hinst, fixed, fixed:KP, romano (default hinst,fixed)",
    )
    p.add_argument("--trials", type=int, default=10, help="trials per object and controller")
    p.add_argument("--seed", type=int, default=0, help="base seed")
    p.add_argument("--fault", metavar="NAMES", help="comma-separated faults (default none)")
    p.add_argument(
        "--disturb",
        action="store_true",
        help="the disturbance check of dexterous-grasp benchmarks (DexGraspBench): after the "
        "hold, push the held object with 10 m newtons along +-x, +-y, +-z in turn (1 s each); "
        "it fails ('disturbed') if it moves over 5 cm or turns over 15 degrees in the hand",
    )
    p.add_argument("--only", metavar="NAMES", help="only these objects (comma-separated)")
    p.add_argument(
        "--physics",
        default="default",
        metavar="PRESET",
        help="engine settings: default, or v1 (the first version's solver settings, for "
        "comparisons); see hinst.sim.world.PHYSICS_PRESETS",
    )
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="results folder")
    p.add_argument("--jobs", type=int, help="parallel workers (default: all cores)")
    p.add_argument(
        "--backend",
        default="joblib",
        choices=("joblib", "dask"),
        help="joblib (this machine) or dask (a dask.distributed cluster)",
    )
    p.add_argument("--scheduler", metavar="ADDRESS", help="dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_benchmark)

    p = sub.add_parser(
        "plan",
        help="task planning: a command in plain words -> primitive calls (task graph)",
        description="Parse the command (verbs -> tasks, nouns -> objects, plurals, synonyms and "
        "polite phrasings), expand it through the task graph (data/task_graph.yaml) into "
        "primitive calls with their objects and tools. A command the graph does not cover goes "
        "to an LLM if HINST_LLM_BASE_URL is set (its answer is validated, never executed), "
        "else to you at the prompt; an accepted answer is added to the graph.",
    )
    p.add_argument("command_text", metavar="COMMAND", help='e.g. "serve me breakfast"')
    p.add_argument("--prefer", metavar="FOODS", help="food preference, e.g. cake,egg,orange")
    p.add_argument("--json", action="store_true", help="print the plan as JSON")
    p.add_argument("--no-ask", action="store_true", help="never ask at the prompt")
    p.set_defaults(func=cmd_plan)

    p = sub.add_parser(
        "serve",
        help="plan a command and carry it out in the simulated room (breakfast service)",
        description="Plan COMMAND with the task graph (as `hinst plan`) and execute every "
        "primitive in a simulated room (table with egg, orange, cups, medicine box; the human's "
        "table; the tongs on a holder and the cake on a plate; a mobile base with an RGB-D "
        "camera), with Hinst on every grasp and the taught tongs skill for the cake. Every "
        "primitive is simulated and judged from the simulation; a step the room cannot run (an "
        "object it does not hold, a question to a human) is marked not simulated and is never "
        "a success. Without --prefer, on a terminal, it asks for the food preference.",
    )
    p.add_argument("command_text", metavar="COMMAND", help='e.g. "serve me breakfast"')
    p.add_argument("--prefer", metavar="FOODS", help="food preference, e.g. cake,egg,orange")
    p.add_argument("--seed", type=int, default=0, help="seeds the sensors' noise")
    p.add_argument(
        "--skill",
        metavar="SKILL.json",
        help="the tongs skill (from hinst teach); default: taught by VHT from synthetic "
        "demonstration 0",
    )
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.set_defaults(func=cmd_serve)

    p = sub.add_parser(
        "calibrate",
        help="one-object learning: fit the thresholds (and set the fixed grip) from four "
        "paper-cup pickups",
        description="Four pickups of the paper cup (two empty, two 1/3 full of water, which "
        "slips while lifted), run with fixed grips from small to large until every cup is "
        "lifted. The calibration grip is the strongest that lifts the empty cup in both its "
        "pickups while the cup with water slips out in both; "
        "on its four pickups a linear SVM per channel separates the signal changes at contact, "
        "disengagement and slip from the maintain-state noise (Uthresh1, Uthresh2). The "
        "fixed-force baseline's grip is the least grip that lifts all four cups, times a safety "
        "factor. Writes data/thresholds.json, which the hinst and fixed controllers load.",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the first pickup")
    p.add_argument(
        "--safety-factor",
        type=float,
        metavar="X",
        help="the fixed-force baseline's grip: X times the least grip that lifts all four cups "
        "(default 1.5)",
    )
    p.add_argument("--out", type=Path, metavar="FILE", help="write here instead of data/")
    p.add_argument("--json", action="store_true", help="print the whole file")
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser(
        "objects",
        help="list the object catalog",
        description="List the catalog's objects with their properties.",
    )
    p.add_argument("--category", help="only objects in this category (e.g. fragile)")
    p.add_argument("--catalog", type=Path, metavar="FILE", help="another catalog file")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument(
        "--generate",
        type=int,
        metavar="N",
        help="instead: write N random new objects across the catalog's ranges",
    )
    p.add_argument("--seed", type=int, default=0, help="seed of --generate")
    p.add_argument("--out", type=Path, metavar="DIR", help="folder for --generate")
    p.set_defaults(func=cmd_objects)

    p = sub.add_parser(
        "report",
        help="write the README's results table from the last full run's stored values",
        description="Read the paper's numbers (data/paper.yaml) and the headline values each "
        "notebook stored in its last full run (figures/values/NN.json), and write the results "
        "table between the README's markers. --check changes nothing and exits 1 when the "
        "README differs from the stored values (CI runs it); values from a quick run are "
        "refused (exit 2).",
        formatter_class=fmt,
    )
    p.add_argument("--check", action="store_true", help="exit 1 if the README is out of date")
    p.add_argument("--print", action="store_true", help="print the table instead")
    p.add_argument("--figures", type=Path, metavar="DIR", help="read values from DIR/values/")
    p.add_argument("--readme", type=Path, metavar="FILE", help="another README (default ./)")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser(
        "teach",
        help="one-shot teaching: a skill from a demonstration (synthetic, or a real video)",
        description="Teach the tongs skill from one synthetic demonstration (--demo synthetic: "
        "a simulated person's hand with their own timing and position errors, filmed and read "
        "back; the robot follows it by vision only, --mode vt, or with the instinct, --mode "
        "vht, which records its interaction experience in the skill), or learn the key points "
        "of a real VIDEO of a hand (MediaPipe, EPnP, fuzzy postures: a key point at every change "
        "of gesture, with the gesture and the hand's pose in the camera frame). Writes the skill "
        "as JSON to --out.",
        formatter_class=fmt,
    )
    p.add_argument("video", type=Path, nargs="?", metavar="VIDEO", help="a video of a hand")
    p.add_argument("--demo", choices=("synthetic",), help="a simulated demonstration instead")
    p.add_argument("--mode", type=str.lower, choices=("vt", "vht"), default="vht")
    p.add_argument("--object", default="lemon", help="the object of the demonstration")
    p.add_argument("--task", help="the skill's name for a VIDEO (default: the file's name)")
    p.add_argument("--seed", type=int, default=0, help="the demonstration's seed")
    p.add_argument("--focal-px", type=float, help="camera focal length (default max(w, h))")
    p.add_argument("--out", type=Path, required=True, metavar="SKILL.json")
    p.add_argument("--json", action="store_true", help="print the steps (or the skill) as JSON")
    p.set_defaults(func=cmd_teach)

    p = sub.add_parser(
        "practice",
        help="practise a taught tongs skill on an object (VP or VHP)",
        description="Replay SKILL.json on --object in the tongs scene: --mode vp replays the "
        "skill's recorded grips with no touch; --mode vhp replays its key points with the "
        "instinct and whatever interaction experience the skill holds (a VT skill holds none). "
        "Reports the paper's three steps: pick the tongs, pick the object with them, release "
        "it.",
    )
    p.add_argument("skill", type=Path, metavar="SKILL.json")
    p.add_argument("--object", default="lemon", help="strawberry, lemon, sponge_ball, bread, cake")
    p.add_argument("--mode", type=str.lower, choices=("vp", "vhp"), default="vhp")
    p.add_argument("--seed", type=int, default=0, help="seeds the trial (sensors, camera)")
    p.add_argument("--json", action="store_true", help="print the steps as JSON")
    p.set_defaults(func=cmd_practice)

    p = sub.add_parser(
        "track",
        help="hand tracking: 21 landmarks, EPnP pose and posture class per frame",
        description="MediaPipe Hands on a video or an image; per detected hand per frame one "
        "CSV row: landmarks in pixels and in the hand frame, the hand pose in the camera frame "
        "(EPnP), and the smoothed posture class (relaxed / picking / forceful).",
    )
    p.add_argument("input", type=Path, metavar="VIDEO_OR_IMAGE")
    p.add_argument("--out", type=Path, required=True, metavar="FILE.csv")
    p.add_argument("--focal-px", type=float, help="camera focal length (default max(w, h))")
    p.set_defaults(func=cmd_track)
    return ap


def main(argv: list[str] | None = None) -> int:
    ap = build_parser()
    args = ap.parse_args(argv)
    if not getattr(args, "func", None):
        ap.print_help()
        return EXIT_BAD_INPUT
    try:
        return args.func(args)
    except BadInput as e:
        print(f"hinst {args.command}: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
