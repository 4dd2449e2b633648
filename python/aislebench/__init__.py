"""aislebench from Python: load scenarios, run seeded batches (in parallel, byte-identical to
the command line tool's CSVs), compare runs, and write robot software components in Python.

    import aislebench
    result = aislebench.run("reference-waypoints", episodes=8, jobs=2, out="runs/a.csv")
    print(aislebench.compare("runs/base.csv", result))
"""
from _aislebench import (  # noqa: F401  (the C++ types a component reads and writes)
    BlockDetector, Blob, CameraImage, CommandSink, CompassReading, ControlInput, Controller,
    ControlParams, EncoderReading, InputError, LidarScan, OdometryParams, PixelBox, PlanAttempt,
    PlanQuery, Planner, Point2, Pose2, RobotProgram, RunStart, Sensor, SensorPort,
    WheelCommand, WheelSpeeds, metrics, wrap_angle)

from ._batch import run  # noqa: F401
from ._compare import Comparison, compare  # noqa: F401
from ._env import Env  # noqa: F401
from ._components import Param, Registration, register, registered, unregister  # noqa: F401
from ._results import RunResult  # noqa: F401
from ._scenario import Scenario, load_scenario  # noqa: F401

__version__ = "0.1.0"
