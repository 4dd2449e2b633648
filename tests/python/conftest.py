"""pytest setup for the aislebench Python module: the module comes from the build tree
(PYTHONPATH=<build>/python, as scripts/test sets it); the tool beside it runs the CLI side of
the tests (AISLEBENCH_TOOL, default <build>/tool/aislebench)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE_BEARING = ROOT / "examples" / "python" / "reference_bearing.py"
WAYPOINTS = "seed-waypoints"  # scenarios/reference-waypoints.yaml by its old name


def build_dir() -> pathlib.Path:
    import _aislebench
    return pathlib.Path(_aislebench.__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def tool() -> str:
    return os.environ.get("AISLEBENCH_TOOL", str(build_dir() / "bench" / "aislebench"))


@pytest.fixture(scope="session")
def short_waypoints(tmp_path_factory) -> str:
    """The reference waypoint run cut to its first two waypoints (one grab): a few seconds per
    episode, with the same controller, lag and sway."""
    path = tmp_path_factory.mktemp("scenarios") / "short.yaml"
    path.write_text(f"base: {ROOT / 'scenarios' / 'reference-waypoints.yaml'}\n"
                    "mission:\n  waypoints: [[0, 2.4, -1], [1.1481, 2.5427, 1, 0]]\n")
    return str(path)
