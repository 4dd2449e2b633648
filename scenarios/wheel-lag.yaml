# The reference project's wheel-lag study: one straight 8 m drive down the aisle between the shelf
# islands at y = 0 and y = 3.95, with equal wheels, with the left wheel's lag six times the right's
# and the store's weak left motor (six times the lag and a sixth of the acceleration; the reference
# project: "one [wheel] would take nearly six times as long as the other to reach said speed"), for
# the reference project's bearing controller with and without its velocity-matching fix and for
# the pure-pursuit controller with per-wheel PI speed loops. Compare the configs'
# cross_track_rmse_m and sim_time_s. (velocity_matching only changes the bearing controller; the
# lag-0.1 configs with a sixth of the acceleration are a weak motor without extra lag.)
base: grocery.yaml
name: wheel-lag
episodes: 8

robot:
  start: {x_m: -5.0, y_m: 1.97, yaw_rad: 0.0}  # the aisle's centre line
  wheels:
    tau_right_s: 0.1
  sensors:
    camera: {enabled: false}
mapping:
  enabled: false
sim:
  max_time_s: 900
odometry:
  heading: encoders  # the reference project's odometry
arm:
  strategy: preset
control:
  stop_position_tolerance_m: 0
  # The reference project re-computed the bearing every step and turned whenever it was off by
  # more than its 0.05 rad ("constant adjustments while driving"), as in
  # reference-waypoints.yaml; pure pursuit does not use this.
  bearing_retry_rad: 0.05
planner:
  margin_m: 0.05
exploration:
  coverage_goal: 0.95
  budget_s: 600
  inflation_radius_m: 0.35

mission:
  strategy: waypoints
  waypoints:
    - [8.0, 0.0]  # odometry frame: 8 m straight ahead, then stop

matrix:
  control.controller: [bearing, pure_pursuit]
  control.velocity_matching: [false, true]
  robot.wheels.tau_left_s: [0.1, 0.6]
  robot.wheels.accel_share_left: [1.0, 0.16667]
