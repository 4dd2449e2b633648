"""Prints, each step, what the Webots API reads from the robot's devices, and commands motors past
their limits (tests/webots_host_conventions_test: the readings against the port's own)."""
import json
import math

from controller import Robot


def plain(value):
    """JSON has no NaN: a value not yet sampled prints as null."""
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    return None if value is None or math.isnan(value) else value


robot = Robot()
lidar = robot.getDevice("Hokuyo URG-04LX-UG01")
lidar.enable(32)
compass = robot.getDevice("compass")
compass.enable(32)
gps = robot.getDevice("gps")
gps.enable(64)
left = robot.getDevice("wheel_left_joint")
left_sensor = left.getPositionSensor()
left_sensor.enable(32)
arm_1 = robot.getDevice("arm_1_joint")
arm_1_sensor = robot.getDevice("arm_1_joint_sensor")
arm_1_sensor.enable(32)
left.setPosition(float("inf"))
left.setVelocity(100.0)  # past its limit: clamped to getMaxVelocity()
arm_1.setPosition(10.0)  # past its limit: clamped to getMaxPosition()
for _ in range(4):
    ranges = lidar.getRangeImage()
    print(json.dumps({
        "t": robot.getTime(),
        "first": plain(ranges[0]) if ranges else None,
        "last": plain(ranges[-1]) if ranges else None,
        "compass": plain(list(compass.getValues())),
        "gps": plain(list(gps.getValues())),
        "wheel": plain(left_sensor.getValue()),
        "arm_1": plain(arm_1_sensor.getValue()),
        "max_velocity": left.getMaxVelocity(),
        "max_position": arm_1.getMaxPosition(),
    }), flush=True)
    if robot.step(32) == -1:
        break
