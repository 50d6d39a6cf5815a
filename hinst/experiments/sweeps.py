"""The benchmark scripts' sweeps (``benchmarks/*.py``): one setting's trials of a set of objects.

A script compares settings of one rule (a tip-up angle, a squeeze, a rule on or off) on the
same objects and seeds: each setting's trials are stored apart, each finished trial at once,
and a re-run skips the stored ones (:class:`hinst.experiments.benchmark.TrialStore`)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path


def trial_key(label: str, seed: int, setting: float | str) -> str:
    """A sweep trial's key in its store: ``label|seed|setting``, a number written as with
    ``:g`` (the scripts' ``run_one`` give their rows this key, :func:`setting_trials` asks the
    store for it)."""
    return f"{label}|{seed}|{_tag(setting)}"


def trial_row(label: str, seed: int, field: str, setting: float | str, result, **extra) -> dict:
    """A script's stored row of one pickup ``result`` under ``setting`` (stored as ``field``):
    its :func:`trial_key`, the object's label, the seed, the setting, the outcome and retries,
    then the script's own ``extra`` columns, then the duration."""
    return {
        "key": trial_key(label, seed, setting),
        "object": label,
        "seed": seed,
        field: setting,
        "success": result.success,
        "failure": result.failure,
        "retries": result.retries,
        **extra,
        "duration_s": result.duration_s,
    }


def _tag(setting: float | str) -> str:
    """A setting as the stores name it: a number as with ``:g``."""
    return format(setting, "g") if isinstance(setting, float) else str(setting)


def setting_trials(
    run_one: Callable[..., dict],
    objects: Iterable[tuple[str, str]],
    seeds: Iterable[int],
    setting: float | str,
    store_dir: Path,
    jobs: int,
) -> list[dict]:
    """The trials of one ``setting``: ``run_one(label, name, seed, setting)`` (a dict with a
    ``key``) for every object (``(label, name)``: the label it is stored under and the catalog
    name or file it is loaded from) and seed, run on ``jobs`` workers, each stored in
    ``store_dir`` as it finishes; the trials already there are not run again. A trial's key is
    :func:`trial_key`'s."""
    from hinst.experiments.benchmark import TrialStore

    seeds = list(seeds)
    calls = {
        trial_key(label, seed, setting): (run_one, label, name, seed, setting)
        for label, name in objects
        for seed in seeds
    }
    return TrialStore(store_dir).fill(calls, jobs)


def run_sweep(
    run_one: Callable[..., dict],
    catalog: Iterable[str],
    new: Iterable[str],
    args,
    settings: Iterable[float | str],
    study: str,
    heading: str,
    store_prefix: str,
    label: Callable[[float | str], str],
    detail: Callable,
) -> None:
    """A benchmark script's sweep, printed: the ``catalog`` names and the ``new`` held-out
    objects (file names in ``data/new_objects``) x ``args.trials`` seeds (trial k:
    ``args.seed * 1000 + k``), once per setting in ``settings``, each setting stored in
    ``OUT/{store_prefix}-{setting}`` (``OUT``: ``args.out`` or a folder named for the code's
    fingerprint, :func:`hinst.experiments.studies.study_dir` of ``study``). Prints a heading
    (``heading``, the counts and the folder), then per setting the share picked with its 95 %
    Wilson interval under ``label(setting)`` and each object's line with ``detail(rows)``
    (:func:`hinst.experiments.analysis.trial_share_lines`)."""
    import pandas as pd

    from hinst.experiments.analysis import trial_share_lines
    from hinst.experiments.studies import study_dir
    from hinst.paths import NEW_OBJECTS

    objects = [(n, n) for n in catalog] + [(n, str(NEW_OBJECTS / f"{n}.yaml")) for n in new]
    seeds = [args.seed * 1000 + k for k in range(args.trials)]
    out = Path(args.out) if args.out else study_dir(study)
    print(f"{heading}, hinst, {len(objects)} objects x {len(seeds)} seeds; trials: {out}")
    for setting in settings:
        store = out / f"{store_prefix}-{_tag(setting)}"
        t = pd.DataFrame(setting_trials(run_one, objects, seeds, setting, store, args.jobs))
        print("\n".join(trial_share_lines(t, label(setting), detail)))


def on_off_settings(parser, value: str, flag: str, trials: int) -> list[str]:
    """A script's rule settings from ``value`` (``on``, ``off`` or ``on,off``) for its option
    ``flag``; a bad one, or ``trials`` under 1, is refused by name (``parser.error``)."""
    settings = value.split(",")
    if any(s not in ("on", "off") for s in settings) or trials < 1:
        parser.error(f"{flag}: on, off or on,off (got '{value}'); --trials must be >= 1")
    return settings


def number_settings(
    parser, value: str, flag: str, units: str, lo: float, hi: float, bound: str, trials: int
) -> list[float]:
    """A script's numeric settings from ``value`` (comma-separated numbers of ``units``) for its
    option ``flag``, each within ``lo..hi`` (``bound`` names the unit and why, e.g. "mm (two
    pads)"); text, a number out of range, or ``trials`` under 1 is refused by name
    (``parser.error``)."""
    try:
        settings = [float(s) for s in value.split(",")]
    except ValueError:
        parser.error(f"{flag}: comma-separated numbers of {units}, got '{value}'")
    if any(not lo <= s <= hi for s in settings) or trials < 1:
        parser.error(f"{flag} must lie in {lo:g}..{hi:g} {bound} and --trials be >= 1")
    return settings
