"""The Python port of the original team's controller gives the built-in bearing controller's
bytes (with velocity matching), in this process and in worker processes, and from the CLI."""
import subprocess

import aislebench
from conftest import REFERENCE_BEARING, WAYPOINTS

PY = {"control.controller": "py_reference_bearing"}


def test_in_process_and_worker_processes_give_the_builtin_bytes(short_waypoints):
    builtin = aislebench.run(short_waypoints, episodes=3, jobs=2)
    one = aislebench.run(short_waypoints, episodes=3, jobs=1, set=PY, plugins=[REFERENCE_BEARING])
    two = aislebench.run(short_waypoints, episodes=3, jobs=2, set=PY, plugins=[REFERENCE_BEARING])
    assert [r["status"] for r in builtin] == ["ok"] * 3
    assert one.csv == builtin.csv
    assert two.csv == builtin.csv


def test_cli_runs_the_python_plugin(tool, short_waypoints, tmp_path):
    builtin = tmp_path / "builtin.csv"
    python = tmp_path / "python.csv"
    common = [tool, "run", short_waypoints, "-n", "2", "-j", "2"]
    subprocess.run(common + ["-o", str(builtin)], check=True, capture_output=True)
    subprocess.run(common + ["--plugin", str(REFERENCE_BEARING), "--set",
                             "control.controller=py_reference_bearing", "-o", str(python)],
                   check=True, capture_output=True)
    assert python.read_bytes() == builtin.read_bytes()
    manifest = (tmp_path / "python.csv.json").read_text()
    assert "controller py_reference_bearing" in manifest and "reference_bearing.py" in manifest


def test_cli_refuses_a_python_file_that_does_not_run(tool, tmp_path):
    broken = tmp_path / "broken.py"
    broken.write_text("raise RuntimeError('no robot here')\n")
    done = subprocess.run([tool, "run", WAYPOINTS, "-n", "1", "--plugin", str(broken), "-o",
                           str(tmp_path / "x.csv")], capture_output=True, text=True)
    assert done.returncode == 2
    assert "RuntimeError: no robot here" in done.stderr and "broken.py" in done.stderr


def test_seed_waypoints_8_seeds_byte_identical(tmp_path):
    """The reference waypoint scenario, 8 seeds: the Python controller's CSV is the built-in
    bearing controller's with the matching fix, byte for byte."""
    matching = {"control.velocity_matching": True}
    builtin = aislebench.run(WAYPOINTS, episodes=8, jobs=2, set={"control.controller": "bearing",
                                                                 **matching},
                             out=str(tmp_path / "builtin.csv"))
    python = aislebench.run(WAYPOINTS, episodes=8, jobs=2, set={**PY, **matching},
                            plugins=[REFERENCE_BEARING], out=str(tmp_path / "python.csv"))
    assert (tmp_path / "python.csv").read_bytes() == (tmp_path / "builtin.csv").read_bytes()
    assert sum(r["blocks_collected"] for r in python) > 0  # the route really ran
    assert [r["status"] for r in python] == ["ok"] * 8


def test_cli_defaults_to_one_worker_with_python_components(tool, short_waypoints, tmp_path):
    # In-process (--no-isolate) one interpreter serves every thread; isolated, each worker
    # process has its own and -j keeps its default.
    done = subprocess.run([tool, "run", short_waypoints, "-n", "1", "--no-isolate",
                           "--plugin", str(REFERENCE_BEARING),
                           "--set", "control.controller=py_reference_bearing", "-o",
                           str(tmp_path / "one.csv")], capture_output=True, text=True, check=True)
    assert "-j defaults to 1" in done.stderr
