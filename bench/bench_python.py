"""The cost of a Python controller, for the README's figures: the reference waypoint route with
the built-in bearing controller and with its Python port (examples/python/reference_bearing.py,
byte-identical rows), in this process with jobs=1, then the Python one with jobs=2 (two worker
processes). Prints wall seconds, episodes per second, and the Python controller's overhead per
control step (the time difference over the control steps both ran), and what one step of
aislebench.Env costs.

    PYTHONPATH=build/python python3 bench/bench_python.py [EPISODES]   (default 24)
"""
import os
import resource
import sys
import time

import aislebench

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLUGIN = os.path.join(ROOT, "examples", "python", "reference_bearing.py")
CONTROL_STEP_S = 0.032  # the waypoint scenario's control step (RobotKnowledge.control_step_s)


def cpu_s():
    """CPU seconds of this process (all its threads) and of its finished worker processes:
    what other load on the machine does not inflate."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def timed(**kwargs):
    start, cpu = time.perf_counter(), cpu_s()
    result = aislebench.run("seed-waypoints", **kwargs)
    return time.perf_counter() - start, cpu_s() - cpu, result


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 24
    py = dict(set={"control.controller": "py_reference_bearing"}, plugins=[PLUGIN])
    t_cpp, cpu_cpp, cpp = timed(episodes=n, jobs=1)
    t_py1, cpu_py1, py1 = timed(episodes=n, jobs=1, **py)
    t_py2, cpu_py2, py2 = timed(episodes=n, jobs=2, **py)
    assert cpp.csv == py1.csv == py2.csv, "the Python controller's rows differ"
    steps = sum(r["sim_time_s"] for r in cpp) / CONTROL_STEP_S
    print(f"{n} episodes of seed-waypoints, {steps:.0f} control steps")
    print(f"built-in bearing, jobs=1:     {t_cpp:7.2f} s  {n / t_cpp:6.2f} episodes/s")
    print(f"py_reference_bearing, jobs=1:      {t_py1:7.2f} s  {n / t_py1:6.2f} episodes/s")
    print(f"py_reference_bearing, jobs=2:      {t_py2:7.2f} s  {n / t_py2:6.2f} episodes/s "
          f"({t_py1 / t_py2:.2f}x jobs=1)")
    print(f"Python controller overhead:   {(t_py1 - t_cpp) / steps * 1e6:7.2f} us per control step "
          f"(wall), {(cpu_py1 - cpu_cpp) / steps * 1e6:.2f} us (CPU)")
    print(f"CPU seconds:                  built-in jobs=1 {cpu_cpp:.2f}, Python jobs=1 "
          f"{cpu_py1:.2f}, Python jobs=2 {cpu_py2:.2f} (both processes)")
    env = aislebench.Env("seed-waypoints")
    env.reset(episode=0)
    start, cpu = time.perf_counter(), cpu_s()
    for _ in range(5000):
        env.step((3.0, 3.2))
    wall, cpu = time.perf_counter() - start, cpu_s() - cpu
    print(f"aislebench.Env (program agent): {wall / 5000 * 1e6:7.1f} us per step (wall), "
          f"{cpu / 5000 * 1e6:.1f} us (CPU), physics included")
    print(f"load average while measuring: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
