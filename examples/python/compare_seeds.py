"""Runs 20 seeds of the Python seed controller against the built-in bearing controller (both
with the wheel-speed matching fix) on the reference waypoint scenario and prints compare.

    PYTHONPATH=build/python python3 examples/python/compare_seeds.py [OUT_DIR]
"""
import os
import sys

import aislebench

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "py-seed-runs"
    os.makedirs(out, exist_ok=True)
    matching = {"control.velocity_matching": True}
    builtin = aislebench.run("seed-waypoints", episodes=20, set=matching,
                             out=os.path.join(out, "builtin.csv"))
    python = aislebench.run("seed-waypoints", episodes=20,
                            set={**matching, "control.controller": "py_reference_bearing"},
                            plugins=[os.path.join(HERE, "reference_bearing.py")],
                            out=os.path.join(out, "python.csv"))
    print(aislebench.compare(builtin, python))
    same = builtin.csv == python.csv
    print("the CSVs are byte-identical" if same else "the CSVs differ")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
