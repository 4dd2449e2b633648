"""Running a ``.py`` plugin file (``--plugin my_controller.py``, ``plugins: [...]``, plugins=).

The file is executed as a fresh module; what it registers with aislebench.register (or the
decorator) during that run is its set of components. Its ``__version__``, when it sets one, is
recorded in the manifest beside the file's sha256.
"""
from __future__ import annotations

import importlib.util
import os
import sys

from . import _components


def load_file(path: str):
    """Runs the file; returns (version, [Registration...]) of what it registered."""
    before = dict(_components._registered)
    name = "aislebench_plugin_" + os.path.splitext(os.path.basename(path))[0]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot load {path} as a Python module")
    module = importlib.util.module_from_spec(spec)
    # Registered so that pickling its classes by reference works in this process.
    sys.modules[name] = module
    spec.loader.exec_module(module)
    added = [r for n, r in _components._registered.items()
             if n not in before or before[n] is not r]
    # A plugin file's components are the file's own: a run adds them from the file, not again
    # from the process-wide list.
    for r in added:
        _components._registered.pop(r.name, None)
    return str(getattr(module, "__version__", "")), added
