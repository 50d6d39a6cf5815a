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
    tag = format(setting, "g") if isinstance(setting, float) else str(setting)
    return f"{label}|{seed}|{tag}"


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
