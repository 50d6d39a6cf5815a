"""Does a stronger slip reaction, or a firmer grip for the carry, hold more objects through the
push fault? (issue 11's push target: "a firmer grasp and the instinct's reaction to a sudden
negative change").

Runs the benchmark's push fault (a 3 N shove on the object for 0.1 s, halfway through the
carry) with Hinst on every catalog object within the hand's reach, ``--trials`` seeds each, once
per pair of a value of ``HinstConfig.slip_jump_steps`` (how many gain steps the instinct adds at
once when a stable grasp turns unstable; the default is 5) and of ``HinstConfig.
carry_kp_factor`` (the gain is multiplied by it once as the carry begins on a stable grasp; 1,
the default, is the paper's instinct). Each finished trial is appended to
``OUT/jump-J/trials.jsonl`` (``OUT/jump-J-carry-F/`` for a factor F other than 1) at once and
skipped on a re-run (``--out`` defaults to a folder named for the code's fingerprint). Prints,
per pair, the share held with its 95 % Wilson interval, the median grip at the push, and how the
rest failed: lost during the carry, held but set down elsewhere, crushed, or another failure
mode.

Usage: python benchmarks/push_reaction.py [--jumps 5,20,50] [--carry-factors 1,2,3]
       [--trials 2] [--seed 0] [--out DIR] [--jobs J]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from hinst.experiments.benchmark import add_trial_options


def run_one(name: str, seed: int, jump: int, carry_factor: float = 1.0) -> dict:
    """One push-fault pickup of a catalog object with the given slip reaction and carry grip."""
    from hinst.calibration import load_thresholds
    from hinst.experiments.benchmark import fault_config
    from hinst.experiments.pickup import run_pickup
    from hinst.instinct import HinstConfig, HinstController
    from hinst.objects import load_catalog

    config = HinstConfig(slip_jump_steps=jump, carry_kp_factor=carry_factor)
    controller = HinstController(load_thresholds(), config)
    result, _ = run_pickup(load_catalog()[name], controller, seed=seed, config=fault_config("push"))
    last = result.tries[-1]
    return {
        "key": trial_key(name, seed, jump, carry_factor),
        "object": name,
        "seed": seed,
        "jump": jump,
        "carry_factor": carry_factor,
        "success": result.success,
        "failure": result.failure,
        "phase_lost": last.phase_lost,
        "retries": result.retries,
        "peak_grip_force_n": result.peak_grip_force_n,
        "push_grip_force_n": result.push_grip_force_n,
    }


def trial_key(name: str, seed: int, jump: int, carry_factor: float) -> str:
    """The trial's key in its store (the factor only when it is not 1: the keys of a store
    written before the factor existed stay valid)."""
    key = f"{name}|{seed}|{jump}"
    return key if carry_factor == 1 else f"{key}|carry{carry_factor:g}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--jumps", default="5,20,50", help="slip_jump_steps values, comma-separated")
    ap.add_argument(
        "--carry-factors",
        default="1",
        help="carry_kp_factor values (>= 1; 1 = the paper's instinct), comma-separated",
    )
    add_trial_options(ap, 2, "the study's 2")
    args = ap.parse_args()
    try:
        jumps = [int(j) for j in args.jumps.split(",")]
    except ValueError:
        ap.error(f"--jumps: comma-separated whole numbers, got '{args.jumps}'")
    try:
        factors = [float(f) for f in args.carry_factors.split(",")]
    except ValueError:
        ap.error(f"--carry-factors: comma-separated numbers, got '{args.carry_factors}'")
    if any(j < 0 for j in jumps) or args.trials < 1:
        ap.error("--jumps must be >= 0 and --trials >= 1")
    if any(f < 1 for f in factors):
        ap.error(f"--carry-factors must each be >= 1 (1 = off), got '{args.carry_factors}'")

    import pandas as pd

    from hinst.experiments.analysis import push_failure_kinds, wilson
    from hinst.experiments.benchmark import TrialStore
    from hinst.experiments.studies import study_dir
    from hinst.objects import load_catalog
    from hinst.reach import out_of_reach

    names = [n for n, s in load_catalog().items() if not out_of_reach(s)]
    seeds = [args.seed * 1000 + k for k in range(args.trials)]
    out = Path(args.out) if args.out else study_dir("push_reaction")
    print(f"push fault, hinst, {len(names)} objects in reach x {len(seeds)} seeds; trials: {out}")
    for jump in jumps:
        for factor in factors:
            calls = {
                trial_key(n, s, jump, factor): (run_one, n, s, jump, factor)
                for n in names
                for s in seeds
            }
            folder = f"jump-{jump}" if factor == 1 else f"jump-{jump}-carry-{factor:g}"
            t = pd.DataFrame(TrialStore(out / folder).fill(calls, args.jobs))
            k, n = int(t.success.sum()), len(t)
            lo, hi = wilson(k, n)
            kinds = push_failure_kinds(t).value_counts()
            how = ", ".join(f"{kind} {count}" for kind, count in kinds.items())
            grip = t.push_grip_force_n.median() if "push_grip_force_n" in t else float("nan")
            print(
                f"  slip_jump_steps {jump:3d}, carry_kp_factor {factor:g}: held {k / n:6.1%} "
                f"[{lo:5.1%}, {hi:5.1%}] of {n}; median grip at the push {grip:.1f} N; "
                f"failed: {how or 'none'}"
            )


if __name__ == "__main__":
    main()
