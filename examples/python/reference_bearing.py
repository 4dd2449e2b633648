"""The original student team's waypoint controller, in Python, as an aislebench component.

Their Webots controller turned on the spot until the bearing to the next waypoint was within a
tolerance, then drove straight, turning again when the error grew (the "angle_check" picked the
nearer of e and e +- 2 pi). Its fix for TIAGo's unequal wheel lag: while driving straight, when
one wheel's measured speed falls more than TOLERANCE (0.1 rad/s in their code) below the
other's, the faster wheel is sent the slower one's absolute measured speed + 0.1 (the team's code;
in their robot the left wheel was the slow one, so the faster wheel waits for the slower).

Registered as ``py_reference_bearing``; name it in a scenario (``control: {controller:
py_reference_bearing}``) or with ``--set control.controller=py_reference_bearing``, and load this file with
``aislebench run --plugin examples/python/reference_bearing.py`` or ``aislebench.run(...,
plugins=["examples/python/reference_bearing.py"])``. It gives the same bytes as the built-in
``bearing`` controller with ``control.velocity_matching: true``: the same floating-point
operations in the same order (Python floats are IEEE doubles; math calls the same libm).
"""
import math

import aislebench

__version__ = "1.0"

_TWO_PI = 2.0 * math.pi


def angle_check(error_rad: float) -> float:
    """The nearer of e and e +- 2 pi, in (-pi, pi] (aislebench.wrap_angle, in Python)."""
    a = math.remainder(error_rad, _TWO_PI)
    return a + _TWO_PI if a <= -math.pi else a


@aislebench.register("py_reference_bearing",
                     summary="the original team's bearing controller with wheel-speed matching, "
                             "in Python")
class ReferenceBearing(aislebench.Controller):
    def __init__(self, context):
        super().__init__()
        c = context.control
        self.tolerance_rad = c.bearing_tolerance_rad  # turn-then-drive threshold
        self.retry_rad = c.bearing_retry_rad  # while driving, turn again above this
        self.turn_speed = c.turn_speed_rad_s
        self.drive_speed = c.drive_speed_rad_s
        self.matching_tolerance = c.matching_tolerance_rad_s  # the team's TOLERANCE, 0.1
        self.matching_offset = c.matching_offset_rad_s  # the team's "+ 0.1"
        self.driving = False

    def begin_segment(self):
        self.driving = False

    def step(self, inp):
        pose, target = inp.pose, inp.target
        bearing = math.atan2(target.y_m - pose.y_m, target.x_m - pose.x_m)
        error = angle_check(bearing - pose.yaw_rad)
        if abs(error) < self.tolerance_rad:
            self.driving = True
        if abs(error) > self.retry_rad:
            self.driving = False
        if not self.driving:
            s = self.turn_speed if error > 0.0 else -self.turn_speed
            return aislebench.WheelCommand(-s, s)
        v = self.drive_speed
        return aislebench.WheelCommand(*self.match(v, inp.measured))

    def match(self, v, measured):
        """The wheel-speed matching fix as the team's code committed it: if lin_velL < lin_velR -
        TOLERANCE, vR = abs(lin_velL) + 0.1; elif lin_velR < lin_velL - TOLERANCE, vL =
        abs(lin_velR) + 0.1."""
        if v == 0.0:
            return v, v
        left, right = measured.left_rad_s, measured.right_rad_s
        if left < right - self.matching_tolerance:
            return v, abs(left) + self.matching_offset
        if right < left - self.matching_tolerance:
            return abs(right) + self.matching_offset, v
        return v, v
