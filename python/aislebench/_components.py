"""Components written in Python: the base classes to subclass and registering them by name.

A registered component is named in a scenario exactly like a built-in or a C++ plugin's one
(``control: {controller: my_pid, params: {kp: 2}}``); its parameters are declared here and
checked when the scenario is loaded.
"""
from __future__ import annotations

import dataclasses
import inspect
import math
from typing import Any, Callable, Iterable, Optional, Sequence

import _aislebench as _core

Controller = _core.Controller
RobotProgram = _core.RobotProgram
Planner = _core.Planner
BlockDetector = _core.BlockDetector

# The kind of each base class, as the registry's tables are called.
_KINDS = (("controller", Controller), ("program", RobotProgram), ("planner", Planner),
          ("detector", BlockDetector))


@dataclasses.dataclass(frozen=True)
class Param:
    """One parameter of a component (``<section>.params.<name>`` in a scenario)."""
    name: str
    default: float = 0.0
    unit: str = ""
    min: float = -math.inf
    max: float = math.inf
    meaning: str = ""


def _as_param(p: Any) -> Param:
    if isinstance(p, Param):
        return p
    if isinstance(p, dict):
        return Param(**p)
    if isinstance(p, (tuple, list)):  # (name, unit, default, min, max, meaning) as in C++
        fields = ("name", "unit", "default", "min", "max", "meaning")
        return Param(**dict(zip(fields, p)))
    raise TypeError(f"a component parameter is a Param, dict or tuple, not {p!r}")


@dataclasses.dataclass
class Registration:
    """A Python component under a name: its kind, factory (usually the class) and schema."""
    kind: str
    name: str
    factory: Callable[[Any], Any]
    params: Sequence[Param] = ()
    summary: str = ""

    def param_specs(self) -> list:
        return [_core.ParamSpec(p.name, p.unit, float(p.default), float(p.min), float(p.max),
                                p.meaning) for p in self.params]

    def source_file(self) -> Optional[str]:
        """The file that defines the factory (recorded with its sha256 in the manifest)."""
        try:
            return inspect.getsourcefile(self.factory)
        except TypeError:
            return None


def kind_of(factory: Any) -> str:
    """The registry table a component class belongs in, from its aislebench base class."""
    if inspect.isclass(factory):
        for kind, base in _KINDS:
            if issubclass(factory, base):
                return kind
    raise TypeError(f"{factory!r} is not a subclass of aislebench.Controller, RobotProgram, "
                    "Planner or BlockDetector; pass kind= for another factory")


def registration(name: str, factory: Any, *, kind: Optional[str] = None,
                 params: Iterable[Any] = (), summary: str = "") -> Registration:
    if not name:
        raise ValueError("a component needs a name")
    doc = (inspect.getdoc(factory) or "").strip().splitlines()
    return Registration(kind or kind_of(factory), name, factory,
                        tuple(_as_param(p) for p in params), summary or (doc[0] if doc else ""))


# The components registered with register() in this process, by name, in registration order.
# Every run() and load_scenario() adds them to its registry; worker processes get them from the
# parent (the classes are pickled by reference, so they must be importable: module level).
_registered: dict[str, Registration] = {}


def register(name: str, factory: Any = None, *, kind: Optional[str] = None,
             params: Iterable[Any] = (), summary: str = ""):
    """Registers a component; also usable as a class decorator: ``@register("my_pid")``."""
    def add(f):
        r = registration(name, f, kind=kind, params=params, summary=summary)
        old = _registered.get(name)
        # The same class registered again (a module imported twice, a worker process) is fine.
        if old is not None and getattr(old.factory, "__qualname__", None) != getattr(
                f, "__qualname__", object()):
            raise ValueError(f"component name '{name}' is already registered by {old.factory!r}")
        _registered[name] = r
        return f
    return add if factory is None else add(factory)


def unregister(name: str) -> None:
    _registered.pop(name, None)


def registered() -> list[Registration]:
    return list(_registered.values())


def as_registrations(components: Any) -> list[Registration]:
    """run(components=...): Registrations, registered classes, or {name: class}."""
    if components is None:
        return []
    if isinstance(components, dict):
        return [c if isinstance(c, Registration) else registration(n, c)
                for n, c in components.items()]
    out = []
    for c in components:
        if isinstance(c, Registration):
            out.append(c)
        else:
            found = [r for r in _registered.values() if r.factory is c]
            if not found:
                raise ValueError(f"{c!r} is not registered: pass {{name: class}} or register it")
            out.extend(found)
    return out
