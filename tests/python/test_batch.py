"""Batches from Python: rows as dicts and a numpy structured array, the CLI's CSV and manifest
with out=, scenario loading errors, and compare's verdicts."""
import json
import math
import subprocess

import numpy as np
import pytest

import aislebench


def test_rows_match_the_cli_csv(tool, short_waypoints, tmp_path):
    out = tmp_path / "py.csv"
    result = aislebench.run(short_waypoints, episodes=3, jobs=2, seed=7, out=str(out))
    cli = tmp_path / "cli.csv"
    subprocess.run([tool, "run", short_waypoints, "-n", "3", "--seed", "7", "-o", str(cli)],
                   check=True, capture_output=True)
    assert out.read_bytes() == cli.read_bytes() == result.csv.encode()
    manifest = json.loads((tmp_path / "py.csv.json").read_text())
    cli_manifest = json.loads((tmp_path / "cli.csv.json").read_text())
    assert set(manifest) == set(cli_manifest)
    assert manifest["scenario"] == cli_manifest["scenario"]
    assert manifest["batch_key"] == cli_manifest["batch_key"]
    assert (tmp_path / "py.csv.timing.json").exists()


def test_rows_as_dicts_and_numpy(short_waypoints):
    result = aislebench.run(short_waypoints, episodes=2, jobs=1)
    assert [r["episode"] for r in result] == [0, 1]
    assert all(isinstance(r["seed"], int) and r["status"] == "ok" for r in result)
    assert math.isnan(result[0]["detections_tp"]) or result[0]["detections_tp"] >= 0
    a = result.array
    assert a.dtype["blocks_collected"] == np.float64 and a.dtype["seed"] == np.uint64
    assert list(a["seed"]) == [r["seed"] for r in result]
    assert a["sim_time_s"][1] == result[1]["sim_time_s"] > 0.0


def test_a_matrix_gives_its_swept_columns(short_waypoints):
    scenario = aislebench.load_scenario(short_waypoints, episodes=1)
    assert scenario.configs == 1
    with_sweep = aislebench.run(short_waypoints, episodes=1, jobs=2,
                                set={"matrix": "{control.velocity_matching: [false, true]}"})
    assert [r["control.velocity_matching"] for r in with_sweep] == ["false", "true"]


def test_bad_input_names_the_key(short_waypoints):
    with pytest.raises(aislebench.InputError, match="control.controller"):
        aislebench.load_scenario(short_waypoints, set={"control.controller": "no_such"})
    with pytest.raises(aislebench.InputError, match="no_such_scenario"):
        aislebench.load_scenario("no_such_scenario")


def test_compare_gives_the_cli_verdicts(tool, short_waypoints, tmp_path):
    # Six seed pairs: the fewest with which a paired Wilcoxon test can reach p < 0.05.
    base = aislebench.run(short_waypoints, episodes=6, jobs=2, out=str(tmp_path / "a.csv"))
    slow = aislebench.run(short_waypoints, episodes=6, jobs=2,
                          set={"control.turn_speed_rad_s": 0.5}, out=str(tmp_path / "b.csv"))
    comparison = aislebench.compare(base, slow)
    cli = subprocess.run([tool, "compare", str(tmp_path / "a.csv"), str(tmp_path / "b.csv")],
                         check=True, capture_output=True, text=True)
    assert comparison.text == cli.stdout
    assert comparison.verdicts[("all rows", "sim_time_s")] == "changed", comparison.text
    assert comparison.verdicts[("all rows", "blocks_total")] == "no change"
