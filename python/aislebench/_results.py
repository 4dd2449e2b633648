"""A batch's rows in Python: the CSV text the CLI would write, parsed into a list of dicts, a
numpy structured array and (when pandas is importable) a DataFrame."""
from __future__ import annotations

import csv
import io
import math
from typing import Optional

import numpy as np

_INT_COLUMNS = ("config", "episode")


def _number(text: str) -> float:
    return math.nan if text == "" else float(text)  # "inf", "-inf" parse as floats


class RunResult:
    """The rows of one run, in (config, episode) order, as in its CSV."""

    def __init__(self, csv_text: str, path: Optional[str], loaded, swept_keys, tuples):
        self.csv = csv_text
        self.path = path  # OUT.csv when written (its manifest is OUT.csv.json)
        self._loaded = loaded
        self._tuples = tuples
        reader = csv.reader(io.StringIO(csv_text))
        self.columns = next(reader)
        self._swept = set(swept_keys)
        text_columns = set(_INT_COLUMNS) | {"seed", "status", "message"} | self._swept
        self.metric_columns = [c for c in self.columns if c not in text_columns]
        self.rows = []
        for cells in reader:
            row = {}
            for name, cell in zip(self.columns, cells):
                if name in _INT_COLUMNS:
                    row[name] = int(cell)
                elif name == "seed":
                    row[name] = int(cell)
                elif name in ("status", "message") or name in self._swept:
                    row[name] = cell
                else:
                    row[name] = _number(cell)
            self.rows.append(row)

    def __len__(self):
        return len(self.rows)

    def __iter__(self):
        return iter(self.rows)

    def __getitem__(self, i):
        return self.rows[i]

    @property
    def array(self) -> np.ndarray:
        """A numpy structured array, one record per row, fields named like the CSV columns."""
        fields = []
        for name in self.columns:
            if name in _INT_COLUMNS:
                fields.append((name, np.int64))
            elif name == "seed":
                fields.append((name, np.uint64))
            elif name in ("status", "message") or name in self._swept:
                width = max([len(r[name]) for r in self.rows] + [1])
                fields.append((name, f"U{width}"))
            else:
                fields.append((name, np.float64))
        return np.array([tuple(r[c] for c in self.columns) for r in self.rows],
                        dtype=fields)

    @property
    def frame(self):
        """A pandas DataFrame of the rows, or None when pandas is not importable."""
        try:
            import pandas
        except ImportError:
            return None
        return pandas.DataFrame(self.rows, columns=self.columns)

    def errors(self) -> list:
        return [r for r in self.rows if r["status"] == "error"]

    def __repr__(self):
        where = f", path={self.path!r}" if self.path else ""
        return f"RunResult({len(self.rows)} rows{where})"
