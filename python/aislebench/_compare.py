"""aislebench.compare: the CLI's `compare` of two runs, its text and its verdicts."""
from __future__ import annotations

import json
import os
from typing import Any

import _aislebench as _core

from ._batch import written
from ._results import RunResult


def _path(run: Any) -> str:
    return written(run) if isinstance(run, RunResult) else os.fspath(run)


class Comparison:
    """`text` is what `aislebench compare` prints; `data` its JSON report; `verdicts` maps
    (configuration label, metric) to the verdict (better, worse, no change, ...)."""

    def __init__(self, text: str, data: Any):
        self.text = text
        self.data = data

    @property
    def verdicts(self) -> dict:
        out = {}
        for group in self.data["configs"]:
            config = group["config"]
            label = ", ".join(f"{k}={v}" for k, v in config.items()) if config else "all rows"
            for metric in group["metrics"]:
                out[(label, metric["metric"])] = metric["verdict"]
        return out

    def __str__(self):
        return self.text

    def __repr__(self):
        return self.text


def compare(base: Any, candidate: Any, *, format: str = "text", alpha: float = 0.05,
            band_pct: float = 5.0, force: bool = False) -> Comparison:
    """Compares two runs (RunResults or CSV paths) as `aislebench compare` does."""
    a, b = _path(base), _path(candidate)
    text = _core.compare_report(a, b, format, alpha, band_pct, force)
    data = json.loads(_core.compare_report(a, b, "json", alpha, band_pct, force))
    return Comparison(text, data)
