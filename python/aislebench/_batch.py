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
import queue
import threading
import time
import warnings
from typing import Any, Optional, Sequence

import _aislebench as _core

from . import _components, _scenario
from ._results import RunResult

# A worker process's scenario, loaded by its first task and kept for the next ones (with the
# per-worker caches its rows share, as a worker thread's).
_worker_loaded: dict = {}


def _worker_rows(recipe, registrations, refs):
    """In a worker process: the given (config, episode) rows."""
    key = (recipe, tuple((r.kind, r.name) for r in registrations))
    if key not in _worker_loaded:
        _worker_loaded.clear()
        _worker_loaded[key] = _scenario.load(recipe, registrations)
    return _worker_loaded[key].run_row_list(refs)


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


def _in_processes(loaded, recipe, registrations, jobs: int):
    """The rows on `jobs` workers: this process (its C++ runs with the GIL released; its Python
    components take it per call) and jobs - 1 spawned processes, one interpreter and GIL each.
    Rows are handed out one at a time as workers become free, so episodes of different lengths
    even out; each worker keeps its loaded scenario and per-worker caches for all its rows."""
    work = queue.SimpleQueue()
    for ref in loaded.row_refs:
        work.put([ref])
    done = []  # list.append is atomic: the workers' threads add to it
    failures = []

    def drain(run_chunk):
        try:
            while True:
                try:
                    chunk = work.get_nowait()
                except queue.Empty:
                    return
                done.extend(run_chunk(chunk))
        except BaseException as e:  # re-raised in the caller's thread (Ctrl-C included)
            failures.append(e)
            while True:  # the other workers stop after their current row
                try:
                    work.get_nowait()
                except queue.Empty:
                    break

    context = multiprocessing.get_context("spawn")  # fork would copy the parent's TBB threads
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs - 1, mp_context=context) as pool:
        def remote(chunk):
            try:
                return pool.submit(_worker_rows, recipe, registrations, chunk).result()
            except concurrent.futures.process.BrokenProcessPool as e:
                raise RuntimeError(
                    "a worker process died: it could not import a component class (define "
                    "components at module level of a module the workers can import, or load "
                    "them from a .py plugin file), or a component crashed it") from e

        threads = [threading.Thread(target=drain, args=(remote,)) for _ in range(jobs - 1)]
        for t in threads:
            t.start()
        drain(loaded.run_row_list)
        for t in threads:
            t.join()
    if failures:
        raise failures[0]
    return sorted(done, key=lambda t: (t[0], t[1]))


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
        rows = _in_processes(loaded, recipe, registrations, min(jobs, loaded.row_count))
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
