"""Components written in Python: registered by name and parameters, used from scenarios like
C++ ones; a Python exception becomes a status=error row carrying its last line while the batch
goes on; readings arrive as numpy views."""
import numpy as np
import pytest

import aislebench


class Stubborn(aislebench.Controller):
    """Turns on the spot (a pair of wheel speeds is a WheelCommand too); with params fail = 1 it
    raises on its 40th step, with fail = 2 it returns a string there."""

    def __init__(self, context):
        super().__init__()
        self.fail = context.params["fail"]
        self.steps = 0

    def step(self, inp):
        self.steps += 1
        if self.fail == 1.0 and self.steps == 40:
            raise ValueError(f"wheel speed out of range at step {self.steps}")
        if self.fail == 2.0 and self.steps == 40:
            return "fast"
        return (-1.0, 1.0)


STUBBORN = {"stubborn": aislebench.Registration(
    "controller", "stubborn", Stubborn, [aislebench.Param("fail", 0.0, min=0.0, max=2.0)])}


def test_python_exception_is_an_error_row_and_the_batch_goes_on(short_waypoints):
    sweep = {"control.controller": "stubborn", "sim.max_time_s": 5,
             "matrix": "{control.params.fail: [0, 1, 2]}"}
    for jobs in (1, 2):
        result = aislebench.run(short_waypoints, episodes=2, jobs=jobs, set=sweep,
                                components=STUBBORN)
        assert [(r["control.params.fail"], r["status"]) for r in result] == [
            ("0", "timeout"), ("0", "timeout"), ("1", "error"), ("1", "error"), ("2", "error"),
            ("2", "error")]
        assert result[2]["message"].endswith("ValueError: wheel speed out of range at step 40")
        assert "controller 'stubborn'" in result[2]["message"]
        assert "step() returned the wrong type" in result[4]["message"]


def test_unknown_parameter_is_a_load_error(short_waypoints):
    with pytest.raises(aislebench.InputError, match="control.params.gain"):
        aislebench.load_scenario(short_waypoints, set={"control.controller": "stubborn",
                                                       "control.params.gain": 2},
                                 components=STUBBORN)


def test_registration_errors():
    with pytest.raises(TypeError, match="not a subclass"):
        aislebench.register("not_a_component", dict)
    with pytest.raises(ValueError, match="already registered"):
        aislebench.run("seed-waypoints", episodes=1,
                       components={"bearing": Stubborn})


def test_a_factory_that_returns_the_wrong_thing_is_an_error_row(short_waypoints):
    bad = {"bad": aislebench.Registration("controller", "bad", lambda context: 42)}
    with pytest.warns(RuntimeWarning, match="cannot be sent to worker processes"):
        result = aislebench.run(short_waypoints, episodes=1, jobs=2,
                                set={"control.controller": "bad"}, components=bad)
    assert result[0]["status"] == "error"
    assert "controller 'bad'" in result[0]["message"] and "int" in result[0]["message"]


class Spinner(aislebench.RobotProgram):
    """A whole program: enables the encoders, the lidar and the camera, turns on the spot for
    2 s and checks every sweep and frame arrives as a read-only numpy view (no copy)."""

    def __init__(self, context):
        super().__init__()
        self.step_s = context.control_step_s
        self.t_s = 0.0
        self.sweeps = 0
        self.frames = 0
        self.start = context.start

    def begin(self, sensors, run):
        sensors.enable(aislebench.Sensor.ENCODERS, self.step_s)
        sensors.enable(aislebench.Sensor.LIDAR, 0.1)
        sensors.enable(aislebench.Sensor.CAMERA, 0.5)

    def step(self, sensors, commands):
        self.t_s = sensors.time_s()
        scan = sensors.lidar()
        if scan is not None:
            ranges = scan.ranges_m
            assert ranges.dtype == np.float64 and ranges.ndim == 1 and len(ranges) > 100
            assert not ranges.flags.owndata and not ranges.flags.writeable
            self.sweeps += 1
        frame = sensors.camera()
        if frame is not None:
            rgb = frame.rgb
            assert rgb.shape == (frame.height_px, frame.width_px, 3) and rgb.dtype == np.uint8
            assert not rgb.flags.owndata and not rgb.flags.writeable
            assert rgb.max() > rgb.min()  # a rendered store, not a blank buffer
            self.frames += 1
        commands.set_wheels(-1.0, 1.0)

    def finished(self):
        if self.t_s >= 2.0 and (self.sweeps < 10 or self.frames < 3):
            raise AssertionError(f"{self.sweeps} sweeps and {self.frames} frames in 2 s")
        return self.t_s >= 2.0

    def odometry_pose(self):
        return aislebench.Pose2(0.0, 0.0, 0.0)

    def world_pose(self):
        return self.start


def test_a_python_robot_program_runs_and_reads_the_lidar(short_waypoints):
    result = aislebench.run(short_waypoints, episodes=1, jobs=1,
                            set={"program.name": "spinner",
                                 "robot.sensors.camera.enabled": True},
                            components={"spinner": Spinner})
    row = result[0]
    assert row["status"] == "ok", row["message"]
    assert 2.0 <= row["sim_time_s"] < 2.2
    assert row["distance_m"] < 0.05  # turning on the spot


def test_registered_components_are_listed():
    registry = aislebench._scenario.make_registry([], [STUBBORN["stubborn"]])
    names = [(kind, name) for kind, name, _, _ in registry.components()]
    assert ("controller", "stubborn") in names and ("controller", "bearing") in names
