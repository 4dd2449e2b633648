# The reference project's run (CU Boulder CSCI 3302 TIAGo grocery project): its nine waypoints in
# its odometry frame with their turn-only / high / low actions, its turn-then-drive bearing
# controller with its wheel-speed matching fix, its joint presets, in its store (grocery.yaml, taken
# whole through `base:`) with its noise: the left wheel's lag six times the right's, the lifted
# torso swaying. The reference project collected 5 of its 6 grab waypoints' blocks; `aislebench run`
# this file and read blocks_collected.
base: grocery.yaml
name: reference-waypoints
episodes: 50

robot:
  base:
    # The Webots TIAGo's effective wheel separation is 1.089 x the nominal 0.4044 m (the
    # ROS 2 Webots driver needs that multiplier for good odometry).
    track_scale: 1.089
  wheels:
    tau_left_s: 0.6  # "one would take nearly six times as long as the other"
    tau_right_s: 0.1
  sway:
    enabled: true
  sensors:
    camera: {enabled: false}  # this route needs no camera: its grasps are presets
mapping:
  enabled: false
sim:
  max_time_s: 900
planner:
  margin_m: 0.05
exploration:
  coverage_goal: 0.95
  budget_s: 600
  inflation_radius_m: 0.35

# The reference project's odometry: dist = lin_vel / MAX_SPEED * MAX_SPEED_MS * dt, i.e. a believed
# wheel radius of 0.633 / 7.0 = 0.090429 m against the true 0.0985, with AXLE_LENGTH 0.4044. Its
# distances read 8.2 % short, and its headings are right (0.090429 / 0.4044 is within 0.03 % of
# 0.0985 / (1.089 x 0.4044)), so its frame is the store scaled by 0.918 about the start pose:
# that is the frame the reference project's waypoints were tuned in.
odometry:
  source: encoders
  heading: encoders  # theta += (dR - dL) / AXLE_LENGTH
  wheel_radius_m: 0.090429
  track_m: 0.4044

control:
  controller: bearing
  velocity_matching: true  # the reference project's fix, in its final run
  # The reference project re-computed the bearing every step and turned whenever it was off by more
  # than its 0.05 rad ("constant adjustments while driving"); the default 0.3 rad re-turn threshold
  # lets the lag-bent path into the shelves of these narrow aisle stops.
  bearing_retry_rad: 0.05
  # At a grab waypoint (one with a heading) the robot comes to rest, creeps onto the point until
  # within 1 cm and turns on the spot until within 0.01 rad (0.6 deg) of the heading: the
  # nominal precision a preset grasp needs, not more. Where inside it the lagging wheels and the
  # sway leave the base decides each grasp (the reference project's "close to a grab, but not
  # quite").
  stop_position_tolerance_m: 0.01
  stop_heading_tolerance_rad: 0.01

# The reference project's presets with the torso at 0.315 m instead of its 0.35: in this simulator's
# arm (the Webots TIAGo URDF) the presets at 0.35 m put the grasp point 7.9 cm (grab_high) and
# 6.7 cm (grab_low) above the boards' block centres, where grab_high can take no block from any
# base pose. At 0.315 m a grasp succeeds (without any arm collision) when the base stands
# within a window of about +-1.1 cm along the aisle and +-1.2 cm across it (grab_high) or
# +-1.4 / +-2.2 cm (grab_low), found by running the grasp against the store on a 2 mm grid.
arm:
  strategy: preset  # the reference project's grab_high / grab_low joint presets
  torso_m: 0.315

# [x_m, y_m, action, heading_rad], odometry frame (origin = start pose, x forward); action -1
# turn only, 1 high block, 0 low block. The reference project's turn-only waypoints are kept as it
# gave them. Its grab waypoints are moved to the middle of the grasp window of the block each was
# for (the nearest block on the action's board): the reference project tuned its numbers to the
# Webots arm by trial and error. The x coordinates stay within 1-12 cm of the reference project's;
# the y coordinates differ by 6-57 cm (taken literally, the reference project's north-aisle stops
# would put the base into the shelves here). In the north aisle the robot faces +x with the shelf on
# its left (heading 0), in the middle aisle -x (heading pi), as the reference project's robot
# grabbed.
#   reference waypoint  block (world)                grab pose (world)        here (odometry)
#   [1.16, 2.63]      high (-3.261, 3.630, 1.075)  (-3.7494, 2.7696), 0     [1.1481, 2.5427]
#   [6.724, 3.05]     low  ( 2.620, 3.589, 0.575)  ( 2.1988, 2.8669), 0     [6.6089, 2.6320]
#   [7.342, 3.07]     high ( 3.505, 3.589, 1.075)  ( 3.0166, 2.7286), 0     [7.3597, 2.5050]
#   [5.72, 1.46]      low  ( 0.777, 0.370, 0.575)  ( 1.1982, 1.0921), pi    [5.6903, 1.0026]
#   [2.6, 1.03]       high (-2.665, 0.200, 1.075)  (-2.1766, 1.0604), pi    [2.5921, 0.9735]
#   [2.52, 1.06]      low  (-2.773, 0.310, 0.575)  (-2.3518, 1.0321), pi    [2.4312, 0.9475]
# grab pose = block - R(heading) g - R(heading) w: g the preset's grasp point in base_link at
# torso 0.315 m ((0.4802, 0.8156) high, (0.4270, 0.7087) low, `aislebench arm fk`), w the
# window's centre from there ((-0.0082, -0.0448) high, (0.0058, -0.0134) low, along and left);
# odometry = (grab pose - start (-5, 0)) x 0.090429 / 0.0985.
mission:
  strategy: waypoints
  waypoints:
    - [0, 2.4, -1]
    - [1.1481, 2.5427, 1, 0]
    - [6.6089, 2.6320, 0, 0]
    - [7.3597, 2.5050, 1, 0]
    - [7.34, 1.8, -1]
    - [5.6903, 1.0026, 0, 3.141592653589793]
    - [2.5921, 0.9735, 1, 3.141592653589793]
    - [2.4312, 0.9475, 0, 3.141592653589793]
    - [0, 1.10, -1]
