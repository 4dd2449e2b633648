# UMBmark (Borenstein & Feng 1996): drive a 4 m square five times clockwise and five times
# counter-clockwise in an empty hall, then recover the base's systematic errors E_d and E_b.
# The robot starts at the origin facing +x; clockwise = right turns, so the clockwise square
# covers x 0..4, y -4..0 and the counter-clockwise one x 0..4, y 0..4.
name: umbmark
seed: 1
episodes: 8

world:
  # A 20 x 20 m hall centred at (2, 0): walls on x = -8 and 12, y = -10 and 10 (0.5 m thick,
  # centred on the floor's edge). Both squares keep over 7 m to every wall, far beyond the
  # 2 m margin plus the 0.272 m footprint that a drifting robot needs.
  floor: {size_m: [20, 20], center_m: [2, 0]}
  walls:
    - {name: west_wall, center_m: [-8, 0], size_m: [0.5, 20.5], height_m: 3}
    - {name: east_wall, center_m: [12, 0], size_m: [0.5, 20.5], height_m: 3}
    - {name: north_wall, center_m: [2, 10], size_m: [20.5, 0.5], height_m: 3}
    - {name: south_wall, center_m: [2, -10], size_m: [20.5, 0.5], height_m: 3}

robot:
  start: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  noise:
    enabled: true
  # The injected systematic errors UMBmark should recover (E_d = 1.002, E_b = 1.01, as in Borenstein
  # & Feng's simulated check); odometry keeps the nominal values, so the squares do not close.
  base:
    wheel_diameter_ratio: 1.002
    track_scale: 1.01
  # Equal, short wheel lags: UMBmark measures kinematic errors, not the reference project's lag
  # problem.
  wheels:
    tau_left_s: 0.05
    tau_right_s: 0.05

sim:
  physics_step_s: 0.016
  control_step_s: 0.032
  max_time_s: 1800

odometry:
  source: encoders
  heading: encoders

# UMBmark wants squares driven as exactly as the odometry allows: turn on the spot whenever the
# bearing error passes the reference project's 0.05 rad tolerance, so the legs stay straight.
control:
  bearing_retry_rad: 0.05

mission:
  strategy: square
  square:
    side_m: 4.0
    runs_per_direction: 5
