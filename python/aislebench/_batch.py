"""aislebench.run: a scenario's episodes, in this process on the worker pool (C++ components:
the GIL is released for the whole batch) or, when Python components run and jobs > 1, in
worker processes, one GIL each. Either way the rows, and so the CSV, are the same bytes for
any jobs: each row depends only on the scenario and its (config, episode)."""
from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
import tempfile
import pickle
import time
import warnings
from typing import Any, Optional, Sequence

import _aislebench as _core

from . import _components, _scenario
from ._results import RunResult

# Worker-process state: the scenario each recipe loads to, loaded once per process.
_worker_sets: dict = {}


def _worker_rows(recipe, registrations, shard_index, shard_count):
    key = (recipe, tuple((r.kind, r.name) for r in registrations))
    loaded = _worker_sets.get(key)
    if loaded is None:
        loaded = _worker_sets[key] = _scenario.load(recipe, registrations)
    return loaded.run_rows(1, shard_index, shard_count)


def _uses_python(recipe, registrations) -> bool:
    return bool(registrations) or any(str(p).endswith(".py") for p in recipe.plugins)


def _unpicklable(registrations) -> list:
    """Names of the components a worker process could not be sent (pickle sends a class by
    its module and name: a lambda or a class defined inside a function cannot go)."""
    names = []
    for r in registrations:
        try:
            pickle.dumps(r)
        except (pickle.PicklingError, AttributeError, TypeError):
            names.append(r.name)
    return names


def _in_processes(recipe, registrations, jobs: int, rows: int):
    """The rows in `jobs` spawned processes. More shards than processes even out episodes of
    different lengths; a process loads the scenario once for all its shards."""
    shards = max(1, min(rows, 4 * jobs))
    context = multiprocessing.get_context("spawn")  # fork would copy the parent's TBB threads
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
        parts = pool.map(_worker_rows, [recipe] * shards, [registrations] * shards,
                         range(1, shards + 1), [shards] * shards)
        out = [row for part in parts for row in part]
    out.sort(key=lambda t: (t[0], t[1]))
    return out


def _command_line(recipe, jobs) -> list:
    line = ["aislebench.run", recipe.path or "<built-in grocery>"]
    if recipe.episodes is not None:
        line.append(f"episodes={recipe.episodes}")
    if recipe.seed is not None:
        line.append(f"seed={recipe.seed}")
    line += [f"set={s}" for s in recipe.sets] + [f"plugin={p}" for p in recipe.plugins]
    return line + [f"jobs={jobs}"]


def run(scenario: Any = "", *, episodes: Optional[int] = None, jobs: Optional[int] = None,
        plugins: Sequence[Any] = (), components: Any = None, out: Optional[str] = None,
        set: Any = None, seed: Optional[int] = None) -> RunResult:
    """Runs the scenario's episodes as `aislebench run` does and returns the rows. `scenario`:
    a Scenario from load_scenario, or a file / shipped name. With `out`, writes OUT.csv, its
    manifest OUT.csv.json and OUT.csv.timing.json exactly as the CLI does."""
    if isinstance(scenario, _scenario.Scenario):
        recipe, registrations = scenario.recipe, list(scenario.registrations)
        if components is not None:
            registrations = [r for r in registrations
                             if r.name not in {c.name for c in
                                               _components.as_registrations(components)}]
            registrations += _components.as_registrations(components)
    else:
        recipe = _scenario.Recipe(os.fspath(scenario))
        registrations = _scenario.merged_registrations(components)
    recipe = recipe.with_overrides(episodes=episodes, seed=seed, sets=set, plugins=plugins)
    jobs = _core.default_jobs() if jobs is None else int(jobs)
    if jobs < 1:
        raise ValueError("jobs must be at least 1")
    loaded = _scenario.load(recipe, registrations)
    start = time.monotonic()  # for the timing file only, never in the CSV or manifest
    parallel = jobs > 1 and _uses_python(recipe, registrations)
    if parallel and _unpicklable(registrations):
        warnings.warn(f"components {', '.join(_unpicklable(registrations))} cannot be sent to "
                      "worker processes (define them at module level); running the batch in "
                      "this process, where the GIL serialises the Python calls", RuntimeWarning)
        parallel = False
    if parallel:
        rows = _in_processes(recipe, registrations, min(jobs, loaded.row_count),
                             loaded.row_count)
    else:
        rows = loaded.run_rows(jobs)
    wall_s = time.monotonic() - start
    if out is not None:
        out = os.fspath(out)
        loaded.write(out, rows, _command_line(recipe, jobs), wall_s)
    return RunResult(loaded.csv(rows), out, loaded, loaded.swept_keys, rows)


def written(result: RunResult) -> str:
    """The CSV path of a result, writing it (and its manifest) to a temporary file if needed."""
    if result.path:
        return result.path
    directory = tempfile.mkdtemp(prefix="aislebench-")
    path = os.path.join(directory, "run.csv")
    result._loaded.write(path, result._tuples, ["aislebench.run"], 0.0)
    result.path = path
    return path
