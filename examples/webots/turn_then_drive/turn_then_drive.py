"""A Webots controller for the TIAGo in the grocery store, written against Webots' own Python API
(`from controller import Robot`): the reference project's method as its report describes it.

It drives the reference route's waypoints in its odometry frame (origin at the start, x forward)
with a turn-then-drive bearing controller: turn on the spot until the bearing error is under
0.05 rad, then drive, re-computing the bearing every step. Its odometry integrates the wheels'
position sensors (lin_vel = dposition / dt, dist = lin_vel / MAX_SPEED * MAX_SPEED_MS * dt). While
both wheels are commanded the same speed it applies the team's wheel-speed matching as their code
committed it. At a grab waypoint it stops and runs the grasp states Arm Out -> Arm Up/Down ->
Grab -> Arm to Basket -> Drop for a fixed number of steps each, with the team's joint presets.
It reports its pose belief through customData ("pose X Y YAW", world frame: its start read from
the GPS and compass) and draws its path on the display. Nothing here is aislebench's: the same
file runs in Webots."""
import math

from controller import Robot

MAX_SPEED = 7.0  # rad/s
MAX_SPEED_MS = 0.633  # m/s
AXLE_LENGTH = 0.4044  # m
TOLERANCE = 0.1  # rad/s: the matching's dead band, as the team's code has it

# [x, y, action]: -1 turn only, 1 high block, 0 low block (odometry frame, metres).
WAYPOINTS = [(0, 2.4, -1), (1.1481, 2.5427, 1), (6.6089, 2.6320, 0), (7.3597, 2.5050, 1),
             (7.34, 1.8, -1), (5.6903, 1.0026, 0), (2.5921, 0.9735, 1), (2.4312, 0.9475, 0),
             (0, 1.10, -1)]
PRESETS = {  # arm_1 .. arm_7, rad
    "out": [1.3, -0.2, 0, -0.2, 0, 0, 0],
    "high": [2.68, 0.3, -1, -0.32, -2.07, 1.2, 2.07],
    "low": [2.68, -0.4, -1, -0.32, -2.07, 1.2, 2.07],
    "basket": [1.6, 1.02, 0, 2.29, -2.07, 1.39, 2.07],
}
GRASP = [("out", 0.045, 60), ("reach", 0.045, 80), ("reach", 0.0, 40), ("basket", 0.0, 90),
         ("basket", 0.045, 30), ("out", 0.045, 40)]  # (preset, finger opening m, steps)


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


robot = Robot()
timestep = int(robot.getBasicTimeStep())
left = robot.getDevice("wheel_left_joint")
right = robot.getDevice("wheel_right_joint")
for wheel in (left, right):
    wheel.setPosition(float("inf"))
    wheel.setVelocity(0.0)
left_sensor = left.getPositionSensor()
right_sensor = right.getPositionSensor()
for sensor in (left_sensor, right_sensor):
    sensor.enable(timestep)
arm = [robot.getDevice("arm_%d_joint" % i) for i in range(1, 8)]
fingers = [robot.getDevice("gripper_left_finger_joint"),
           robot.getDevice("gripper_right_finger_joint")]
torso = robot.getDevice("torso_lift_joint")
torso.setPosition(0.315)
gps = robot.getDevice("gps")
gps.enable(timestep)
compass = robot.getDevice("compass")
compass.enable(timestep)
display = robot.getDevice("display")
display.setColor(0xFF0000)

x = y = theta = 0.0
origin = None
last = None
waypoint = 0
grasp_step = None  # (phase index, steps left) while grasping

while robot.step(timestep) != -1:
    pos = (left_sensor.getValue(), right_sensor.getValue())
    if origin is None:
        north = compass.getValues()
        here = gps.getValues()
        origin = (here[0], here[1], math.atan2(north[0], north[1]))
        last = pos
        continue
    dt = timestep / 1000.0
    lin_vel = [(p - q) / dt for p, q in zip(pos, last)]
    last = pos
    dist = [v / MAX_SPEED * MAX_SPEED_MS * dt for v in lin_vel]
    x += (dist[0] + dist[1]) / 2.0 * math.cos(theta)
    y += (dist[0] + dist[1]) / 2.0 * math.sin(theta)
    theta += (dist[1] - dist[0]) / AXLE_LENGTH
    ox, oy, oyaw = origin
    wx = ox + x * math.cos(oyaw) - y * math.sin(oyaw)
    wy = oy + x * math.sin(oyaw) + y * math.cos(oyaw)
    robot.setCustomData("pose %.6f %.6f %.6f" % (wx, wy, wrap(oyaw + theta)))
    display.drawPixel(180 + x * 20.0, 180 - y * 20.0)  # float coordinates, as students write them

    if grasp_step is not None:
        phase, steps = grasp_step
        name, opening, _ = GRASP[phase]
        action = WAYPOINTS[waypoint][2]
        preset = PRESETS["high" if action == 1 else "low"] if name == "reach" else PRESETS[name]
        for joint, target in zip(arm, preset):
            joint.setVelocity(joint.getMaxVelocity() / 2.0)
            joint.setPosition(target)
        for finger in fingers:
            finger.setPosition(opening)
        steps -= 1
        if steps > 0:
            grasp_step = (phase, steps)
        elif phase + 1 < len(GRASP):
            grasp_step = (phase + 1, GRASP[phase + 1][2])
        else:
            grasp_step = None
            waypoint += 1
        continue
    if waypoint >= len(WAYPOINTS):
        break  # the route is done: the episode ends with the controller
    gx, gy, action = WAYPOINTS[waypoint]
    error = math.hypot(gx - x, gy - y)
    if error < 0.05:
        left.setVelocity(0.0)
        right.setVelocity(0.0)
        if action == -1:
            waypoint += 1
        else:
            grasp_step = (0, GRASP[0][2])
        continue
    bearing = wrap(math.atan2(gy - y, gx - x) - theta)
    if abs(bearing) > 0.05:
        speed = MAX_SPEED * 0.3 * (1 if bearing > 0 else -1)
        vl, vr = -speed, speed
    else:
        vl = vr = MAX_SPEED * 0.6
        if lin_vel[0] < lin_vel[1] - TOLERANCE:
            vr = abs(lin_vel[0]) + 0.1
        elif lin_vel[1] < lin_vel[0] - TOLERANCE:
            vl = abs(lin_vel[1]) + 0.1
    left.setVelocity(vl)
    right.setVelocity(vr)
