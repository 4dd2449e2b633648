# The CI scenario: the reference project's grocery store (grocery.yaml, taken whole through `base:`)
# driven along the reference project's own route with its bearing controller, with and without its
# velocity-matching fix, the head camera and the lidar map on, so CI sees every part that writes
# a column in seconds (the autonomous mission takes minutes).
base: grocery.yaml
name: ci
seed: 1
# Twelve seeds per configuration: with fewer, a paired Wilcoxon test cannot reach p < 0.01, so
# `check`'s relative bounds against results/baseline.csv could never fail.
episodes: 12

# The wheel lag at which the reference project's literal route is driven without touching a shelf:
# the left wheel's lag six times the right's, but both motors with the whole acceleration. With the
# store's weak left motor (a sixth of the acceleration while speeding up) the bearing controller
# hits the shelves about 29 times an episode on this route, and CI would measure the collisions'
# chaos, not the stack.
robot:
  wheels:
    tau_left_s: 0.6
    tau_right_s: 0.1
    accel_share_left: 1.0

# The reference project's stack: turn-then-drive bearing controller, preset grasps, the 900 s
# watchdog.
sim:
  max_time_s: 900
odometry:
  heading: encoders  # the reference project's odometry
control:
  controller: bearing
  stop_position_tolerance_m: 0
  # The reference project re-computed the bearing every step and turned whenever it was off by
  # more than its 0.05 rad. With a looser re-turn threshold (0.3) its wheel-speed matching lets
  # each drive bend towards the north shelves until the base touches them on the long leg.
  bearing_retry_rad: 0.05
arm:
  strategy: preset
planner:
  margin_m: 0.05
exploration:
  coverage_goal: 0.95
  budget_s: 600
  inflation_radius_m: 0.35

# The reference project's hand-tuned route, in the odometry frame (origin = start pose, x forward),
# with its per-waypoint action: -1 turn only, 1 grab the high block, 0 grab the low block. The ninth
# waypoint has no action in the reference project's list, so it is a plain turn (-1).
mission:
  strategy: waypoints
  waypoints:
    - [0, 2.4, -1]
    - [1.16, 2.63, 1]
    - [6.724, 3.05, 0]
    - [7.342, 3.07, 1]
    - [7.34, 1.8, -1]
    - [5.72, 1.46, 0]
    - [2.6, 1.03, 1]
    - [2.52, 1.06, 0]
    - [0, 1.10]

# Config 0 runs without, config 1 with the reference project's wheel-speed matching.
matrix:
  control.velocity_matching: [false, true]
