"""Scenarios from Python: a recipe (file or shipped name, --set overrides, seed, episodes,
plugins) loaded against a component registry. The recipe is what worker processes get: each
loads the same scenario again, so the batch never needs the GIL of one process.
"""
from __future__ import annotations

import dataclasses
import os
from typing import Any, Mapping, Optional, Sequence

import _aislebench as _core

from . import _components


def _set_text(sets: Any) -> tuple:
    """set={"robot.sway.enabled": False} or ["robot.sway.enabled=false"] -> CLI --set lines."""
    if sets is None:
        return ()
    if isinstance(sets, Mapping):
        out = []
        for key, value in sets.items():
            if isinstance(value, bool):
                value = "true" if value else "false"
            out.append(f"{key}={value}")
        return tuple(out)
    return tuple(sets)


@dataclasses.dataclass(frozen=True)
class Recipe:
    path: str = ""  # "" = the built-in grocery store
    sets: tuple = ()
    seed: Optional[int] = None
    episodes: Optional[int] = None
    plugins: tuple = ()  # shared libraries and .py files, in load order

    def with_overrides(self, episodes=None, seed=None, sets=None, plugins=()):
        return dataclasses.replace(
            self, episodes=self.episodes if episodes is None else episodes,
            seed=self.seed if seed is None else seed, sets=self.sets + _set_text(sets),
            plugins=self.plugins + tuple(os.fspath(p) for p in plugins))


def make_registry(plugins: Sequence[str], registrations: Sequence[_components.Registration]):
    """Built-ins, then the plugins, then the Python components (each file recorded)."""
    registry = _core.Registry()
    for p in plugins:
        registry.load(p)
    by_file: dict = {}
    for r in registrations:
        registry.add(r.kind, r.name, r.summary, r.param_specs(), r.factory,
                     r.source_file() or "python")
        listed = {"program": "robot program", "detector": "block detector"}.get(r.kind, r.kind)
        by_file.setdefault(r.source_file(), []).append(f"{listed} {r.name}")
    for path, names in by_file.items():
        if path and os.path.isfile(path):
            registry.record(path, "", names)
    return registry


def load(recipe: Recipe, registrations: Sequence[_components.Registration]):
    registry = make_registry(recipe.plugins, registrations)
    return _core.LoadedSet(registry, recipe.path, list(recipe.sets), recipe.seed,
                           recipe.episodes)


class Scenario:
    """A loaded scenario set: its configurations (the matrix), episodes and digest."""

    def __init__(self, recipe: Recipe, registrations=None):
        self.recipe = recipe
        self.registrations = list(registrations if registrations is not None
                                  else merged_registrations(None))
        self._loaded = load(recipe, self.registrations)

    @property
    def loaded(self):
        return self._loaded

    @property
    def source(self) -> str:
        return self._loaded.source

    @property
    def digest(self) -> str:
        return self._loaded.digest

    @property
    def swept_keys(self) -> list:
        return self._loaded.swept_keys

    @property
    def configs(self) -> int:
        return self._loaded.config_count

    @property
    def rows(self) -> int:
        return self._loaded.row_count

    def __repr__(self):
        return (f"Scenario({self.source!r}, configs={self.configs}, rows={self.rows}, "
                f"digest={self.digest})")


def load_scenario(path: Any = "", set: Any = None, *, seed: Optional[int] = None,
                  episodes: Optional[int] = None, plugins: Sequence[Any] = (),
                  components: Any = None) -> Scenario:
    """Loads a scenario file or shipped name ("" = the built-in store) as `aislebench run`
    would with --set, --seed, -n and --plugin. Bad input raises aislebench.InputError naming
    file, line and key."""
    recipe = Recipe(os.fspath(path), _set_text(set), seed, episodes,
                    tuple(os.fspath(p) for p in plugins))
    return Scenario(recipe, merged_registrations(components))


def merged_registrations(components: Any) -> list:
    """The process-wide registrations, then run()'s own components (a name given in both once,
    the explicit one winning)."""
    by_name = {r.name: r for r in _components.registered()}
    for r in _components.as_registrations(components):
        by_name[r.name] = r
    return list(by_name.values())
